// The laser against closed-form ray casts: walls, the tall cylinder B, and
// the short cylinder A that lies below the scan plane.
#include <gtest/gtest.h>

#include "analytic.hpp"
#include "dcabot/sim/sensors.hpp"

namespace dcabot::sim {
namespace {

using test::kDeg;

class LaserTest : public ::testing::TestWithParam<config::Pose2> {};

TEST_P(LaserTest, RangesEqualAnalyticCastsWithinOneMillimetre) {
  const config::ScenarioSpec scenario = test::oates_pen();
  const config::BodySpec body;
  const config::LaserSpec spec;
  const config::Pose2 pose = GetParam();
  World world(scenario, body, 100.0, pose);
  const robot::LaserScan scan = scan_laser(world, spec, 0.0, nullptr);
  ASSERT_EQ(scan.range_m.size(), 181u);
  EXPECT_NEAR(scan.angle_min_rad, -90 * kDeg, 1e-12);
  EXPECT_NEAR(scan.angle_increment_rad, 1 * kDeg, 1e-12);
  const double h = pose.heading_deg * kDeg;
  const Eigen::Vector3d origin{pose.x_m + spec.mount_x_m * std::cos(h),
                               pose.y_m + spec.mount_x_m * std::sin(h), spec.height_m};
  for (int i = 0; i < 181; ++i) {
    const double a = h + (i - 90) * kDeg;
    const double truth = test::cast(scenario, origin, {std::cos(a), std::sin(a), 0.0});
    EXPECT_NEAR(scan.range_m[std::size_t(i)], std::min(truth, spec.range_max_m), 1e-3)
        << "beam " << i;
  }
}

INSTANTIATE_TEST_SUITE_P(Poses, LaserTest,
                         ::testing::Values(config::Pose2{1.5, 0.4, 90}, config::Pose2{1.5, 1.5, 0},
                                           config::Pose2{0.6, 0.7, 37.5},
                                           config::Pose2{2.5, 2.4, -135},
                                           config::Pose2{1.6, 1.2, -30}));

TEST(Laser, PassesOverCylinderAAndHitsCylinderB) {
  const config::ScenarioSpec scenario = test::oates_pen();
  const config::LaserSpec spec;
  // Facing +x from y = 2.1: A (0.25 m tall) is 0.5 m ahead, the east wall 2.1 m.
  World over_a(scenario, {}, 100.0, {0.38, 2.1, 0});
  const auto scan_a = scan_laser(over_a, spec, 0.0, nullptr);
  EXPECT_NEAR(scan_a.range_m[90], 3.0 - (0.38 + spec.mount_x_m), 1e-3);
  // Facing +x from y = 0.9: B (0.6 m tall) is hit on its near face.
  World at_b(scenario, {}, 100.0, {1.38, 0.9, 0});
  const auto scan_b = scan_laser(at_b, spec, 0.0, nullptr);
  EXPECT_NEAR(scan_b.range_m[90], 2.0 - (1.38 + spec.mount_x_m), 1e-3);
}

TEST(Laser, NoiseHasTheConfiguredSpreadAndIsSeeded) {
  const config::ScenarioSpec scenario = test::oates_pen();
  const config::LaserSpec spec;
  World world(scenario, {}, 100.0, {1.5, 1.5, 0});
  const auto exact = scan_laser(world, spec, 0.0, nullptr);
  Rng rng(derive_seed(7, "laser"));
  double sum = 0, sum2 = 0;
  int n = 0;
  for (int k = 0; k < 40; ++k) {
    const auto noisy = scan_laser(world, spec, 0.0, &rng);
    for (std::size_t i = 0; i < exact.range_m.size(); ++i) {
      const double e = double(noisy.range_m[i]) - double(exact.range_m[i]);
      sum += e;
      sum2 += e * e;
      ++n;
    }
  }
  const double mean = sum / n, sd = std::sqrt(sum2 / n - mean * mean);
  EXPECT_NEAR(mean, 0.0, 0.0005);
  EXPECT_NEAR(sd, spec.noise_sigma_m, 0.1 * spec.noise_sigma_m);
}

}  // namespace
}  // namespace dcabot::sim
