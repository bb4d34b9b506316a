// Dead reckoning against analytic wheel kinematics.
#include "dcabot/robot/odometry.hpp"

#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

namespace dcabot::robot {
namespace {

constexpr double kPi = std::numbers::pi;
const config::BodySpec kBody{};  // wheel 0.195 m, 19150 ticks/rev, base 0.357 m
const config::Pose2 kStart{1.5, 0.4, 90.0};
const double kMetresPerTick = kPi * 0.195 / 19150.0;

SensorFrame ticks(double t_s, std::int64_t left, std::int64_t right) {
  SensorFrame frame;
  frame.stamp_s = t_s;
  frame.encoders = EncoderReading{t_s, left, right};
  return frame;
}

TEST(DeadReckoning, StartsAtStartPose) {
  DeadReckoning odo(kBody, kStart);
  odo.update(ticks(0.0, 123456, -987));  // the first reading is only the baseline
  EXPECT_DOUBLE_EQ(odo.x_m(), 1.5);
  EXPECT_DOUBLE_EQ(odo.y_m(), 0.4);
  EXPECT_DOUBLE_EQ(odo.heading_deg(), 90.0);
  EXPECT_EQ(odo.v_mps(), 0.0);
}

TEST(DeadReckoning, EqualTicksDriveAStraightLine) {
  DeadReckoning odo(kBody, kStart);
  odo.update(ticks(0.0, 0, 0));
  for (int k = 1; k <= 10; ++k) odo.update(ticks(0.1 * k, 1915 * k, 1915 * k));
  // Ten tenths of a revolution: one wheel circumference straight along +y.
  EXPECT_NEAR(odo.x_m(), 1.5, 1e-12);
  EXPECT_NEAR(odo.y_m(), 0.4 + kPi * 0.195, 1e-12);
  EXPECT_NEAR(odo.heading_deg(), 90.0, 1e-12);
  EXPECT_NEAR(odo.v_mps(), 1915 * kMetresPerTick / 0.1, 1e-9);
  EXPECT_NEAR(odo.omega_radps(), 0.0, 1e-12);
}

TEST(DeadReckoning, OppositeTicksTurnInPlaceByTheAnalyticAngle) {
  DeadReckoning odo(kBody, kStart);
  odo.update(ticks(0.0, 0, 0));
  odo.update(ticks(0.5, -4000, 4000));
  // Each wheel rolls 4000 ticks on a circle of radius base/2: angle = 2 * arc / base.
  const double angle_rad = 2.0 * 4000 * kMetresPerTick / 0.357;
  EXPECT_NEAR(odo.x_m(), 1.5, 1e-12);
  EXPECT_NEAR(odo.y_m(), 0.4, 1e-12);
  EXPECT_NEAR(odo.heading_deg(), 90.0 + angle_rad * 180.0 / kPi, 1e-9);
  EXPECT_NEAR(odo.omega_radps(), angle_rad / 0.5, 1e-9);
  EXPECT_NEAR(odo.v_mps(), 0.0, 1e-12);
  odo.update(ticks(1.0, 40000, -40000));  // clockwise past 0: heading wraps into [0, 360)
  const double back_rad = 2.0 * 44000 * kMetresPerTick / 0.357;
  const double expected = std::fmod(90.0 + (angle_rad - back_rad) * 180.0 / kPi + 720.0, 360.0);
  EXPECT_NEAR(odo.heading_deg(), expected, 1e-9);
}

TEST(DeadReckoning, ConstantArcFollowsTheCircle) {
  // Right wheel faster: a CCW circle of radius R = base/2 * (r + l) / (r - l).
  DeadReckoning odo(kBody, config::Pose2{0.0, 0.0, 0.0});
  odo.update(ticks(0.0, 0, 0));
  const std::int64_t left = 300, right = 500;
  for (int k = 1; k <= 200; ++k) odo.update(ticks(0.01 * k, left * k, right * k));
  const double theta = 200.0 * (right - left) * kMetresPerTick / 0.357;
  const double radius = 0.357 / 2.0 * (right + left) / static_cast<double>(right - left);
  EXPECT_NEAR(odo.x_m(), radius * std::sin(theta), 1e-4);
  EXPECT_NEAR(odo.y_m(), radius * (1.0 - std::cos(theta)), 1e-4);
}

TEST(DeadReckoning, FirmwareOdometryIsPlacedAtTheStartPose) {
  DeadReckoning odo(kBody, kStart);
  SensorFrame frame;
  frame.odometry = OdometryReading{0.0, 5.0, -2.0, 1.0, 0.0, 0.0};
  odo.update(frame);
  EXPECT_NEAR(odo.x_m(), 1.5, 1e-12);
  EXPECT_NEAR(odo.y_m(), 0.4, 1e-12);
  // One metre ahead along the device heading, then a quarter turn left.
  frame.odometry =
      OdometryReading{1.0, 5.0 + std::cos(1.0), -2.0 + std::sin(1.0), 1.0 + kPi / 2, 0.25, 0.5};
  odo.update(frame);
  EXPECT_NEAR(odo.x_m(), 1.5, 1e-12);
  EXPECT_NEAR(odo.y_m(), 1.4, 1e-12);
  EXPECT_NEAR(odo.heading_deg(), 180.0, 1e-9);
  EXPECT_DOUBLE_EQ(odo.v_mps(), 0.25);
  EXPECT_DOUBLE_EQ(odo.omega_radps(), 0.5);
}

}  // namespace
}  // namespace dcabot::robot
