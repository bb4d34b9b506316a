// The paper's statements on hand-made runs whose verdicts are known: a slice
// where M240 clearly has the highest FP, one where the trade-off is monotone
// (M240 the lowest FP), a hand-counted 3-run chance by enumeration, ties that
// must stay undecided, and statements without their median.
#include "dcabot/analysis/claims.hpp"

#include <gtest/gtest.h>

#include <map>
#include <string>

namespace dcabot::analysis {
namespace {

/// A run whose FP is `fp` at every time and whose FN climbs linearly by `fn_rise` from `fn`.
ClaimRun run_of(double fp, double fn, double fn_rise = 0) {
  ClaimRun r;
  for (int k = 0; k < kClaimPoints; ++k) {
    r.fp[k] = fp;
    r.fn[k] = fn + fn_rise * k / (kClaimPoints - 1);
  }
  return r;
}

struct Level {
  double fp, fn;
};

/// `runs` runs per median; FP alternates +-noise around the level (mean exact), FN
/// rises by fn_rise against the robot's antigen and stays flat against the true pose.
ClaimData slice(const std::vector<int>& medians, const std::vector<Level>& levels, int runs,
                double noise, double fn_rise) {
  ClaimData d;
  d.medians = medians;
  d.times_s = claim_times(600);
  for (int s = 0; s < 2; ++s)
    for (const Level& l : levels) {
      std::vector<std::optional<ClaimRun>> each;
      for (int r = 0; r < runs; ++r)
        each.push_back(run_of(l.fp + (r % 2 ? -noise : noise), l.fn, s == 0 ? fn_rise : 0));
      d.runs[s].push_back(std::move(each));
    }
  return d;
}

std::map<std::string, ClaimResult> by_id(const std::vector<ClaimResult>& results) {
  std::map<std::string, ClaimResult> out;
  for (const auto& r : results) out[r.claim->id] = r;
  return out;
}

const std::vector<int> kMedians{15, 30, 60, 120, 240};

ClaimOptions seeded(std::uint64_t seed) {
  ClaimOptions o;
  o.seed = seed;
  return o;
}

TEST(Claims, PaperLikeSliceHasTheKnownVerdicts) {
  // Overall error E = avg FP + avg FN: M15 .155, M30 .115, M60 .135, M120 .175, M240 .255.
  const auto r = by_id(evaluate_claims(
      slice(kMedians, {{0.10, 0.05}, {0.08, 0.03}, {0.09, 0.04}, {0.05, 0.12}, {0.15, 0.10}}, 30,
            0.005, 0.01),
      seeded(7)));
  const auto holds = [&](const char* id, double d) {
    EXPECT_EQ(r.at(id).verdict, Verdict::holds) << id;
    EXPECT_NEAR(*r.at(id).observed, d, 1e-9) << id;
    EXPECT_DOUBLE_EQ(*r.at(id).chance, 1.0) << id;  // every 3-run subset shows it
  };
  holds("m240_highest_fp", 0.15 - 0.10);
  holds("rates_at_most_016", 0.16 - 0.15);  // the FN peaks at M120's 0.12 + 0.01 = 0.13
  holds("m240_highest_fp_below_016", 0.01);
  holds("m30_best", 0.135 - 0.115);
  holds("m15_worse_than_m30", 0.155 - 0.115);
  holds("m120_lowest_fp", 0.08 - 0.05);
  holds("m120_fn_among_highest", 0.125 - 0.055);  // the second highest other: M15's
  holds("fn_rises", 0.01);
  holds("less_rise_true_pose", (0 + 0.01) / 2);  // FP rises by 0 on both, FN by 0.01 and 0
  EXPECT_EQ(r.at("fp_start_below_014").verdict, Verdict::refuted);
  EXPECT_NEAR(*r.at("fp_start_below_014").observed, 0.14 - 0.15, 1e-9);
  EXPECT_DOUBLE_EQ(*r.at("fp_start_below_014").chance, 0.0);
  // FN has no noise: M30's 0.035 against M60's 0.045 in every resample and subset.
  EXPECT_EQ(r.at("m60_lowest_fn").verdict, Verdict::refuted);
  EXPECT_NEAR(r.at("m60_lowest_fn").ci->upper, -0.01, 1e-9);
  EXPECT_EQ(r.at("m60_lowest_fn_high_fp").verdict, Verdict::refuted);
  // Flat FP: a rise of exactly 0 never shows (strict) and is not refuted either.
  EXPECT_EQ(r.at("fp_rises").verdict, Verdict::undecided);
  EXPECT_DOUBLE_EQ(*r.at("fp_rises").chance, 0.0);
  EXPECT_EQ(r.at("rates_rise").verdict, Verdict::undecided);
  EXPECT_EQ(r.at("m30_best").draws, 1000u);
  EXPECT_FALSE(r.at("m30_best").exhaustive);
}

TEST(Claims, MonotoneTradeOffRefutesThePapersOrdering) {
  // FP falls and FN climbs with the median, as dcabot's 30-run study found.
  const auto r = by_id(evaluate_claims(
      slice(kMedians, {{0.21, 0.10}, {0.19, 0.11}, {0.16, 0.13}, {0.14, 0.18}, {0.10, 0.28}}, 30,
            0.004, 0.02),
      seeded(7)));
  for (const char* id : {"m240_highest_fp", "rates_at_most_016", "fp_start_below_014",
                         "m120_lowest_fp", "m60_lowest_fn", "m30_best", "m60_fp_among_highest"}) {
    EXPECT_EQ(r.at(id).verdict, Verdict::refuted) << id;
    EXPECT_DOUBLE_EQ(*r.at(id).chance, 0.0) << id;
  }
  EXPECT_NEAR(*r.at("m240_highest_fp").observed, 0.10 - 0.21, 1e-9);
  EXPECT_NEAR(*r.at("m120_lowest_fp").observed, 0.10 - 0.14, 1e-9);
  // M15 (E .31 + .01) against M30 (.30 + .01): worse, as the paper says.
  EXPECT_EQ(r.at("m15_worse_than_m30").verdict, Verdict::holds);
  EXPECT_EQ(r.at("m120_fn_among_highest").verdict, Verdict::holds);  // second to M240's
}

TEST(Claims, ThreeRunChanceIsCountedOverEveryCombination) {
  // Two medians, four runs each: M15's FP is 0.10 in every run; M240's is
  // 0.12, 0.12, 0.12, 0.00. Of M240's four 3-run subsets only the one without
  // run 3 has the higher mean (0.12 > 0.10; the others 0.08): a chance of 1/4,
  // whatever M15's subset.
  ClaimData d = slice({15, 240}, {{0.10, 0.1}, {0.12, 0.1}}, 4, 0, 0);
  for (int s = 0; s < 2; ++s) d.runs[s][1][3] = run_of(0.0, 0.1);
  const auto r = by_id(evaluate_claims(d, seeded(1)));
  const ClaimResult& c = r.at("m240_highest_fp");
  EXPECT_TRUE(c.exhaustive);
  EXPECT_EQ(c.draws, 16u);  // C(4, 3) x C(4, 3)
  EXPECT_DOUBLE_EQ(*c.chance, 0.25);
  EXPECT_NEAR(*c.observed, 0.09 - 0.10, 1e-12);
  // The bootstrap interval of D spans both signs: undecided.
  EXPECT_EQ(c.verdict, Verdict::undecided);
  EXPECT_LT(c.ci->lower, 0);
  EXPECT_GT(c.ci->upper, 0);
}

TEST(Claims, StatementsWithoutTheirMedianAreNotApplicable) {
  const auto r = by_id(evaluate_claims(slice({15, 60}, {{0.2, 0.1}, {0.1, 0.2}}, 5, 0.01, 0)));
  for (const char* id : {"m240_highest_fp", "m240_highest_fp_below_016", "m30_best",
                         "m15_worse_than_m30", "m120_lowest_fp", "m60_fp_among_highest"}) {
    EXPECT_EQ(r.at(id).verdict, Verdict::not_applicable) << id;
    EXPECT_FALSE(r.at(id).chance.has_value()) << id;
  }
  EXPECT_EQ(r.at("m60_lowest_fn").verdict, Verdict::refuted);
  EXPECT_EQ(r.at("fp_start_below_014").verdict, Verdict::refuted);  // M15 starts at 0.2
}

TEST(Claims, SameSeedSameResultsAndUndefinedRatesAreCounted) {
  ClaimData d =
      slice(kMedians, {{0.1, 0.1}, {0.1, 0.1}, {0.1, 0.1}, {0.1, 0.1}, {0.1, 0.1}}, 6, 0.02, 0);
  for (int s = 0; s < 2; ++s)  // M30's FN undefined in runs 0-2
    for (int run = 0; run < 3; ++run) d.runs[s][1][run]->fn.fill(std::nullopt);
  const auto a = evaluate_claims(d, seeded(3));
  const auto b = evaluate_claims(d, seeded(3));
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].ci.has_value(), b[i].ci.has_value());
    if (a[i].ci) {
      EXPECT_EQ(a[i].ci->lower, b[i].ci->lower);
    }
    EXPECT_EQ(a[i].chance, b[i].chance);
  }
  // M30's FN is undefined in the subset of runs 0-2 only: 1 of its C(6, 3) = 20 subsets.
  const auto r = by_id(a);
  EXPECT_EQ(r.at("m30_best").draws, 1000u);
  EXPECT_GT(r.at("m30_best").undefined_draws, 0u);
  EXPECT_LT(r.at("m30_best").undefined_draws, 150u);  // about 1000 / 20
  EXPECT_EQ(r.at("m240_highest_fp").undefined_draws, 0u);
}

TEST(Claims, RunsAreReadAtTheirLastReportBeforeEachTime) {
  std::vector<FpfnRow> rows;
  for (int t = 30; t <= 600; t += 30) {
    FpfnRow row;
    row.t_s = t;
    row.fp_rate = t / 1000.0;
    if (t >= 120) row.fn_rate = t / 2000.0;
    rows.push_back(row);
  }
  rows.back().t_s = 600.0000004;  // written with six decimals after a float sum
  const ClaimRun r = claim_run(rows, claim_times(600));
  EXPECT_DOUBLE_EQ(*r.fp[0], 0.060);  // t = 60 s
  EXPECT_FALSE(r.fn[0].has_value());  // undefined before 120 s
  EXPECT_DOUBLE_EQ(*r.fn[1], 0.060);
  EXPECT_DOUBLE_EQ(*r.fp[9], 0.600);
  const ClaimRun early = claim_run(rows, claim_times(20));  // every time before the first row
  EXPECT_FALSE(early.fp[9].has_value());
}

}  // namespace
}  // namespace dcabot::analysis
