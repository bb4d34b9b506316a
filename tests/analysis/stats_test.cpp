#include "dcabot/analysis/stats.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <optional>
#include <stdexcept>
#include <vector>

#include "dcabot/common/rng.hpp"

namespace dcabot::analysis {
namespace {

using Values = std::vector<std::optional<double>>;

// Student (1908), "The probable error of a mean", Biometrika 6(1), table II
// (Cushny and Peebles): extra hours of sleep of 10 patients under two drugs.
// R ships it as `sleep`; t.test(extra ~ group, data = sleep, paired = TRUE)
// reports mean difference -1.58, t = -4.0621, df = 9, p = 0.002833, 95% CI
// -2.4598858 .. -0.7001142. Here a = drug 2, b = drug 1, so the signs flip.
const Values kDrug1{0.7, -1.6, -0.2, -1.2, -0.1, 3.4, 3.7, 0.8, 0.0, 2.0};
const Values kDrug2{1.9, 0.8, 1.1, 0.1, -0.1, 4.4, 5.5, 1.6, 4.6, 3.4};

TEST(AnalysisStats, TQuantilesMatchTheTables) {
  // Two-sided critical values (NIST/SEMATECH e-Handbook of Statistical
  // Methods, 1.3.6.7.2, to 3 decimals; the further digits as in Biometrika
  // Tables for Statisticians, table 12).
  EXPECT_NEAR(t_quantile(0.975, 9), 2.262157, 5e-7);
  EXPECT_NEAR(t_quantile(0.975, 29), 2.045230, 5e-7);
  EXPECT_NEAR(t_quantile(0.975, 1), 12.706205, 5e-6);
  EXPECT_NEAR(t_quantile(0.995, 9), 3.249836, 5e-7);
  EXPECT_NEAR(t_quantile(0.95, 4), 2.131847, 5e-7);
  EXPECT_NEAR(t_quantile(0.975, 1e7), 1.959964, 5e-6);  // the normal limit
  EXPECT_NEAR(t_quantile(0.025, 9), -2.262157, 5e-7);   // symmetric
  EXPECT_THROW(t_quantile(1.0, 9), std::invalid_argument);
  EXPECT_THROW(t_quantile(0.5, 0), std::invalid_argument);
}

TEST(AnalysisStats, SummaryOfATextbookSample) {
  // Drug 1 alone: t.test(sleep$extra[1:10]) gives mean 0.75, 95% CI
  // -0.5297804 .. 2.0297804; sd 1.789010.
  const Summary s = summarise(kDrug1);
  EXPECT_EQ(s.n, 10U);
  EXPECT_EQ(s.undefined, 0U);
  EXPECT_NEAR(*s.mean, 0.75, 1e-12);
  EXPECT_NEAR(*s.sd, 1.789010, 5e-7);
  ASSERT_TRUE(s.ci);
  EXPECT_NEAR(s.ci->lower, -0.5297804, 5e-7);
  EXPECT_NEAR(s.ci->upper, 2.0297804, 5e-7);
  EXPECT_DOUBLE_EQ(s.level, 0.95);
}

TEST(AnalysisStats, SummaryEdgeCases) {
  const Summary none = summarise(std::vector<double>{});
  EXPECT_EQ(none.n, 0U);
  EXPECT_FALSE(none.mean);
  EXPECT_FALSE(none.sd);
  EXPECT_FALSE(none.ci);

  const Summary one = summarise(std::vector<double>{0.25});
  EXPECT_EQ(one.n, 1U);
  EXPECT_DOUBLE_EQ(*one.mean, 0.25);
  EXPECT_FALSE(one.sd);  // n - 1 = 0: no spread, no interval
  EXPECT_FALSE(one.ci);

  const Summary flat = summarise(std::vector<double>{0.2, 0.2, 0.2});
  EXPECT_DOUBLE_EQ(*flat.sd, 0.0);
  EXPECT_EQ(*flat.ci, (Interval{0.2, 0.2}));

  // Undefined rates are counted and left out: {1, 3} -> mean 2, sd sqrt(2),
  // 90% CI 2 +- t_{0.95,1} sqrt(2) / sqrt(2) = 2 +- 6.313752.
  const Summary gaps = summarise(Values{1.0, std::nullopt, 3.0, std::nullopt}, 0.90);
  EXPECT_EQ(gaps.n, 2U);
  EXPECT_EQ(gaps.undefined, 2U);
  EXPECT_DOUBLE_EQ(*gaps.mean, 2.0);
  EXPECT_NEAR(*gaps.sd, std::sqrt(2.0), 1e-15);
  EXPECT_NEAR(gaps.ci->lower, 2.0 - 6.313752, 5e-6);
  EXPECT_NEAR(gaps.ci->upper, 2.0 + 6.313752, 5e-6);
  EXPECT_THROW(summarise(std::vector<double>{1, 2}, 1.0), std::invalid_argument);
}

TEST(AnalysisStats, PairedTOnStudentsSleepData) {
  PairedOptions options;
  options.test = PairedTest::t;
  const PairedComparison c = compare_paired(kDrug2, kDrug1, options);
  EXPECT_EQ(c.pairs, 10U);
  EXPECT_EQ(c.unpaired, 0U);
  EXPECT_NEAR(*c.difference.mean, 1.58, 1e-12);
  EXPECT_NEAR(c.difference.ci->lower, 0.7001142, 5e-7);
  EXPECT_NEAR(c.difference.ci->upper, 2.4598858, 5e-7);
  EXPECT_EQ(c.result.method, PValueMethod::t_distribution);
  EXPECT_NEAR(*c.result.statistic, 4.0621, 5e-5);
  EXPECT_NEAR(*c.result.p_value, 0.002833, 5e-7);

  // 99%: 1.58 +- t_{0.995,9} (3.249836) x 1.229995 / sqrt(10).
  options.level = 0.99;
  const PairedComparison wide = compare_paired(kDrug2, kDrug1, options);
  EXPECT_NEAR(wide.difference.ci->upper, 1.58 + 3.249836 * 1.229995 / std::sqrt(10.0), 1e-6);
}

TEST(AnalysisStats, PairedTUndefinedCases) {
  EXPECT_FALSE(paired_t_test(std::vector<double>{0.4}).p_value);            // n < 2
  EXPECT_FALSE(paired_t_test(std::vector<double>{0.0, 0.0, 0.0}).p_value);  // sd = 0
  EXPECT_FALSE(paired_t_test(std::vector<double>{0.1, 0.1}).p_value);
}

TEST(AnalysisStats, PairingByRunIndex) {
  // Run 1 lacks a, run 2 lacks b: only runs 0 and 3 pair.
  const Values a{0.5, std::nullopt, 0.3, 0.75};
  const Values b{0.25, 0.1, std::nullopt, 0.25};
  EXPECT_EQ(paired_differences(a, b), (std::vector<double>{0.25, 0.5}));
  const PairedComparison c = compare_paired(a, b);
  EXPECT_EQ(c.pairs, 2U);
  EXPECT_EQ(c.unpaired, 2U);
  EXPECT_DOUBLE_EQ(*c.difference.mean, 0.375);
  EXPECT_EQ(c.test, PairedTest::sign_flip);  // the default
  EXPECT_EQ(c.result.method, PValueMethod::exact);
  EXPECT_DOUBLE_EQ(*c.result.p_value, 0.5);  // |.25 + .5| is reached by ++ and --: 2 of 4

  EXPECT_THROW(compare_paired(a, Values{0.1}), std::invalid_argument);
  const PairedComparison empty = compare_paired(Values{std::nullopt}, Values{0.2});
  EXPECT_EQ(empty.pairs, 0U);
  EXPECT_FALSE(empty.difference.mean);
  EXPECT_FALSE(empty.result.p_value);
}

TEST(AnalysisStats, DifferencesOfEqualDecimalsAreZero) {
  // 0.1 + 0.2 - 0.3 is 5.6e-17 in binary: the same rate, so no difference.
  const Values a{0.1 + 0.2, 0.0};
  const Values b{0.3, 0.0};
  EXPECT_EQ(paired_differences(a, b), (std::vector<double>{0.0, 0.0}));
}

TEST(AnalysisStats, OneRunAndAllZeroDifferences) {
  const PairedComparison one = compare_paired(Values{0.4}, Values{0.1});
  EXPECT_EQ(one.pairs, 1U);
  EXPECT_NEAR(*one.difference.mean, 0.3, 1e-15);
  EXPECT_FALSE(one.difference.sd);
  EXPECT_FALSE(one.difference.ci);
  EXPECT_DOUBLE_EQ(*one.result.p_value, 1.0);  // +d and -d are equally extreme

  const Values same{0.2, 0.0, 0.5};
  for (PairedTest test : {PairedTest::sign_flip, PairedTest::wilcoxon}) {
    PairedOptions options;
    options.test = test;
    const PairedComparison c = compare_paired(same, same, options);
    EXPECT_EQ(c.result.nonzero, 0U);
    EXPECT_DOUBLE_EQ(*c.result.p_value, 1.0);
    EXPECT_EQ(*c.difference.ci, (Interval{0.0, 0.0}));
  }
}

TEST(AnalysisStats, BootstrapOfTwoPointsFollowsItsExactDistribution) {
  // Resample means of {0, 1} are 0, 0.5, 1 with probabilities 1/4, 1/2, 1/4.
  // The 5% and 95% quantiles are 0 and 1; the 30% and 70% ones are both 0.5.
  const std::vector<double> values{0.0, 1.0};
  BootstrapOptions options;
  options.level = 0.90;
  EXPECT_EQ(*bootstrap_mean_ci(values, options), (Interval{0.0, 1.0}));
  options.level = 0.40;
  EXPECT_EQ(*bootstrap_mean_ci(values, options), (Interval{0.5, 0.5}));
  EXPECT_FALSE(bootstrap_mean_ci(std::vector<double>{1.0}));
  EXPECT_EQ(*bootstrap_mean_ci(std::vector<double>{0.3, 0.3, 0.3}), (Interval{0.3, 0.3}));
}

TEST(AnalysisStats, BootstrapIsSeededAndNearTheTIntervalForNormalData) {
  Rng rng(7);
  std::vector<double> values;
  for (int i = 0; i < 400; ++i) values.push_back(rng.normal(10.0, 2.0));
  BootstrapOptions options;
  options.seed = 11;
  const Interval a = *bootstrap_mean_ci(values, options);
  EXPECT_EQ(a, *bootstrap_mean_ci(values, options));  // same seed, same bytes
  options.seed = 12;
  EXPECT_NE(a, *bootstrap_mean_ci(values, options));
  // For normal data the percentile interval tends to mean +- 1.96 sd / sqrt(n).
  const Summary s = summarise(values);
  const double half = s.ci->upper - *s.mean;
  EXPECT_NEAR(a.lower, s.ci->lower, 0.1 * half);
  EXPECT_NEAR(a.upper, s.ci->upper, 0.1 * half);
}

}  // namespace
}  // namespace dcabot::analysis
