#pragma once
// Statistics for studies: the summary of a sample with a Student-t confidence
// interval for its mean, paired comparisons of two samples matched by run
// index (mean difference, t interval, and a two-sided p-value from a paired
// test), and a seeded percentile bootstrap. Undefined values (a rate whose
// denominator was empty, an interval of fewer than two values) are
// std::nullopt, never sentinel numbers. Quantiles come from Boost.Math; the
// permutation and bootstrap loops draw from a dcabot::Rng seeded by the
// caller, so every result is reproducible bit for bit.
//
// Recommended paired test: PairedTest::sign_flip (the default). It tests the
// same quantity the reported interval describes (the mean difference), is
// exact (full enumeration) up to 20 non-zero differences and a seeded Monte
// Carlo estimate beyond, and needs no tie or zero correction: rates of a few
// antigen types take few distinct values, so ties and zero differences are
// the rule here. Its only assumption under the null is that each difference
// is symmetric about zero, which common random numbers make plausible.
#include <cstddef>
#include <cstdint>
#include <optional>
#include <span>
#include <vector>

namespace dcabot::analysis {

/// A closed interval [lower, upper].
struct Interval {
  double lower{0};
  double upper{0};
  bool operator==(const Interval&) const = default;
};

/// Summary of a sample.
struct Summary {
  std::size_t n{0};            ///< defined values
  std::size_t undefined{0};    ///< values given as std::nullopt (left out of the rest)
  std::optional<double> mean;  ///< n >= 1
  std::optional<double> sd;    ///< sample standard deviation (divisor n - 1); n >= 2
  std::optional<Interval> ci;  ///< mean +- t_{(1+level)/2, n-1} sd / sqrt(n); n >= 2
  double level{0.95};          ///< confidence level of ci
};

/// The p-quantile of Student's t with df degrees of freedom (Boost.Math);
/// std::invalid_argument unless 0 < p < 1 and df > 0.
double t_quantile(double p, double df);

/// std::invalid_argument unless 0 < level < 1.
Summary summarise(std::span<const double> values, double level = 0.95);
/// The same over the defined values; `undefined` counts the others.
Summary summarise(std::span<const std::optional<double>> values, double level = 0.95);

enum class PairedTest {
  sign_flip,  ///< permutation test of the mean difference over random signs (recommended)
  wilcoxon,   ///< Wilcoxon signed-rank test
  t,          ///< paired Student t test (assumes normal differences)
};

/// How a p-value was obtained.
enum class PValueMethod {
  exact,                 ///< the exact null distribution (full enumeration)
  monte_carlo,           ///< random sign flips: (1 + extreme) / (1 + flips)
  normal_approximation,  ///< Wilcoxon with ties or many pairs: normal, tie and continuity corrected
  t_distribution,        ///< the paired t test
};

/// Two |differences| within this relative tolerance (of the larger) are tied,
/// and paired_differences returns exactly 0 when a and b agree within it (of
/// the larger magnitude): rates read back from 6-decimal CSVs give
/// 0.3 - 0.2 != 0.2 - 0.1 in binary. The sign flip counts a sum as extreme
/// when it is within this tolerance (of the sum of |d|) of the observed one.
inline constexpr double kTieRelTolerance = 1e-9;

/// Options of the sign-flip test.
struct SignFlipOptions {
  /// Enumerate all 2^n sign vectors up to this many non-zero differences (<= 30).
  int exact_max_n{20};
  std::uint64_t random_flips{100000};  ///< above it: this many random sign vectors (>= 1)
  std::uint64_t seed{0};  ///< of the random flips; derive one per comparison (derive_seed)
};

/// A test's outcome on a set of paired differences.
struct TestResult {
  std::size_t n{0};        ///< differences given
  std::size_t nonzero{0};  ///< of those, not zero (the ones a rank or sign test uses)
  /// sign flip: sum of the differences; Wilcoxon: W+, the sum of the (average)
  /// ranks of |d| of the positive differences; t: mean / (sd / sqrt(n)).
  std::optional<double> statistic;
  std::optional<double> p_value;  ///< two-sided; see each test for when it is undefined
  PValueMethod method{PValueMethod::exact};
};

/// Sign-flip permutation test of H0: each difference is symmetric about 0.
/// Statistic T = |sum d|; p = share of sign vectors s with |sum s d| >= T
/// (exact) or (1 + count) / (1 + random_flips) (Monte Carlo; never 0). Zero
/// differences do not change any sum and are dropped first. No differences:
/// p undefined; all zero: p = 1.
TestResult sign_flip_test(std::span<const double> differences, const SignFlipOptions& options = {});

/// Wilcoxon signed-rank test. Zero differences are dropped (Wilcoxon's
/// method); |d| are ranked with average ranks for ties. Exact null
/// distribution of W+ (p = min(1, 2 min(P(W <= w), P(W >= w)))) when there are
/// no ties and at most exact_max_n non-zero differences (<= 62); otherwise the
/// normal approximation with mean m(m+1)/4, variance m(m+1)(2m+1)/24 -
/// sum(t^3 - t)/48 over tie groups of size t, and a continuity correction of
/// 0.5 towards the mean (as R's wilcox.test). No differences: p undefined; all
/// zero: p = 1.
TestResult wilcoxon_signed_rank_test(std::span<const double> differences, int exact_max_n = 49);

/// Paired t test: t = mean / (sd / sqrt(n)) on n - 1 degrees of freedom.
/// p undefined when n < 2 or sd = 0.
TestResult paired_t_test(std::span<const double> differences);

/// Options of compare_paired.
struct PairedOptions {
  double level{0.95};                      ///< of the interval of the mean difference
  PairedTest test{PairedTest::sign_flip};  ///< which p-value
  SignFlipOptions sign_flip{};             ///< used when test is sign_flip
  int wilcoxon_exact_max_n{49};            ///< used when test is wilcoxon
};

/// a versus b, matched by run index.
struct PairedComparison {
  std::size_t pairs{0};     ///< run indices where both a and b are defined
  std::size_t unpaired{0};  ///< run indices where either is undefined (left out)
  Summary difference;       ///< of a[i] - b[i] over the pairs: mean, sd and t interval
  PairedTest test{PairedTest::sign_flip};
  TestResult result;  ///< the chosen test on the differences; p undefined without pairs
};

/// a[i] - b[i] for every i where both are defined, in index order;
/// std::invalid_argument when the spans differ in length.
std::vector<double> paired_differences(std::span<const std::optional<double>> a,
                                       std::span<const std::optional<double>> b);

/// std::invalid_argument when the spans differ in length or an option is out of range.
PairedComparison compare_paired(std::span<const std::optional<double>> a,
                                std::span<const std::optional<double>> b,
                                const PairedOptions& options = {});

/// Options of the percentile bootstrap.
struct BootstrapOptions {
  double level{0.95};
  std::uint64_t resamples{10000};  ///< >= 1
  std::uint64_t seed{0};           ///< of the resampling; derive one per use (derive_seed)
};

/// Percentile bootstrap interval of the mean: the (1 - level) / 2 and
/// (1 + level) / 2 quantiles (linear interpolation between order statistics,
/// R's type 7) of the means of `resamples` resamples drawn with replacement.
/// Undefined when fewer than two values.
std::optional<Interval> bootstrap_mean_ci(std::span<const double> values,
                                          const BootstrapOptions& options = {});

}  // namespace dcabot::analysis
