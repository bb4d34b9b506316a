// The two distribution-free paired tests: the sign-flip permutation test of
// the mean difference and the Wilcoxon signed-rank test.
#include <algorithm>
#include <bit>
#include <boost/math/distributions/normal.hpp>
#include <cmath>
#include <stdexcept>
#include <string>

#include "dcabot/analysis/stats.hpp"
#include "dcabot/common/rng.hpp"

namespace dcabot::analysis {
namespace {

constexpr int kSignFlipExactLimit = 30;  // 2^29 sums: about a second
constexpr int kWilcoxonExactLimit = 62;  // subset counts of {1..m} fit in 64 bits

std::vector<double> nonzero_of(std::span<const double> differences) {
  std::vector<double> out;
  for (double d : differences) {
    if (d != 0.0) out.push_back(d);
  }
  return out;
}

// Exact share of sign vectors whose |sum| is extreme, enumerated in Gray-code
// order (one flip per step) with the last sign fixed: the share is symmetric
// under flipping every sign. long double keeps the running sum's drift far
// below the tolerance.
double exact_sign_flip_p(const std::vector<double>& d, double observed, double tolerance) {
  const std::size_t free_signs = d.size() - 1;
  long double sum = 0;
  for (double v : d) sum += v;
  std::vector<bool> flipped(free_signs, false);
  auto extreme = [&] { return std::abs(static_cast<double>(sum)) >= observed - tolerance; };
  std::uint64_t count = extreme() ? 1 : 0;
  const std::uint64_t configurations = std::uint64_t{1} << free_signs;
  for (std::uint64_t k = 1; k < configurations; ++k) {
    const auto j = static_cast<std::size_t>(std::countr_zero(k));
    sum += flipped[j] ? 2.0L * d[j] : -2.0L * d[j];
    flipped[j] = !flipped[j];
    count += extreme() ? 1 : 0;
  }
  return static_cast<double>(count) / static_cast<double>(configurations);
}

double monte_carlo_sign_flip_p(const std::vector<double>& d, double observed, double tolerance,
                               const SignFlipOptions& options) {
  Rng rng(options.seed);
  std::uint64_t count = 0;
  for (std::uint64_t b = 0; b < options.random_flips; ++b) {
    double sum = 0;
    std::uint64_t bits = 0;
    for (std::size_t i = 0; i < d.size(); ++i) {
      if (i % 64 == 0) bits = rng.next_u64();
      sum += (bits >> (i % 64)) & 1U ? -d[i] : d[i];
    }
    if (std::abs(sum) >= observed - tolerance) ++count;
  }
  return static_cast<double>(1 + count) / static_cast<double>(1 + options.random_flips);
}

// Average ranks (1-based) of |d| and the sizes of the tie groups.
struct Ranks {
  std::vector<double> rank;  ///< per element of d
  std::vector<std::size_t> tie_sizes;
};

Ranks average_ranks(const std::vector<double>& d) {
  std::vector<std::size_t> order(d.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::stable_sort(order.begin(), order.end(),
                   [&](std::size_t a, std::size_t b) { return std::abs(d[a]) < std::abs(d[b]); });
  Ranks r{std::vector<double>(d.size()), {}};
  for (std::size_t start = 0; start < order.size();) {
    std::size_t end = start + 1;
    const double first = std::abs(d[order[start]]);
    while (end < order.size() &&
           std::abs(d[order[end]]) - first <= kTieRelTolerance * std::abs(d[order[end]])) {
      ++end;
    }
    const double average = 0.5 * static_cast<double>(start + 1 + end);  // mean of start+1 .. end
    for (std::size_t k = start; k < end; ++k) r.rank[order[k]] = average;
    if (end - start > 1) r.tie_sizes.push_back(end - start);
    start = end;
  }
  return r;
}

// Two-sided exact p of W+ = w for m untied ranks: subset-sum counts of {1..m}.
double exact_wilcoxon_p(std::size_t m, double w) {
  const std::size_t max_sum = m * (m + 1) / 2;
  std::vector<std::uint64_t> counts(max_sum + 1, 0);
  counts[0] = 1;
  for (std::size_t k = 1; k <= m; ++k) {
    for (std::size_t s = max_sum; s >= k; --s) counts[s] += counts[s - k];
  }
  const auto observed = static_cast<std::size_t>(std::llround(w));
  long double at_most = 0, at_least = 0;
  for (std::size_t s = 0; s <= max_sum; ++s) {
    if (s <= observed) at_most += static_cast<long double>(counts[s]);
    if (s >= observed) at_least += static_cast<long double>(counts[s]);
  }
  const long double total = std::ldexp(1.0L, static_cast<int>(m));
  return std::min(1.0, static_cast<double>(2.0L * std::min(at_most, at_least) / total));
}

double normal_wilcoxon_p(std::size_t m, double w, const std::vector<std::size_t>& ties) {
  const auto n = static_cast<double>(m);
  double tie_term = 0;
  for (std::size_t t : ties) {
    const auto tt = static_cast<double>(t);
    tie_term += tt * tt * tt - tt;
  }
  const double sigma = std::sqrt(n * (n + 1) * (2 * n + 1) / 24.0 - tie_term / 48.0);
  const double centred = w - n * (n + 1) / 4.0;
  const double correction = centred > 0 ? 0.5 : (centred < 0 ? -0.5 : 0.0);
  const double z = (centred - correction) / sigma;
  const boost::math::normal_distribution<double> unit;
  return std::min(1.0, 2.0 * boost::math::cdf(boost::math::complement(unit, std::abs(z))));
}

}  // namespace

TestResult sign_flip_test(std::span<const double> differences, const SignFlipOptions& options) {
  if (options.exact_max_n < 0 || options.exact_max_n > kSignFlipExactLimit) {
    throw std::invalid_argument("sign flip exact_max_n must be in 0.." +
                                std::to_string(kSignFlipExactLimit));
  }
  if (options.random_flips < 1) throw std::invalid_argument("sign flip needs random_flips >= 1");
  TestResult r;
  r.n = differences.size();
  const std::vector<double> d = nonzero_of(differences);
  r.nonzero = d.size();
  if (r.n == 0) return r;
  double sum = 0, scale = 0;
  for (double v : d) {
    sum += v;
    scale += std::abs(v);
  }
  r.statistic = sum;
  if (d.empty()) {
    r.p_value = 1.0;
    return r;
  }
  const double tolerance = kTieRelTolerance * scale;
  if (d.size() <= static_cast<std::size_t>(options.exact_max_n)) {
    r.p_value = exact_sign_flip_p(d, std::abs(sum), tolerance);
  } else {
    r.method = PValueMethod::monte_carlo;
    r.p_value = monte_carlo_sign_flip_p(d, std::abs(sum), tolerance, options);
  }
  return r;
}

TestResult wilcoxon_signed_rank_test(std::span<const double> differences, int exact_max_n) {
  if (exact_max_n < 0 || exact_max_n > kWilcoxonExactLimit) {
    throw std::invalid_argument("Wilcoxon exact_max_n must be in 0.." +
                                std::to_string(kWilcoxonExactLimit));
  }
  TestResult r;
  r.n = differences.size();
  const std::vector<double> d = nonzero_of(differences);
  r.nonzero = d.size();
  if (r.n == 0) return r;
  const Ranks ranks = average_ranks(d);
  double w_plus = 0;
  for (std::size_t i = 0; i < d.size(); ++i) {
    if (d[i] > 0) w_plus += ranks.rank[i];
  }
  r.statistic = w_plus;
  if (d.size() <= static_cast<std::size_t>(exact_max_n) && ranks.tie_sizes.empty()) {
    r.p_value = exact_wilcoxon_p(d.size(), w_plus);  // m = 0 gives 1
  } else {
    r.method = PValueMethod::normal_approximation;
    r.p_value = normal_wilcoxon_p(d.size(), w_plus, ranks.tie_sizes);
  }
  return r;
}

}  // namespace dcabot::analysis
