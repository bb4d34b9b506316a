// The deterministic DCA (Greensmith & Aickelin 2008) on a worked example.
// danger' = pamp + danger; csm = danger' + safe; k = danger' - 2 * safe.
#include <gtest/gtest.h>

#include <vector>

#include "dcabot/dca/dca.hpp"
#include "dcabot/dca/mcav.hpp"

namespace dcabot::dca {
namespace {

Params ddca(double threshold) {
  Params p;
  p.variant = Variant::deterministic;
  p.cells = 1;
  p.thresholds = {threshold};
  p.assignment = Assignment::round_robin;
  return p;
}

TEST(Ddca, Outputs) {
  // P=1, D=2, S=3: danger' 3, csm 6, k = 3 - 6 = -3; with safe_weight 0.5: k = 1.5.
  const DdcaOutputs out = ddca_outputs(DdcaWeights{}, {1, 2, 3});
  EXPECT_DOUBLE_EQ(out.csm, 6.0);
  EXPECT_DOUBLE_EQ(out.k, -3.0);
  EXPECT_DOUBLE_EQ(ddca_outputs(DdcaWeights{0.5}, {1, 2, 3}).k, 1.5);
}

TEST(Ddca, WorkedExample) {
  Dca dca(ddca(10.0), 1);
  std::vector<Presentation> out;
  // Cycle 1: P=1, D=2, S=3 -> csm 6, k -3. Total csm 6 <= 10.
  const AntigenInput a5{5, 2, 0};
  dca.cycle(0.1, {1, 2, 3}, &a5, out);
  EXPECT_TRUE(out.empty());
  EXPECT_DOUBLE_EQ(dca.cell(0).k, -3.0);
  // Cycle 2: P=4, D=0, S=1 -> csm 5, k 4 - 2 = 2. Totals csm 11 > 10, k -1:
  // migrates, context 0. (The classic DCA would have CSM 2 + 2 = 4: no migration.)
  dca.cycle(0.2, {4, 0, 1}, nullptr, out);
  ASSERT_EQ(out.size(), 2u);
  EXPECT_EQ(out[0].context, 0);
  EXPECT_EQ(out[1].context, 0);
  EXPECT_EQ(out[0].antigen, 5u);
  EXPECT_EQ(out[0].t_s, 0.2);
  // Cycle 3: P=5, D=5, S=1 -> csm 11 > 10 at once, k 10 - 2 = 8 > 0: context 1.
  const AntigenInput a6{6, 1, 2};
  dca.cycle(0.3, {5, 5, 1}, &a6, out);
  ASSERT_EQ(out.size(), 3u);
  EXPECT_EQ(out[2].antigen, 6u);
  EXPECT_EQ(out[2].context, 1);
  EXPECT_EQ(out[2].origin, 2u);
  // Each copy carries its cell's k total: -1 for both copies of 5, 8 for 6.
  EXPECT_DOUBLE_EQ(out[0].k, -1.0);
  EXPECT_DOUBLE_EQ(out[1].k, -1.0);
  EXPECT_DOUBLE_EQ(out[2].k, 8.0);
}

TEST(Ddca, KAlphaIsTheMeanKOfThePresentingCells) {
  // Type 7 presented by a cell of k -1 (cycles 1-2 of the worked example) and one of 8.
  Dca dca(ddca(10.0), 1);
  std::vector<Presentation> out;
  const AntigenInput a7{7, 1, 0};
  dca.cycle(0.1, {1, 2, 3}, &a7, out);
  dca.cycle(0.2, {4, 0, 1}, nullptr, out);
  dca.cycle(0.3, {5, 5, 1}, &a7, out);
  ASSERT_EQ(out.size(), 2u);
  McavTable table;
  for (const Presentation& p : out) table.add(p);
  EXPECT_DOUBLE_EQ(table.find(7)->k_alpha(), 3.5);  // (-1 + 8) / 2
  EXPECT_DOUBLE_EQ(table.find(7)->mcav(), 0.5);
  // The classic DCA keeps no k: its presentations carry 0.
  Params classic = ddca(1.0);
  classic.variant = Variant::classic;
  Dca c(classic, 1);
  std::vector<Presentation> classic_out;
  c.cycle(0.1, {50, 50, 0}, &a7, classic_out);
  ASSERT_EQ(classic_out.size(), 1u);
  EXPECT_EQ(classic_out[0].k, 0.0);
}

TEST(Ddca, ZeroKIsNormalAndEqualCsmDoesNotMigrate) {
  // P=0, D=2, S=1: csm 3 = threshold (no migration), k 0. Next cycle: csm 6 > 3,
  // k total 0: not > 0, so context 0.
  Dca dca(ddca(3.0), 1);
  std::vector<Presentation> out;
  const AntigenInput a{1, 1, 0};
  dca.cycle(0, {0, 2, 1}, &a, out);
  EXPECT_TRUE(out.empty());
  dca.cycle(1, {0, 2, 1}, nullptr, out);
  ASSERT_EQ(out.size(), 1u);
  EXPECT_EQ(out[0].context, 0);
}

}  // namespace
}  // namespace dcabot::dca
