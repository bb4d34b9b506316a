// robot.localisation in the controller: dead reckoning passes the odometry
// through; mcl corrects a drifting odometry (the SIP-pose path a real P3-DX
// takes) with exact scans of the analytic pen, and the antigen follows it.
#include "dcabot/robot/localiser.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "dcabot/common/units.hpp"
#include "dcabot/robot/controller.hpp"
#include "dcabot/robot_io/antigen.hpp"
#include "pen_world.hpp"
#include "vision_fixture.hpp"

namespace dcabot::robot {
namespace {

constexpr double kPi = std::numbers::pi;

config::Config pen_config(config::LocalisationMethod method) {
  config::Config c;
  c.scenario = test::default_pen();
  c.robot.localisation.method = method;
  return c;
}

Controller make_controller(const config::Config& c) {
  return Controller(c, Vision(c.robot.vision, test::pink_training_bgr()), 1, 2, nullptr, nullptr,
                    3);
}

/// The robot drives a circle of radius 0.8 m about the pen's centre, 0.2 m/s;
/// its firmware's pose (the frame's odometry) turns 2% too fast, so it drifts.
SensorFrame frame_at(int k, const config::Config& c) {
  const double t = 0.1 * k, omega = 0.25, a = omega * t;
  const double x = 1.5 + 0.8 * std::sin(a), y = 1.5 - 0.8 * std::cos(a), heading = a;
  SensorFrame f;
  f.stamp_s = t;
  const double b = 1.02 * a;  // the firmware's drifting arc, about its own start (0, 0, 0)
  f.odometry = OdometryReading{
      t, 0.8 * std::sin(b) / 1.02, 0.8 * (1 - std::cos(b)) / 1.02, b, 0.2, 1.02 * omega};
  f.laser = test::pen_scan(t, x, y, heading, c.sensors.laser.mount_x_m, nullptr);
  f.true_pose = config::Pose2{x, y, rad_to_deg(heading)};
  return f;
}

TEST(Localiser, DeadReckoningBelievesTheOdometry) {
  config::Config c = pen_config(config::LocalisationMethod::dead_reckoning);
  c.scenario.start = {1.5, 0.7, 0};
  Controller controller = make_controller(c);
  EXPECT_EQ(controller.localiser().mcl(), nullptr);
  for (int k = 1; k <= 50; ++k) {
    const CycleRecord r = controller.step(frame_at(k, c));
    EXPECT_EQ(r.est_x_m, r.x_m);
    EXPECT_EQ(r.est_y_m, r.y_m);
    EXPECT_EQ(r.est_heading_deg, r.heading_deg);
  }
}

TEST(Localiser, MclHoldsTheTruePoseWhileTheOdometryDrifts) {
  config::Config c = pen_config(config::LocalisationMethod::mcl);
  c.scenario.start = {1.5, 0.7, 0};  // the circle's start
  Controller controller = make_controller(c);
  ASSERT_NE(controller.localiser().mcl(), nullptr);
  double worst_mcl_m = 0, final_dr_m = 0;
  for (int k = 1; k <= 250; ++k) {  // 25 s: a full turn is 25.1 s
    const SensorFrame f = frame_at(k, c);
    const CycleRecord r = controller.step(f);
    const double mcl_m = std::hypot(r.est_x_m - f.true_pose->x_m, r.est_y_m - f.true_pose->y_m);
    worst_mcl_m = std::max(worst_mcl_m, mcl_m);
    final_dr_m = std::hypot(r.x_m - f.true_pose->x_m, r.y_m - f.true_pose->y_m);
    EXPECT_EQ(r.antigen, antigen_id(c.robot.antigen, r.est_x_m, r.est_y_m, r.est_heading_deg));
  }
  EXPECT_GT(controller.localiser().mcl()->updates(), 50u);
  EXPECT_GT(final_dr_m, 0.05);  // 2% of a turn: 7 deg of heading, centimetres off
  EXPECT_LT(worst_mcl_m, 0.04);
}

TEST(Localiser, KeysReachTheFilterByName) {
  config::LocalisationSpec s;
  s.particles = 11, s.alpha1 = 0.1, s.alpha2 = 0.2, s.alpha3 = 0.3, s.alpha4 = 0.4;
  s.z_hit = 0.6, s.z_rand = 0.3, s.sigma_hit = 0.07, s.laser_max_beams = 13;
  s.update_min_d = 0.08, s.update_min_a = 0.09, s.initial_sigma_xy = 0.01;
  s.initial_sigma_heading = 0.02, s.recovery_alpha_slow = 0.001, s.recovery_alpha_fast = 0.1;
  const MclParams p = mcl_params(s);
  EXPECT_EQ(p.particles, 11);
  EXPECT_EQ(p.alpha1, 0.1);
  EXPECT_EQ(p.alpha2, 0.2);
  EXPECT_EQ(p.alpha3, 0.3);
  EXPECT_EQ(p.alpha4, 0.4);
  EXPECT_EQ(p.z_hit, 0.6);
  EXPECT_EQ(p.z_rand, 0.3);
  EXPECT_EQ(p.sigma_hit, 0.07);
  EXPECT_EQ(p.laser_max_beams, 13);
  EXPECT_EQ(p.update_min_d, 0.08);
  EXPECT_EQ(p.update_min_a, 0.09);
  EXPECT_EQ(p.initial_sigma_xy, 0.01);
  EXPECT_EQ(p.initial_sigma_heading, 0.02);
  EXPECT_EQ(p.recovery_alpha_slow, 0.001);
  EXPECT_EQ(p.recovery_alpha_fast, 0.1);
  config::LaserSpec laser;
  laser.mount_x_m = 0.03, laser.range_max_m = 7;
  EXPECT_EQ(laser_mount(laser).x_m, 0.03);
  EXPECT_EQ(laser_mount(laser).range_max_m, 7);
}

}  // namespace
}  // namespace dcabot::robot
