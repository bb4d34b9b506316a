// SimDevice: lockstep timing, sensor schedules and commands.
#include <gtest/gtest.h>

#include <numbers>

#include "analytic.hpp"
#include "dcabot/sim/sim_device.hpp"

namespace dcabot::sim {
namespace {

config::Config test_config(bool noise) {
  config::Config c;
  c.scenario = test::oates_pen();
  c.scenario.start = {1.0, 1.5, 0};
  c.sensors.noise = noise;
  return c;
}

TEST(SimDevice, FramesAdvanceOneControlPeriodWithSensorsOnSchedule) {
  const config::Config c = test_config(false);  // the device refers to it
  SimDevice dev(c, 1, {.camera = false});
  const robot::SensorFrame f1 = dev.read();
  EXPECT_NEAR(f1.stamp_s, 0.1, 1e-12);  // the first read has already advanced
  ASSERT_TRUE(f1.encoders && f1.laser);
  EXPECT_NEAR(f1.laser->stamp_s, 0.1, 1e-12);
  EXPECT_FALSE(f1.camera.has_value());
  // Each array fires every 40 ms: 0.04 and 0.08 s in the first 100 ms.
  ASSERT_EQ(f1.sonar.size(), 4u);
  const int first[] = {0, 8, 1, 9};
  for (std::size_t i = 0; i < 4; ++i) {
    EXPECT_EQ(f1.sonar[i].index, first[i]);
    EXPECT_NEAR(f1.sonar[i].stamp_s, 0.04 * double(i / 2 + 1), 1e-12);
  }
  const robot::SensorFrame f2 = dev.read();
  ASSERT_EQ(f2.sonar.size(), 6u);  // 0.12, 0.16, 0.20 s
  EXPECT_EQ(f2.sonar.front().index, 2);
  EXPECT_EQ(f2.sonar.back().index, 12);
  EXPECT_NEAR(f2.sonar.back().stamp_s, 0.2, 1e-12);
}

TEST(SimDevice, CommandsMoveTheRobotAndTheEncodersCount) {
  const config::Config c = test_config(false);
  SimDevice dev(c, 1, {.camera = false});
  dev.write({0.3, 0.0});
  robot::SensorFrame f;
  for (int i = 0; i < 10; ++i) f = dev.read();
  EXPECT_NEAR(dev.true_pose().x_m, 1.3, 0.003);
  EXPECT_NEAR(dev.time_s(), 1.0, 1e-12);
  ASSERT_TRUE(f.true_pose.has_value());  // the frame carries the simulator's ground truth
  EXPECT_EQ(f.true_pose->x_m, dev.true_pose().x_m);
  EXPECT_EQ(f.true_pose->heading_deg, dev.true_pose().heading_deg);
  const double per_m =
      c.robot.body.ticks_per_rev / (std::numbers::pi * c.robot.body.wheel_diameter_m);
  EXPECT_EQ(f.encoders->left_ticks, static_cast<std::int64_t>(std::floor(0.3 * per_m)));
  EXPECT_EQ(f.encoders->right_ticks, f.encoders->left_ticks);
  dev.write({0.0, 0.5});
  for (int i = 0; i < 10; ++i) f = dev.read();
  EXPECT_NEAR(dev.true_pose().heading_deg, 0.5 / std::numbers::pi * 180, 0.3);
  dev.deactivate();
  const auto before = dev.true_pose();
  dev.read();
  EXPECT_NEAR(dev.true_pose().heading_deg, before.heading_deg, 1e-4);
  EXPECT_FALSE(f.stalled);
}

TEST(SimDevice, CameraFramesComeAtTheirRate) {
  config::Config c = test_config(false);
  c.sensors.camera.rate_hz = 5.0;
  SimDevice dev(c, 1);
  const auto f1 = dev.read();
  const auto f2 = dev.read();
  EXPECT_FALSE(f1.camera.has_value());
  ASSERT_TRUE(f2.camera.has_value());
  EXPECT_NEAR(f2.camera->stamp_s, 0.2, 1e-12);
  EXPECT_EQ(f2.camera->width_px, 320);
}

TEST(SimDevice, PushingAWallStallsAndIsRecorded) {
  config::Config c = test_config(false);
  c.scenario.start = {2.6, 1.5, 0};
  SimDevice dev(c, 1, {.camera = false});
  dev.write({0.3, 0.0});
  robot::SensorFrame f;
  for (int i = 0; i < 20; ++i) f = dev.read();
  EXPECT_TRUE(f.stalled);
  ASSERT_EQ(dev.collision_count(), 1);
  EXPECT_EQ(dev.collisions().front().object, "wall_east");
}

}  // namespace
}  // namespace dcabot::sim
