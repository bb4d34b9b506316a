// Aria's wander actions and their resolution, against values worked by hand
// from the actions' rules (the wander example's parameters: near 225 mm at
// 0 mm/s, far 450 mm at 200 mm/s, 15 deg turns, cruise 400 mm/s).
#include <gtest/gtest.h>

#include "dcabot/robot/aria_wander.hpp"

namespace dcabot::robot {
namespace {

config::ControllerSpec aria_spec() {
  config::ControllerSpec c;
  c.behaviour = config::Behaviour::aria_wander;
  return c;
}

/// A reading `clear_mm` from the body edge (radius 250 mm) at `bearing_deg`.
ObstaclePoint at(double clear_mm, double bearing_deg) {
  const double r_m = (250 + clear_mm) / 1000.0, a = bearing_deg * std::numbers::pi / 180;
  return {r_m * std::cos(a), r_m * std::sin(a)};
}

AriaInputs inputs(double t_s, std::vector<ObstaclePoint> points, double heading_deg = 90,
                  double vel_mmps = 400) {
  AriaInputs in;
  in.t_s = t_s;
  in.points = std::move(points);
  in.heading_deg = heading_deg;
  in.vel_mmps = vel_mmps;
  return in;
}

TEST(AriaWander, CruisesAt400StraightInFreeSpace) {
  AriaWander w(aria_spec(), 0.25);
  const Decision d = w.decide(inputs(0.1, {at(3000, 0)}));
  EXPECT_EQ(d.winner, BehaviourId::wander);
  EXPECT_TRUE(d.command.firmware);
  EXPECT_DOUBLE_EQ(d.command.v_mps, 0.4);
  EXPECT_FALSE(d.command.heading_change_deg);  // delta heading 0: ArRobot sends RVEL 0
  EXPECT_EQ(d.command.omega_radps, 0.0);
}

TEST(AriaWander, TurnsAwayInside450AndSlowsInProportion) {
  AriaWander w(aria_spec(), 0.25);
  // 400 mm ahead, a little to the right: far turns left 15 deg at 200 x 400 / 450 mm/s.
  Decision d = w.decide(inputs(0.1, {at(400, -10)}));
  EXPECT_EQ(d.winner, BehaviourId::avoid);
  ASSERT_TRUE(d.command.heading_change_deg);
  EXPECT_DOUBLE_EQ(*d.command.heading_change_deg, 15);
  EXPECT_DOUBLE_EQ(d.command.v_mps, 0.178);  // 177.8 rounded to a whole mm/s
  // The turn direction is latched while the obstacle stays inside 450 mm.
  d = w.decide(inputs(0.2, {at(380, 5)}));
  EXPECT_DOUBLE_EQ(*d.command.heading_change_deg, 15);
  EXPECT_DOUBLE_EQ(d.command.v_mps, 0.169);
  // Clear again: one "straight" (delta 0, RVEL 0), then cruise.
  d = w.decide(inputs(0.3, {at(600, 5)}));
  EXPECT_FALSE(d.command.heading_change_deg);
  EXPECT_DOUBLE_EQ(d.command.v_mps, 0.4);
  // A fresh obstacle on the left turns right; beyond +-70 deg nothing reacts.
  d = w.decide(inputs(0.4, {at(400, 30)}));
  EXPECT_DOUBLE_EQ(*d.command.heading_change_deg, -15);
  AriaWander side(aria_spec(), 0.25);
  EXPECT_EQ(side.decide(inputs(0.1, {at(100, 75)})).winner, BehaviourId::wander);
}

TEST(AriaWander, StopsInside225AndStillTurns) {
  AriaWander w(aria_spec(), 0.25);
  const Decision d = w.decide(inputs(0.1, {at(200, 20)}));
  EXPECT_EQ(d.winner, BehaviourId::stop);  // "Avoid Front Near": speed 0
  EXPECT_EQ(d.command.v_mps, 0.0);
  ASSERT_TRUE(d.command.heading_change_deg);
  EXPECT_DOUBLE_EQ(*d.command.heading_change_deg, -15);
  // Between 225 and 450 the far action's speed applies: 200 x 300 / 450 = 133 mm/s.
  EXPECT_DOUBLE_EQ(w.decide(inputs(0.2, {at(300, 20)})).command.v_mps, 0.133);
  // Within half of 450 the far action alone would also ask 0.
  config::ControllerSpec only_far = aria_spec();
  only_far.aria_wander.avoid_front_near.obstacle_distance_mm = 1;
  AriaWander far(only_far, 0.25);
  EXPECT_EQ(far.decide(inputs(0.1, {at(200, 20)})).command.v_mps, 0.0);
}

TEST(AriaWander, RecoversFromAStallByBackingAndTurningThenTriesTheNextWay) {
  AriaWander w(aria_spec(), 0.25);
  AriaInputs in = inputs(10.0, {at(50, 0), at(300, -90)}, 90, 0);
  in.left_stalled = in.right_stalled = true;
  Decision d = w.decide(in);
  EXPECT_EQ(d.winner, BehaviourId::recovery);
  // First of the sequence: back up at 150 mm/s and turn 45 deg away from the
  // nearer side (right at 550 mm from the centre, left none): to the left.
  EXPECT_DOUBLE_EQ(d.command.v_mps, -0.15);
  ASSERT_TRUE(d.command.heading_change_deg);
  EXPECT_DOUBLE_EQ(*d.command.heading_change_deg, 45);
  // It keeps going without the stall, towards the same absolute heading (135).
  in.left_stalled = in.right_stalled = false;
  in.t_s = 10.1;
  in.heading_deg = 100;
  d = w.decide(in);
  EXPECT_EQ(d.winner, BehaviourId::recovery);
  EXPECT_DOUBLE_EQ(*d.command.heading_change_deg, 35);
  // Turned (within 3 deg) and backed off for half of its 50 cycles near an
  // obstacle: done, and the wander goes on.
  for (int i = 0; i < 60 && d.winner == BehaviourId::recovery; ++i) {
    in.t_s += 0.1;
    in.heading_deg = 134;
    d = w.decide(in);
  }
  EXPECT_NE(d.winner, BehaviourId::recovery);
  // A second stall within 5 s takes the next way out: forward and turn.
  in.left_stalled = in.right_stalled = true;
  in.t_s += 0.1;
  d = w.decide(in);
  EXPECT_EQ(d.winner, BehaviourId::recovery);
  // Forward even with 50 mm ahead: the 225 mm stop applies only after half its cycles.
  EXPECT_DOUBLE_EQ(d.command.v_mps, 0.15);
  EXPECT_DOUBLE_EQ(*d.command.heading_change_deg, 45);
}

TEST(AriaWander, BumpersBackOffThenTurnAwayFromTheBump) {
  AriaWander w(aria_spec(), 0.25);
  AriaInputs in = inputs(1.0, {}, 0, 300);
  in.front_bumpers = 0b00001;  // segment 0 of 5: -54 deg of the 135 deg range
  Decision d = w.decide(in);
  EXPECT_EQ(d.winner, BehaviourId::bumpers);
  EXPECT_DOUBLE_EQ(d.command.v_mps, -0.1);
  EXPECT_DOUBLE_EQ(*d.command.heading_change_deg, -13.5);  // -(67.5 - 54)
  in.front_bumpers = 0;
  in.t_s = 2.0;
  d = w.decide(in);  // backing off for 3 s, heading held
  EXPECT_DOUBLE_EQ(d.command.v_mps, -0.1);
  EXPECT_FALSE(d.command.heading_change_deg);
  in.t_s = 4.5;
  d = w.decide(in);  // then turning to the heading, speed 0
  EXPECT_EQ(d.command.v_mps, 0.0);
  EXPECT_DOUBLE_EQ(*d.command.heading_change_deg, -13.5);
}

TEST(AriaResolver, TheHigherPriorityWinsAChannelAndWeakerDesiresMix) {
  AriaDesire high, low;
  high.vel.set(0);
  low.vel.set(400);
  low.delta_heading.set(0);
  AriaDesire r;
  merge_desire(r, high);
  merge_desire(r, low);
  EXPECT_EQ(r.vel.value, 0);  // strength 1 already: the lower adds nothing
  EXPECT_EQ(r.delta_heading.strength, 1);
  AriaDesire half;
  half.vel = {100, 0.5};
  AriaDesire mixed;
  merge_desire(mixed, half);
  merge_desire(mixed, low);  // 0.5 x 100 + 0.5 x 400
  EXPECT_DOUBLE_EQ(mixed.vel.value, 250);
  EXPECT_DOUBLE_EQ(mixed.vel.strength, 1);
  // Steering by rotational velocity keeps a heading desire out, and back.
  AriaDesire rot;
  rot.rot_vel.set(10);
  merge_desire(rot, low);
  EXPECT_EQ(rot.delta_heading.strength, 0);
  const AriaCommand c = aria_command(rot, 2200);
  EXPECT_EQ(c.rot_vel_dps, 10);
  EXPECT_EQ(c.vel_mmps, 400);
  EXPECT_FALSE(c.delta_heading_deg);
}

TEST(AriaPolar, ClosestReadingSweepsCounterClockwiseFromStartToEnd) {
  const std::vector<ObstaclePoint> pts{{1, 0}, {0, 0.5}, {-0.3, 0}};
  EXPECT_NEAR(closest_polar(pts, -70, 70).dist_mm, 1000, 1e-9);
  EXPECT_NEAR(closest_polar(pts, 60, 120).dist_mm, 500, 1e-9);
  EXPECT_NEAR(closest_polar(pts, 120, -120).dist_mm, 300, 1e-9);  // the rear, through 180
  EXPECT_EQ(closest_polar(pts, -120, -60).dist_mm, 32000);
}

}  // namespace
}  // namespace dcabot::robot
