// The sign-flip and Wilcoxon signed-rank tests (src/paired_tests.cpp) against
// hand enumeration and published exact p-values.
#include <gtest/gtest.h>

#include <cmath>
#include <optional>
#include <stdexcept>
#include <vector>

#include "dcabot/analysis/stats.hpp"

namespace dcabot::analysis {
namespace {

using Diffs = std::vector<double>;

// Hollander and Wolfe, Nonparametric Statistical Methods (Wiley 1973),
// example 3.1: Hamilton depression scale factor IV of 9 patients at the first
// (x) and second (y) visit after a tranquilliser. W+ = 40; the published exact
// one-sided p is 0.01953 (= 10/512; R's ?wilcox.test repeats it), so the
// two-sided p is 20/512.
const std::vector<double> kFirstVisit{1.83, 0.50, 1.62, 2.48, 1.68, 1.88, 1.55, 3.06, 1.30};
const std::vector<double> kSecondVisit{0.878, 0.647, 0.598, 2.05, 1.06, 1.29, 1.06, 3.14, 1.29};

Diffs depression_differences() {
  Diffs d;
  for (std::size_t i = 0; i < kFirstVisit.size(); ++i)
    d.push_back(kFirstVisit[i] - kSecondVisit[i]);
  return d;
}

TEST(AnalysisPairedTests, SignFlipByHandEnumeration) {
  // |d| = {1, 2, 3, 4}, observed |sum| = |-1 + 2 + 3 + 4| = 8. Of the 16 sums
  // +-1 +-2 +-3 +-4, four reach |8|: 10, 8 (-1), -8, -10.
  TestResult r = sign_flip_test(Diffs{-1, 2, 3, 4});
  EXPECT_EQ(r.method, PValueMethod::exact);
  EXPECT_DOUBLE_EQ(*r.statistic, 8.0);
  EXPECT_DOUBLE_EQ(*r.p_value, 4.0 / 16.0);
  // {1, 2, 3}: sums 6 4 2 0 0 -2 -4 -6, two reach |6|.
  EXPECT_DOUBLE_EQ(*sign_flip_test(Diffs{1, 2, 3}).p_value, 2.0 / 8.0);
  // {3, 4}: sums 7 1 -1 -7.
  EXPECT_DOUBLE_EQ(*sign_flip_test(Diffs{3, 4}).p_value, 0.5);
  // {2, -1}: observed |1| is the smallest sum, every sign vector reaches it.
  EXPECT_DOUBLE_EQ(*sign_flip_test(Diffs{2, -1}).p_value, 1.0);
  // Zeros change no sum.
  r = sign_flip_test(Diffs{0, -1, 2, 0, 3, 4});
  EXPECT_EQ(r.n, 6U);
  EXPECT_EQ(r.nonzero, 4U);
  EXPECT_DOUBLE_EQ(*r.p_value, 4.0 / 16.0);
}

TEST(AnalysisPairedTests, SignFlipEdgeCases) {
  EXPECT_FALSE(sign_flip_test(Diffs{}).p_value);
  const TestResult zeros = sign_flip_test(Diffs{0, 0, 0});
  EXPECT_EQ(zeros.nonzero, 0U);
  EXPECT_DOUBLE_EQ(*zeros.p_value, 1.0);
  EXPECT_DOUBLE_EQ(*sign_flip_test(Diffs{0.3}).p_value, 1.0);
  EXPECT_THROW(sign_flip_test(Diffs{1}, {31, 100, 0}), std::invalid_argument);
  EXPECT_THROW(sign_flip_test(Diffs{1}, {20, 0, 0}), std::invalid_argument);
}

TEST(AnalysisPairedTests, SignFlipOfSignedRanksIsTheExactWilcoxonTest) {
  // Sum of signed ranks = 2 W+ - n(n+1)/2, so on ranks the sign-flip null is
  // the signed-rank null: the depression example's signed ranks give 20/512.
  const Diffs signed_ranks{1, -2, -3, 4, 5, 6, 7, 8, 9};
  EXPECT_DOUBLE_EQ(*sign_flip_test(signed_ranks).p_value, 20.0 / 512.0);
}

TEST(AnalysisPairedTests, WilcoxonExactOnHollanderWolfe) {
  const TestResult r = wilcoxon_signed_rank_test(depression_differences());
  EXPECT_EQ(r.method, PValueMethod::exact);
  EXPECT_EQ(r.nonzero, 9U);
  EXPECT_DOUBLE_EQ(*r.statistic, 40.0);
  EXPECT_NEAR(*r.p_value, 2 * 0.01953, 1e-5);
  EXPECT_DOUBLE_EQ(*r.p_value, 20.0 / 512.0);
}

TEST(AnalysisPairedTests, WilcoxonExactMatchesTheCriticalValueTable) {
  // Siegel, Nonparametric Statistics (1956), table G: n = 10, two-tailed
  // alpha 0.05, critical T = 8 (P(T <= 8) = 25/1024, P(T <= 9) = 33/1024).
  const TestResult at = wilcoxon_signed_rank_test(Diffs{1, 2, 3, 4, 5, 6, 7, -8, 9, 10});
  EXPECT_DOUBLE_EQ(*at.statistic, 47.0);
  EXPECT_DOUBLE_EQ(*at.p_value, 50.0 / 1024.0);
  const TestResult past = wilcoxon_signed_rank_test(Diffs{1, 2, 3, 4, 5, 6, 7, 8, -9, 10});
  EXPECT_DOUBLE_EQ(*past.p_value, 66.0 / 1024.0);
  // n = 6, all one sign: the smallest two-sided p, 2 / 64.
  EXPECT_DOUBLE_EQ(*wilcoxon_signed_rank_test(Diffs{-0.1, -0.2, -0.3, -0.4, -0.5, -0.6}).p_value,
                   2.0 / 64.0);
}

TEST(AnalysisPairedTests, WilcoxonNormalWithTiesAndAZero) {
  // Student's sleep data (drug 2 - drug 1): one zero, two tied 1.3s.
  // R's wilcox.test(..., paired = TRUE) warns "cannot compute exact p-value
  // with ties" and reports V = 45, p-value = 0.009091.
  const std::vector<double> drug1{0.7, -1.6, -0.2, -1.2, -0.1, 3.4, 3.7, 0.8, 0.0, 2.0};
  const std::vector<double> drug2{1.9, 0.8, 1.1, 0.1, -0.1, 4.4, 5.5, 1.6, 4.6, 3.4};
  std::vector<std::optional<double>> a, b;
  for (std::size_t i = 0; i < drug1.size(); ++i) {
    a.push_back(drug2[i]);
    b.push_back(drug1[i]);
  }
  PairedOptions options;
  options.test = PairedTest::wilcoxon;
  const PairedComparison c = compare_paired(a, b, options);
  EXPECT_EQ(c.result.method, PValueMethod::normal_approximation);
  EXPECT_EQ(c.result.nonzero, 9U);
  EXPECT_DOUBLE_EQ(*c.result.statistic, 45.0);
  EXPECT_NEAR(*c.result.p_value, 0.009091, 5e-7);
}

TEST(AnalysisPairedTests, WilcoxonAverageRanksByHand) {
  // |d| = 1 1 2 2 2 3 -> ranks 1.5 1.5 4 4 4 6; W+ = 1.5 + 12 + 6 = 19.5.
  // var = 6*7*13/24 - ((2^3-2) + (3^3-3))/48 = 22.125;
  // z = (19.5 - 10.5 - 0.5) / sqrt(22.125) = 1.807080; p = 2 (1 - Phi(z)) = 0.070750.
  const TestResult r = wilcoxon_signed_rank_test(Diffs{1, -1, 2, 2, 2, 3});
  EXPECT_EQ(r.method, PValueMethod::normal_approximation);
  EXPECT_DOUBLE_EQ(*r.statistic, 19.5);
  EXPECT_NEAR(*r.p_value, 0.070750, 5e-7);
  // Binary noise does not break a tie: 0.3 - 0.2 and 0.2 - 0.1 share a rank.
  const TestResult noisy = wilcoxon_signed_rank_test(Diffs{0.3 - 0.2, 0.2 - 0.1});
  EXPECT_EQ(noisy.method, PValueMethod::normal_approximation);
  EXPECT_DOUBLE_EQ(*noisy.statistic, 3.0);
}

TEST(AnalysisPairedTests, WilcoxonEdgeCasesAndLimits) {
  EXPECT_FALSE(wilcoxon_signed_rank_test(Diffs{}).p_value);
  EXPECT_DOUBLE_EQ(*wilcoxon_signed_rank_test(Diffs{0, 0}).p_value, 1.0);
  EXPECT_DOUBLE_EQ(*wilcoxon_signed_rank_test(Diffs{0.2}).p_value, 1.0);
  // Past exact_max_n the normal approximation is used even without ties.
  EXPECT_EQ(wilcoxon_signed_rank_test(depression_differences(), 8).method,
            PValueMethod::normal_approximation);
  EXPECT_THROW(wilcoxon_signed_rank_test(Diffs{1}, 63), std::invalid_argument);
}

// 30 signed ranks, negative at ranks 1 4 6 9 12 15 17 20 23 25 26 (W- = 158):
// the exact signed-rank p (subset counts of 1..30) is 0.129353076.
Diffs thirty_signed_ranks() {
  Diffs d;
  for (int r = 1; r <= 30; ++r) d.push_back(r);
  for (int r : {1, 4, 6, 9, 12, 15, 17, 20, 23, 25, 26}) d[static_cast<std::size_t>(r - 1)] = -r;
  return d;
}

TEST(AnalysisPairedTests, SignFlipMonteCarloIsSeededAndNearTheExactValue) {
  const Diffs d = thirty_signed_ranks();
  EXPECT_NEAR(*wilcoxon_signed_rank_test(d).p_value, 0.129353076, 1e-9);
  SignFlipOptions options;
  options.seed = 42;
  const TestResult a = sign_flip_test(d, options);
  EXPECT_EQ(a.method, PValueMethod::monte_carlo);
  const double se = std::sqrt(0.1294 * 0.8706 / 100000.0);
  EXPECT_NEAR(*a.p_value, 0.129353076, 4 * se);
  EXPECT_EQ(*a.p_value, *sign_flip_test(d, options).p_value);  // reproducible
  options.seed = 43;
  EXPECT_NE(*a.p_value, *sign_flip_test(d, options).p_value);
  // A Monte Carlo p is never 0: 25 equal signs, exact p 2^-24, 999 flips -> 1/1000.
  const TestResult strong = sign_flip_test(Diffs(25, 0.1), {20, 999, 1});
  EXPECT_DOUBLE_EQ(*strong.p_value, 1.0 / 1000.0);
  // exact_max_n decides: 4 non-zero differences above a limit of 3 are sampled.
  EXPECT_EQ(sign_flip_test(Diffs{-1, 2, 3, 4}, {3, 1000, 1}).method, PValueMethod::monte_carlo);
}

}  // namespace
}  // namespace dcabot::analysis
