// Driving: wheel speeds give the arcs of a differential drive (noise off).
#include <gtest/gtest.h>

#include "analytic.hpp"
#include "dcabot/sim/world.hpp"

namespace dcabot::sim {
namespace {

TEST(Drive, EqualWheelSpeedsDriveAStraightLine) {
  World world(test::oates_pen(), {}, 100.0, {0.5, 1.5, 0});
  world.set_wheel_speeds(0.3, 0.3);
  for (int i = 0; i < 500; ++i) world.step();
  EXPECT_NEAR(world.time_s(), 5.0, 1e-9);
  const config::Pose2 p = world.pose();
  EXPECT_NEAR(p.x_m - 0.5, 1.5, 0.01 * 1.5);
  EXPECT_NEAR(p.y_m, 1.5, 1e-3);
  EXPECT_NEAR(p.heading_deg, 0.0, 1e-3);
}

TEST(Drive, ConstantSpeedAndTurnRateDriveACircle) {
  const config::BodySpec body;
  const double v = 0.2, omega = 0.5, radius_m = v / omega;  // R = 0.4 m
  World world(test::oates_pen(), body, 100.0, {1.5, 1.5 - radius_m, 0});
  world.set_wheel_speeds(v - omega * body.wheel_base_m / 2, v + omega * body.wheel_base_m / 2);
  const int steps = static_cast<int>(std::lround(2 * std::numbers::pi / omega * 100));
  for (int i = 1; i <= steps; ++i) {
    world.step();
    const config::Pose2 p = world.pose();
    ASSERT_NEAR(std::hypot(p.x_m - 1.5, p.y_m - 1.5), radius_m, 0.01 * radius_m) << "step " << i;
    if (i == steps / 4) {
      // A quarter of the circle: heading 90 deg at the circle's rightmost point.
      EXPECT_NEAR(p.heading_deg, omega * i * 0.01 / test::kDeg, 0.01 * 90);
    }
  }
  const config::Pose2 end = world.pose();
  EXPECT_NEAR(end.x_m, 1.5, 0.01 * radius_m);
  EXPECT_NEAR(end.y_m, 1.5 - radius_m, 0.01 * radius_m);
}

TEST(Drive, OppositeWheelsTurnOnTheSpot) {
  const config::BodySpec body;
  World world(test::oates_pen(), body, 100.0, {1.5, 1.5, 0});
  const double omega = 1.0;  // rad/s
  world.set_wheel_speeds(-omega * body.wheel_base_m / 2, omega * body.wheel_base_m / 2);
  for (int i = 0; i < 100; ++i) world.step();
  const config::Pose2 p = world.pose();
  EXPECT_NEAR(p.heading_deg, 1.0 / test::kDeg, 0.01 / test::kDeg);
  EXPECT_NEAR(p.x_m, 1.5, 1e-4);
  EXPECT_NEAR(p.y_m, 1.5, 1e-4);
  EXPECT_EQ(world.collision_count(), 0);
}

}  // namespace
}  // namespace dcabot::sim
