// Migration thresholds, antigen assignment and determinism.
#include <gtest/gtest.h>

#include <algorithm>
#include <vector>

#include "dcabot/common/rng.hpp"
#include "dcabot/dca/dca.hpp"
#include "dcabot/dca/replay.hpp"

namespace dcabot::dca {
namespace {

TEST(Thresholds, DrawnUniformlyInMedianPlusMinusSpread) {
  Params p;
  p.cells = 1000;
  p.migration_median = 30.0;  // M30: 15..45
  Dca dca(p, 42);
  std::vector<int> bins(10, 0);
  double lo = 1e9, hi = -1e9;
  for (int i = 0; i < p.cells; ++i) {
    const double t = dca.cell(i).threshold;
    ASSERT_GE(t, 15.0);
    ASSERT_LT(t, 45.0);
    lo = std::min(lo, t);
    hi = std::max(hi, t);
    ++bins[static_cast<std::size_t>((t - 15.0) / 3.0)];
  }
  // 1000 uniform draws: the extremes come within 1.5 of the ends and every
  // tenth of the range is hit (about 100 each; far from 0 or 200).
  EXPECT_LT(lo, 16.5);
  EXPECT_GT(hi, 43.5);
  for (int count : bins) {
    EXPECT_GT(count, 50);
    EXPECT_LT(count, 150);
  }
}

TEST(Thresholds, ComeFromTheInstanceRngInCellOrder) {
  Params p;
  p.cells = 5;
  p.migration_median = 15.0;
  p.migration_spread = 0.5;
  Dca dca(p, 7);
  Rng rng(7);
  for (int i = 0; i < p.cells; ++i) EXPECT_EQ(dca.cell(i).threshold, rng.uniform(7.5, 22.5));
}

TEST(Thresholds, ZeroSpreadGivesTheMedian) {
  Params p;
  p.cells = 3;
  p.migration_spread = 0.0;
  Dca dca(p, 1);
  for (int i = 0; i < 3; ++i) EXPECT_EQ(dca.cell(i).threshold, 30.0);
}

TEST(Thresholds, RedrawnAfterMigration) {
  Params p;
  p.cells = 1;
  p.migration_median = 1.0;  // 0.5..1.5
  Dca dca(p, 3);
  std::vector<Presentation> out;
  std::vector<double> seen{dca.cell(0).threshold};
  for (int i = 0; i < 5; ++i) {
    dca.cycle(i, {0, 10, 0}, nullptr, out);  // CSM 2 > any threshold: migrates
    EXPECT_EQ(dca.cell(0).csm, 0.0);
    seen.push_back(dca.cell(0).threshold);
  }
  for (double t : seen) {
    EXPECT_GE(t, 0.5);
    EXPECT_LT(t, 1.5);
  }
  std::sort(seen.begin(), seen.end());
  EXPECT_EQ(std::unique(seen.begin(), seen.end()), seen.end()) << "a threshold was not redrawn";
}

TEST(Assignment, RoundRobinNeverResets) {
  Params p;
  p.cells = 3;
  p.thresholds = {0.5, 1000, 1000};
  p.assignment = Assignment::round_robin;
  Dca dca(p, 1);
  std::vector<Presentation> out;
  // CSM 1 per cycle: cell 0 migrates every cycle, the others never.
  // Copies 0..6 go to cells 0,1 | 2,0 | 1,2,0.
  const AntigenInput a1{1, 2, 0}, a2{2, 2, 1}, a3{3, 3, 2};
  dca.cycle(0, {0, 5, 0}, &a1, out);
  dca.cycle(1, {0, 5, 0}, &a2, out);
  dca.cycle(2, {0, 5, 0}, &a3, out);
  ASSERT_EQ(out.size(), 3u);
  for (std::size_t i = 0; i < 3; ++i) {
    EXPECT_EQ(out[i].cell, 0);
    EXPECT_EQ(out[i].antigen, i + 1);
  }
  EXPECT_EQ(dca.cell(1).antigen_held, 2u);
  EXPECT_EQ(dca.cell(2).antigen_held, 2u);
}

TEST(Assignment, RandomIsUniformCellPerCopyFromTheRng) {
  Params p;
  p.cells = 4;
  p.thresholds = {1e9, 1e9, 1e9, 1e9};  // fixed: the Rng is used for assignment only
  Dca dca(p, 11);
  std::vector<Presentation> out;
  const AntigenInput a{1, 100, 0};
  for (int i = 0; i < 40; ++i) dca.cycle(i, {}, &a, out);
  Rng rng(11);
  std::vector<std::uint64_t> expected(4, 0);
  for (int i = 0; i < 4000; ++i) ++expected[rng.below(4)];
  for (int c = 0; c < 4; ++c) {
    EXPECT_EQ(dca.cell(c).antigen_held, expected[static_cast<std::size_t>(c)]);
    EXPECT_GT(expected[static_cast<std::size_t>(c)], 900u);  // about 1000 each
    EXPECT_LT(expected[static_cast<std::size_t>(c)], 1100u);
  }
}

std::string run_random(std::uint64_t seed) {
  Rng signal_rng(99);  // the stream is the same for every DCA seed
  std::vector<StreamRow> rows;
  for (int i = 0; i < 300; ++i) {
    StreamRow row;
    row.t_s = 0.1 * i;
    row.signals = {signal_rng.uniform(0, 50), signal_rng.uniform(0, 80), signal_rng.uniform(0, 80)};
    row.antigen = signal_rng.below(6);
    row.copies = static_cast<int>(2 + signal_rng.below(100));
    rows.push_back(row);
  }
  Params p;  // random assignment, drawn thresholds
  const ReplayResult result = replay(p, seed, rows);
  return presentations_csv(result.presentations) + mcav_csv(result.mcav);
}

TEST(Determinism, SameSeedSameBytesDifferentSeedDifferent) {
  const std::string a = run_random(2007);
  EXPECT_GT(a.size(), 1000u);
  EXPECT_EQ(a, run_random(2007));
  EXPECT_NE(a, run_random(2008));
}

}  // namespace
}  // namespace dcabot::dca
