// Subsumption: perception geometry, each layer, and the arbiter's priorities.
#include "dcabot/robot/behaviours.hpp"

#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

namespace dcabot::robot {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;
const config::ControllerSpec kSpec{};  // cruise 0.3, omega_max 45, stop 0.12, avoid 0.45

Perception clear_at(double t_s) {
  Perception p;
  p.t_s = t_s;
  return p;
}

TEST(Perceive, ClearancesFromTheBodyCircle) {
  const Perception p = perceive(2.0, {{0.5, 0.0}, {0.0, 0.6}, {0.5, 0.5}, {0.0, -0.4}}, 0.25);
  EXPECT_EQ(p.t_s, 2.0);
  EXPECT_NEAR(p.front_m, 0.25, 1e-12);  // (0.5, 0)
  EXPECT_NEAR(p.ahead_m, 0.25, 1e-12);  // min(0.25, 0.457 / cos 45)
  EXPECT_NEAR(p.left_m, 0.35, 1e-12);   // (0, 0.6) beats (0.5, 0.5)
  EXPECT_NEAR(p.right_m, 0.15, 1e-12);  // (0, -0.4) at -90 deg
  const Perception side = perceive(0.0, {{0.5, 0.5}}, 0.25);
  EXPECT_EQ(side.front_m, Perception::kClear);  // 45 deg is outside the front sector
  EXPECT_NEAR(side.ahead_m, (std::sqrt(0.5) - 0.25) / std::sqrt(0.5), 1e-12);
  EXPECT_EQ(perceive(0.0, {{-1.0, 0.0}}, 0.25).ahead_m, Perception::kClear);  // behind
}

TEST(ObstaclePoints, LaserAndSonarInRobotFrame) {
  LaserScan scan{0.0, -90 * kDeg, 90 * kDeg, 8.0, {1.0F, 2.0F, 8.0F}};
  const config::SonarSpec sonar{};
  std::vector<std::optional<double>> ranges(16);
  ranges[3] = 1.0;  // transducer 3: (0.166, 0.027), heading 10 deg
  ranges[5] = 5.0;  // range max: nothing heard
  const auto points = obstacle_points(scan, 0.02, ranges, sonar);
  ASSERT_EQ(points.size(), 3U);
  EXPECT_NEAR(points[0].x_m, 0.02, 1e-7);
  EXPECT_NEAR(points[0].y_m, -1.0, 1e-7);
  EXPECT_NEAR(points[1].x_m, 2.02, 1e-7);
  EXPECT_NEAR(points[1].y_m, 0.0, 1e-7);
  EXPECT_NEAR(points[2].x_m, 0.166 + std::cos(10 * kDeg), 1e-12);
  EXPECT_NEAR(points[2].y_m, 0.027 + std::sin(10 * kDeg), 1e-12);
}

TEST(Behaviours, WanderWhenClear) {
  Behaviours b(kSpec, 11);
  const Decision d = b.decide(clear_at(0.0));
  EXPECT_EQ(d.winner, BehaviourId::wander);
  EXPECT_DOUBLE_EQ(d.command.v_mps, 0.3);
  EXPECT_LE(std::abs(d.command.omega_radps), 15 * kDeg);
}

TEST(Behaviours, WanderChangesHeadingFromItsSeed) {
  Behaviours a(kSpec, 11), same(kSpec, 11), other(kSpec, 12);
  int changes = 0;
  double last = 0, differs = 0;
  for (int k = 0; k < 600; ++k) {  // 60 s at 10 Hz
    const double w = a.decide(clear_at(0.1 * k)).command.omega_radps;
    EXPECT_EQ(w, same.decide(clear_at(0.1 * k)).command.omega_radps);
    differs += std::abs(w - other.decide(clear_at(0.1 * k)).command.omega_radps);
    if (k > 0 && w != last) ++changes;
    last = w;
  }
  // Mean interval wander_change_s = 3 s, drawn in 1.5..4.5 s: 13..40 changes in 60 s.
  EXPECT_GE(changes, 13);
  EXPECT_LE(changes, 40);
  EXPECT_GT(differs, 0.0);
}

TEST(Behaviours, ObstacleAheadMakesAvoidWin) {
  Behaviours b(kSpec, 11);
  Perception p = perceive(0.0, {{0.25 + 0.3, 0.0}, {0.0, 0.8}}, 0.25);  // 0.3 m ahead
  const Decision d = b.decide(p);
  EXPECT_EQ(d.winner, BehaviourId::avoid);
  EXPECT_LT(d.command.v_mps, 0.3);
  EXPECT_GT(d.command.v_mps, 0.0);
  // Slows in proportion: (0.3 - 0.12) / (0.45 - 0.12) of cruise.
  EXPECT_NEAR(d.command.v_mps, 0.3 * 0.18 / 0.33, 1e-12);
  EXPECT_NEAR(d.command.omega_radps, -45 * kDeg, 1e-12);  // left is blocked at 0.55: turn right
}

TEST(Behaviours, ObstacleTooCloseMakesStopWin) {
  Behaviours b(kSpec, 11);
  Perception p = perceive(0.0, {{0.25 + 0.05, -0.02}, {0.3, -0.3}}, 0.25);
  const Decision d = b.decide(p);
  EXPECT_EQ(d.winner, BehaviourId::stop);
  EXPECT_EQ(d.command.v_mps, 0.0);
  EXPECT_NEAR(d.command.omega_radps, 45 * kDeg, 1e-12);  // right is closer: turn left
}

TEST(Behaviours, AvoidKeepsItsTurnUntilClear) {
  Behaviours b(kSpec, 11);
  Perception p = clear_at(0.0);
  p.ahead_m = p.front_m = 0.3;
  p.left_m = 1.0, p.right_m = 0.5;
  EXPECT_GT(b.decide(p).command.omega_radps, 0.0);  // left is freer
  p.t_s = 0.1, p.left_m = 0.5, p.right_m = 1.0;     // now right is freer ...
  EXPECT_GT(b.decide(p).command.omega_radps, 0.0);  // ... but the turn is kept
  EXPECT_EQ(b.decide(clear_at(0.2)).winner, BehaviourId::wander);
  p.t_s = 0.3;  // a new obstacle chooses afresh
  EXPECT_LT(b.decide(p).command.omega_radps, 0.0);
}

TEST(Behaviours, RecoveryTurnsWhenForwardCommandDoesNotMove) {
  Behaviours b(kSpec, 11);
  Perception p = clear_at(0.0);
  p.previous = {0.3, 0.0};  // commanded cruise, measured v = 0
  for (int k = 0; k < 10; ++k) {
    p.t_s = 0.1 * k;
    EXPECT_EQ(b.decide(p).winner, BehaviourId::wander) << k;
  }
  p.t_s = 1.0;  // stuck for stuck_s
  Decision d = b.decide(p);
  EXPECT_EQ(d.winner, BehaviourId::recovery);
  EXPECT_EQ(d.command.v_mps, 0.0);
  EXPECT_NEAR(std::abs(d.command.omega_radps), 45 * kDeg, 1e-12);
  p.previous = d.command;
  p.t_s = 2.4;  // still within turn_s = 1.5 s
  EXPECT_EQ(b.decide(p).winner, BehaviourId::recovery);
  p.t_s = 2.6;
  p.omega_radps = d.command.omega_radps;  // the turn worked
  EXPECT_EQ(b.decide(p).winner, BehaviourId::wander);
}

TEST(Behaviours, StallRecoversAtOnce) {
  Behaviours b(kSpec, 11);
  Perception p = clear_at(5.0);
  p.stalled = true;
  EXPECT_EQ(b.decide(p).winner, BehaviourId::recovery);
}

TEST(Behaviours, MovingSlowlyIsNotStuck) {
  Behaviours b(kSpec, 11);
  Perception p = clear_at(0.0);
  p.previous = {0.3, 0.0};
  p.v_mps = 0.1;  // slowed by friction but moving
  for (int k = 0; k < 50; ++k) {
    p.t_s = 0.1 * k;
    EXPECT_EQ(b.decide(p).winner, BehaviourId::wander);
  }
}

TEST(Behaviours, TeleopOnTopOnlyWhenEnabledAndClipped) {
  config::ControllerSpec spec = kSpec;
  Behaviours off(spec, 11);
  off.set_teleop({0.1, 0.2}, 10.0);
  EXPECT_EQ(off.decide(clear_at(1.0)).winner, BehaviourId::wander);
  spec.teleop = true;
  Behaviours on(spec, 11);
  on.set_teleop({5.0, -3.0}, 10.0);
  Perception blocked = clear_at(1.0);
  blocked.front_m = blocked.ahead_m = 0.05;
  const Decision d = on.decide(blocked);
  EXPECT_EQ(d.winner, BehaviourId::teleop);
  EXPECT_DOUBLE_EQ(d.command.v_mps, 0.3);
  EXPECT_DOUBLE_EQ(d.command.omega_radps, -45 * kDeg);
  EXPECT_EQ(on.decide(clear_at(10.0)).winner, BehaviourId::wander);  // expired
}

TEST(Behaviours, Names) {
  EXPECT_EQ(behaviour_name(BehaviourId::avoid), "avoid");
  EXPECT_EQ(behaviour_name(BehaviourId::none), "none");
}

}  // namespace
}  // namespace dcabot::robot
