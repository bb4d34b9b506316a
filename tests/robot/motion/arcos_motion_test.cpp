// The firmware's motion control against hand-computed trajectories: a plant
// that turns and drives exactly as commanded, stepped at the simulator's 10 ms.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "dcabot/motion/arcos_motion.hpp"

namespace dcabot::motion {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;
constexpr double kDt = 0.01;

/// The motion control driving an ideal robot.
struct Plant {
  MotionControl control{0.357};
  Measured now{};
  double t_s{0};
  void apply(Op op, int arg = 0, int arg2 = 0) { control.apply({op, arg, arg2}, now); }
  Drive step() {
    const Drive d = control.step(kDt, now);
    now.heading_rad += d.omega_radps * kDt;
    now.travel_m += d.v_mps * kDt;
    t_s += kDt;
    return d;
  }
  void run_for(double s) {
    for (int i = 0, n = static_cast<int>(std::lround(s / kDt)); i < n; ++i) step();
  }
  double heading_deg() const { return now.heading_rad / kDeg; }
};

TEST(ArcosMotion, VelRampsAtTheAccelerationLimitThenCruises) {
  Plant p;
  p.apply(Op::vel, 400);
  p.run_for(1.0);  // SETA default 300 mm/s^2: 300 mm/s after 1 s
  EXPECT_NEAR(p.control.drive().v_mps, 0.300, 1e-9);
  EXPECT_NEAR(p.now.travel_m, 0.5 * 0.3 * 1.0, 0.004);
  p.run_for(1.0);  // 400 mm/s reached at 4/3 s: 0.2667 m accelerating, then cruising
  EXPECT_NEAR(p.control.drive().v_mps, 0.400, 1e-9);
  EXPECT_NEAR(p.now.travel_m, 0.5 * 0.3 * (4.0 / 3) * (4.0 / 3) + 0.4 * (2 - 4.0 / 3), 0.005);
}

TEST(ArcosMotion, SetaChangesTheRampsAndSetvCapsVel) {
  Plant p;
  p.apply(Op::seta, 1000);
  p.apply(Op::seta, -500);
  p.apply(Op::setv, 250);
  EXPECT_DOUBLE_EQ(p.control.limits().trans_accel_mmps2, 1000);
  EXPECT_DOUBLE_EQ(p.control.limits().trans_decel_mmps2, 500);
  p.apply(Op::vel, 400);
  p.run_for(0.2);  // 1000 mm/s^2: 200 mm/s after 0.2 s
  EXPECT_NEAR(p.control.drive().v_mps, 0.200, 1e-9);
  p.run_for(0.3);
  EXPECT_NEAR(p.control.drive().v_mps, 0.250, 1e-9);  // SETV 250 caps VEL 400
  p.apply(Op::stop);
  p.run_for(0.3);  // 500 mm/s^2 down: 250 -> 100 mm/s
  EXPECT_NEAR(p.control.drive().v_mps, 0.100, 1e-9);
  p.run_for(0.3);
  EXPECT_EQ(p.control.drive().v_mps, 0.0);
  p.apply(Op::seta, 5000);  // beyond CONFIG's TransAccTop (1000): clipped
  EXPECT_DOUBLE_EQ(p.control.limits().trans_accel_mmps2, 1000);
}

TEST(ArcosMotion, HeadTurnsToAnAbsoluteHeadingOnATriangularProfile) {
  Plant p;
  p.now.heading_rad = 90 * kDeg;
  p.apply(Op::head, 0);
  // SETRA 100 deg/s^2 both ways, SETRV 300: 90 deg takes 2 sqrt(90/100) = 1.897 s,
  // peaking at sqrt(100 x 90) = 94.9 deg/s half way.
  double peak_dps = 0;
  while (p.t_s < 0.95) peak_dps = std::max(peak_dps, std::abs(p.step().omega_radps) / kDeg);
  EXPECT_NEAR(p.heading_deg(), 90 - 45, 1.5);
  EXPECT_NEAR(peak_dps, 94.9, 1.5);
  p.run_for(0.90);  // t = 1.85 s: not quite there
  EXPECT_GT(p.heading_deg(), 0.05);
  EXPECT_LT(p.heading_deg(), 1.0);
  p.run_for(0.15);
  EXPECT_NEAR(p.heading_deg(), 0.0, 0.2);
  EXPECT_EQ(p.control.rot_mode(), RotMode::heading);
  // The setpoint is held: knocked 10 deg off, the controller turns back.
  p.now.heading_rad = 10 * kDeg;
  p.run_for(1.0);
  EXPECT_NEAR(p.heading_deg(), 0.0, 0.2);
}

TEST(ArcosMotion, HeadTakesTheShortWayRound) {
  Plant p;
  p.now.heading_rad = 170 * kDeg;
  p.apply(Op::head, -170);  // 20 deg counter-clockwise, through 180
  p.run_for(0.5);
  EXPECT_GT(p.control.drive().omega_radps, 0);
  p.run_for(1.5);
  EXPECT_NEAR(wrap_pi(p.now.heading_rad) / kDeg, -170, 0.2);
}

TEST(ArcosMotion, DheadIsRelativeToTheHeadingNow) {
  Plant p;
  p.now.heading_rad = 90 * kDeg;
  p.apply(Op::dhead, -45);
  EXPECT_NEAR(p.control.heading_goal_rad(), 45 * kDeg, 1e-12);
  p.run_for(2 * std::sqrt(45.0 / 100) + 0.05);  // 1.342 s
  EXPECT_NEAR(p.heading_deg(), 45, 0.2);
}

TEST(ArcosMotion, MoveEndsAtItsDistanceOnATriangularOrTrapezoidalProfile) {
  Plant p;
  p.apply(Op::move, 500);
  // SETV 1500 is never reached: accelerate 250 mm (1.291 s at 300 mm/s^2), brake 250 mm.
  p.run_for(1.29);
  EXPECT_NEAR(p.now.travel_m, 0.25, 0.005);
  EXPECT_NEAR(p.control.drive().v_mps, 0.387, 0.005);
  p.run_for(1.35);  // 2.582 s in all
  EXPECT_NEAR(p.now.travel_m, 0.5, 0.002);
  EXPECT_TRUE(p.control.move_done());
  p.run_for(1.0);
  EXPECT_NEAR(p.now.travel_m, 0.5, 0.002);  // and it stays there
  EXPECT_EQ(p.control.drive().v_mps, 0.0);

  Plant q;  // SETV 200: 66.7 mm up, 366.7 mm cruising (1.833 s), 66.7 mm down
  q.apply(Op::setv, 200);
  q.apply(Op::move, 500);
  q.run_for(2.0 / 3 + 1.833);
  EXPECT_NEAR(q.now.travel_m, 0.5 - 0.0667, 0.004);
  EXPECT_NEAR(q.control.drive().v_mps, 0.2, 0.003);
  q.run_for(0.70);
  EXPECT_NEAR(q.now.travel_m, 0.5, 0.002);
  EXPECT_TRUE(q.control.move_done());

  Plant back;
  back.apply(Op::move, -300);
  back.run_for(3.0);
  EXPECT_NEAR(back.now.travel_m, -0.3, 0.002);
}

TEST(ArcosMotion, RotateAndRvelTurnAtARampedRate) {
  Plant p;
  p.apply(Op::rotate, 30);
  p.run_for(0.2);  // 100 deg/s^2: 20 deg/s after 0.2 s
  EXPECT_NEAR(p.control.drive().omega_radps / kDeg, 20, 1e-6);
  p.run_for(0.5);
  EXPECT_NEAR(p.control.drive().omega_radps / kDeg, 30, 1e-6);
  p.apply(Op::setrv, 10);  // SETRV caps a turn already under way
  p.run_for(0.3);
  EXPECT_NEAR(p.control.drive().omega_radps / kDeg, 10, 1e-6);
  p.apply(Op::rvel, -10);  // through zero: 20 deg/s of change at 100 deg/s^2
  p.run_for(0.1);
  EXPECT_NEAR(p.control.drive().omega_radps / kDeg, 0, 1.01);
  p.run_for(0.11);
  EXPECT_NEAR(p.control.drive().omega_radps / kDeg, -10, 1e-6);
}

TEST(ArcosMotion, Vel2DrivesBothChannelsAndEstopStopsAtOnce) {
  Plant p;
  p.apply(Op::head, 45);
  p.apply(Op::vel2, 100, 300);  // mean 200 mm/s, 200 mm/s over the 0.357 m base
  EXPECT_EQ(p.control.rot_mode(), RotMode::velocity);
  p.run_for(3.0);
  EXPECT_NEAR(p.control.drive().v_mps, 0.2, 1e-9);
  EXPECT_NEAR(p.control.drive().omega_radps, 0.2 / 0.357, 1e-9);
  p.apply(Op::estop);
  EXPECT_EQ(p.control.drive().v_mps, 0.0);
  EXPECT_EQ(p.step().omega_radps, 0.0);
}

TEST(ArcosMotion, HeadingSetpointsWrapAndRoundAsAriaSendsThem) {
  EXPECT_EQ(heading_setpoint_deg(170 * kDeg, 15), -175);
  EXPECT_EQ(heading_setpoint_deg(-10 * kDeg, -0.6), -11);
  EXPECT_EQ(heading_setpoint_deg(450 * kDeg, 0), 90);
}

}  // namespace
}  // namespace dcabot::motion
