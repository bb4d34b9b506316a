// The deterministic DCA (Greensmith & Aickelin 2008) on a worked example.
// danger' = pamp + danger; csm = danger' + safe; k = danger' - 2 * safe.
#include <gtest/gtest.h>

#include <vector>

#include "dcabot/dca/dca.hpp"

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
