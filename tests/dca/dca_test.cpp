// The classic DCA on cycles computed by hand. Default weights give
// CSM = (2P + D + 2S) / 5, semi = 3S / 3 = S, mature = (2P + D - 3S) / 6.
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

#include "dcabot/dca/dca.hpp"

namespace dcabot::dca {
namespace {

Params fixed(std::vector<double> thresholds) {
  Params p;
  p.cells = static_cast<int>(thresholds.size());
  p.thresholds = std::move(thresholds);
  p.assignment = Assignment::round_robin;
  return p;
}

void expect_presentation(const Presentation& p, double t_s, int cell, AntigenType antigen,
                         std::uint64_t origin, int context) {
  EXPECT_EQ(p.t_s, t_s);
  EXPECT_EQ(p.cell, cell);
  EXPECT_EQ(p.antigen, antigen);
  EXPECT_EQ(p.origin, origin);
  EXPECT_EQ(p.context, context);
}

TEST(ClassicOutputs, NormalisedByAbsoluteRowSums) {
  // P=10, D=20, S=5: CSM = (20+20+10)/5 = 10; semi = 15/3 = 5; mature = (20+20-15)/6 = 25/6.
  const Outputs out = classic_outputs(Weights{}, {10, 20, 5});
  EXPECT_DOUBLE_EQ(out.csm, 10.0);
  EXPECT_DOUBLE_EQ(out.semi, 5.0);
  EXPECT_DOUBLE_EQ(out.mature, 25.0 / 6.0);
  // Custom weights: row {1,-1,0} on P=3, D=7: (3-7)/2 = -2.
  Weights w;
  w.csm = {1, -1, 0};
  EXPECT_DOUBLE_EQ(classic_outputs(w, {3, 7, 100}).csm, -2.0);
}

TEST(ClassicDca, OneCellHandComputed) {
  Dca dca(fixed({10.0}), 1);
  std::vector<Presentation> out;
  // Cycle 1: P=0, D=10, S=5 -> CSM 4, semi 5, mature -5/6; 4 <= 10: stays.
  const AntigenInput a7{7, 3, 100};
  dca.cycle(0.1, {0, 10, 5}, &a7, out);
  EXPECT_TRUE(out.empty());
  EXPECT_DOUBLE_EQ(dca.cell(0).csm, 4.0);
  EXPECT_DOUBLE_EQ(dca.cell(0).semi, 5.0);
  EXPECT_DOUBLE_EQ(dca.cell(0).mature, -5.0 / 6.0);
  EXPECT_EQ(dca.cell(0).antigen_held, 3u);
  // Cycle 2: P=10, D=20, S=0 -> CSM 8 (total 12 > 10), semi 0 (total 5),
  // mature 40/6 (total 35/6 = 5.83 > 5): migrates mature with all 5 copies.
  const AntigenInput a8{8, 2, 101};
  dca.cycle(0.2, {10, 20, 0}, &a8, out);
  ASSERT_EQ(out.size(), 5u);
  for (int i = 0; i < 3; ++i) expect_presentation(out[i], 0.2, 0, 7, 100, 1);
  for (int i = 3; i < 5; ++i) expect_presentation(out[i], 0.2, 0, 8, 101, 1);
  // Reset: totals and store empty, the fixed threshold kept.
  EXPECT_EQ(dca.cell(0).csm, 0.0);
  EXPECT_EQ(dca.cell(0).semi, 0.0);
  EXPECT_EQ(dca.cell(0).mature, 0.0);
  EXPECT_EQ(dca.cell(0).antigen_held, 0u);
  EXPECT_EQ(dca.cell(0).threshold, 10.0);
}

TEST(ClassicDca, TwoCellsRoundRobinAndSemiMature) {
  Dca dca(fixed({3.0, 100.0}), 1);
  std::vector<Presentation> out;
  // Cycle 1: 3 copies of A go to cells 0, 1, 0. P=0, D=5, S=0 -> CSM 1.
  const AntigenInput a{1, 3, 0};
  dca.cycle(1.0, {0, 5, 0}, &a, out);
  EXPECT_TRUE(out.empty());
  // Cycle 2: 2 copies of B go to cells 1, 0. P=S=D=5 -> CSM 5, semi 5, mature 0.
  // Cell 0: CSM 6 > 3, semi 5 vs mature 5/6 -> semi-mature; presents A, A, B.
  const AntigenInput b{2, 2, 1};
  dca.cycle(2.0, {5, 5, 5}, &b, out);
  ASSERT_EQ(out.size(), 3u);
  expect_presentation(out[0], 2.0, 0, 1, 0, 0);
  expect_presentation(out[1], 2.0, 0, 1, 0, 0);
  expect_presentation(out[2], 2.0, 0, 2, 1, 0);
  EXPECT_EQ(dca.cell(1).antigen_held, 2u);  // CSM 6 <= 100
  EXPECT_DOUBLE_EQ(dca.cell(1).csm, 6.0);
}

TEST(ClassicDca, CellsPresentInIndexOrder) {
  Dca dca(fixed({3.0, 3.0}), 1);
  std::vector<Presentation> out;
  const AntigenInput a{1, 3, 0};
  dca.cycle(1.0, {0, 5, 0}, &a, out);
  const AntigenInput b{2, 2, 1};
  dca.cycle(2.0, {5, 5, 5}, &b, out);
  // Cell 0 held A, A, B; cell 1 held A, B; both migrate in cycle 2.
  ASSERT_EQ(out.size(), 5u);
  const int cells[] = {0, 0, 0, 1, 1};
  const AntigenType types[] = {1, 1, 2, 1, 2};
  for (int i = 0; i < 5; ++i) {
    EXPECT_EQ(out[i].cell, cells[i]);
    EXPECT_EQ(out[i].antigen, types[i]);
  }
}

TEST(ClassicDca, TieBetweenSemiAndMatureIsSemiMature) {
  // P=0, D=9, S=1: semi 1, mature (9-3)/6 = 1: a tie -> context 0. CSM 11/5 > 0.5.
  Dca dca(fixed({0.5}), 1);
  std::vector<Presentation> out;
  const AntigenInput a{4, 1, 0};
  dca.cycle(0.0, {0, 9, 1}, &a, out);
  ASSERT_EQ(out.size(), 1u);
  EXPECT_EQ(out[0].context, 0);
  // One step more danger breaks the tie: P=0, D=10, S=1 -> mature 7/6 > 1.
  dca.cycle(0.1, {0, 10, 1}, &a, out);
  ASSERT_EQ(out.size(), 2u);
  EXPECT_EQ(out[1].context, 1);
}

TEST(ClassicDca, ThresholdExactlyReachedDoesNotMigrate) {
  // P=0, D=10, S=5 -> CSM exactly 4 = threshold: no migration; the next cycle's 8 > 4 does.
  Dca dca(fixed({4.0}), 1);
  std::vector<Presentation> out;
  const AntigenInput a{9, 2, 0};
  dca.cycle(0.0, {0, 10, 5}, &a, out);
  EXPECT_TRUE(out.empty());
  EXPECT_EQ(dca.cell(0).csm, 4.0);
  dca.cycle(0.1, {0, 10, 5}, nullptr, out);
  EXPECT_EQ(out.size(), 2u);
}

TEST(ClassicDca, MigrationWithoutAntigenStillResets) {
  Dca dca(fixed({1.0}), 1);
  std::vector<Presentation> out;
  dca.cycle(0.0, {0, 10, 0}, nullptr, out);  // CSM 2 > 1, nothing held
  EXPECT_TRUE(out.empty());
  EXPECT_EQ(dca.cell(0).csm, 0.0);
}

TEST(ClassicDca, FlushAtEnd) {
  Params p = fixed({100.0, 100.0, 100.0});
  std::vector<Presentation> out;
  const AntigenInput a{3, 2, 5};  // to cells 0 and 1; cell 2 holds nothing
  {
    Dca dca(p, 1);
    dca.cycle(0.0, {10, 0, 0}, &a, out);
    dca.finish(9.0, out);
    EXPECT_TRUE(out.empty()) << "flush_at_end is off";
    EXPECT_EQ(dca.cell(0).antigen_held, 1u);
  }
  p.flush_at_end = true;
  Dca dca(p, 1);
  // P=10: CSM 4, semi 0, mature 20/6 -> mature context.
  dca.cycle(0.0, {10, 0, 0}, &a, out);
  dca.finish(9.0, out);
  ASSERT_EQ(out.size(), 2u);
  expect_presentation(out[0], 9.0, 0, 3, 5, 1);
  expect_presentation(out[1], 9.0, 1, 3, 5, 1);
}

void expect_rejected(const Params& p, const std::string& key) {
  try {
    Dca dca(p, 1);
    ADD_FAILURE() << "accepted params, expected rejection of " << key;
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find(key), std::string::npos) << e.what();
  }
}

TEST(ClassicDca, InvalidParamsRejected) {
  Params p;
  p.cells = 0;
  expect_rejected(p, "dca.cells: expected an integer in 1..100000, got 0");
  p.cells = -3;
  expect_rejected(p, "dca.cells: expected an integer in 1..100000, got -3");
  p = Params{};
  p.thresholds = {1, 2, 3};
  expect_rejected(p, "dca.thresholds: expected one threshold per cell (100), got 3");
  p = fixed({1.0, -2.0});
  expect_rejected(p, "dca.thresholds");
  p = Params{};
  p.migration_median = 0;
  expect_rejected(p, "dca.migration.median");
  p = Params{};
  p.migration_spread = 1.5;
  expect_rejected(p, "dca.migration.spread");
  // The same range as the YAML reader's: a spread of 1 allows a threshold of 0.
  p.migration_spread = 1.0;
  expect_rejected(p, "dca.migration.spread: expected a number in 0..1 (1 excluded), got 1");
  p = Params{};
  p.weights.csm = {2, std::nan(""), 2};
  expect_rejected(p, "dca.weights.csm[1]: expected a number in -1000..1000, got nan");
  p = Params{};
  p.weights.semi = {0, 0, 0};
  expect_rejected(p, "dca.weights.semi");
  p = Params{};
  p.ddca.safe_weight = -1;
  expect_rejected(p, "dca.ddca.safe_weight");
  EXPECT_NO_THROW(validate_params(Params{}));
}

TEST(ClassicDca, NegativeCopiesRejected) {
  Dca dca(fixed({1.0}), 1);
  std::vector<Presentation> out;
  const AntigenInput bad{1, -1, 0};
  EXPECT_THROW(dca.cycle(0.0, {}, &bad, out), std::invalid_argument);
  EXPECT_THROW(dca.cell(1), std::out_of_range);
}

}  // namespace
}  // namespace dcabot::dca
