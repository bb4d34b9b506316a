// Table 1 look-up, the safe field of view and the danger transducers.
#include "dcabot/robot/signals.hpp"

#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

namespace dcabot::robot {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

const std::vector<config::LutPoint> kTable1 = config::SignalSpec{}.lut;

// 181 beams over -90..+90 deg, all without echo except the ones set.
LaserScan clear_scan(double stamp_s = 0.0) {
  LaserScan scan;
  scan.stamp_s = stamp_s;
  scan.angle_min_rad = -90.0 * kDeg;
  scan.angle_increment_rad = 1.0 * kDeg;
  scan.range_max_m = 8.0;
  scan.range_m.assign(181, 8.0F);
  return scan;
}

void set_beam(LaserScan& scan, int angle_deg, float range_m) {
  scan.range_m[static_cast<std::size_t>(angle_deg + 90)] = range_m;
}

TEST(Lut, Table1PointsExactly) {
  EXPECT_DOUBLE_EQ(lut_strength(kTable1, 0), 100);
  EXPECT_DOUBLE_EQ(lut_strength(kTable1, 300), 90);
  EXPECT_DOUBLE_EQ(lut_strength(kTable1, 600), 50);
  EXPECT_DOUBLE_EQ(lut_strength(kTable1, 900), 20);
  EXPECT_DOUBLE_EQ(lut_strength(kTable1, 1200), 0);
}

TEST(Lut, LinearBetweenPoints) {
  EXPECT_DOUBLE_EQ(lut_strength(kTable1, 150), 95);                  // (100 + 90) / 2
  EXPECT_DOUBLE_EQ(lut_strength(kTable1, 450), 70);                  // (90 + 50) / 2
  EXPECT_DOUBLE_EQ(lut_strength(kTable1, 750), 35);                  // (50 + 20) / 2
  EXPECT_DOUBLE_EQ(lut_strength(kTable1, 1050), 10);                 // (20 + 0) / 2
  EXPECT_NEAR(lut_strength(kTable1, 100), 100 - 10.0 / 3.0, 1e-12);  // a third of the way
  EXPECT_NEAR(lut_strength(kTable1, 1100), 20.0 / 3.0, 1e-12);
}

TEST(Lut, BeyondLastPointIsZeroAndBelowFirstIsFull) {
  EXPECT_DOUBLE_EQ(lut_strength(kTable1, 1200.001), 0);
  EXPECT_DOUBLE_EQ(lut_strength(kTable1, 1500), 0);
  EXPECT_DOUBLE_EQ(lut_strength(kTable1, 8000), 0);
  EXPECT_DOUBLE_EQ(lut_strength(kTable1, -5), 100);
  EXPECT_THROW(lut_strength({}, 10), std::invalid_argument);
}

TEST(Signals, NothingReportedGivesZero) {
  const SignalProcessor signals(config::SignalSpec{}, 16);
  EXPECT_EQ(signals.safe(), 0);
  EXPECT_EQ(signals.danger(), 0);
}

TEST(Signals, SafeFromClosestBeamInsideField) {
  SignalProcessor signals(config::SignalSpec{}, 16);
  SensorFrame frame;
  frame.laser = clear_scan();
  set_beam(*frame.laser, 10, 0.45F);   // inside: LUT(450) = 70
  set_beam(*frame.laser, -20, 0.75F);  // inside, farther
  set_beam(*frame.laser, 60, 0.1F);    // outside the field: ignored
  signals.update(frame);
  EXPECT_NEAR(signals.safe(), 70.0, 1e-4);  // float ranges
  EXPECT_EQ(signals.danger(), 0);
}

TEST(Signals, SafeIgnoresObstacleAt30Degrees) {
  SignalProcessor signals(config::SignalSpec{}, 16);
  SensorFrame frame;
  frame.laser = clear_scan();
  set_beam(*frame.laser, 30, 0.3F);
  set_beam(*frame.laser, -30, 0.3F);
  set_beam(*frame.laser, 23, 0.3F);
  signals.update(frame);
  EXPECT_EQ(signals.safe(), 0);
  set_beam(*frame.laser, 22, 0.6F);  // the field's edge is inside
  signals.update(frame);
  EXPECT_NEAR(signals.safe(), 50.0, 1e-4);
}

TEST(Signals, LaserScanHeldUntilReplaced) {
  SignalProcessor signals(config::SignalSpec{}, 16);
  SensorFrame frame;
  frame.laser = clear_scan();
  set_beam(*frame.laser, 0, 0.9F);
  signals.update(frame);
  signals.update(SensorFrame{});  // no new scan this cycle
  EXPECT_NEAR(signals.safe(), 20.0, 1e-4);
}

TEST(Signals, DangerOnlyFromConfiguredTransducers) {
  SignalProcessor signals(config::SignalSpec{}, 16);  // danger_sonars = {3, 4}
  SensorFrame frame;
  frame.sonar = {{0.0, 2, 0.1}, {0.0, 5, 0.1}, {0.0, 12, 0.1}};  // not facing the field
  signals.update(frame);
  EXPECT_EQ(signals.danger(), 0);
  frame.sonar = {{0.1, 3, 0.6}, {0.1, 4, 0.9}};
  signals.update(frame);
  EXPECT_DOUBLE_EQ(signals.danger(), 50);  // closest of 3 and 4
}

TEST(Signals, DangerUsesLatestEchoOfEachTransducer) {
  SignalProcessor signals(config::SignalSpec{}, 16);
  SensorFrame frame;
  frame.sonar = {{0.0, 3, 0.3}};
  signals.update(frame);
  EXPECT_DOUBLE_EQ(signals.danger(), 90);
  frame.sonar = {{0.04, 4, 0.9}};  // 3 still holds 0.3
  signals.update(frame);
  EXPECT_DOUBLE_EQ(signals.danger(), 90);
  frame.sonar = {{0.08, 3, 1.5}};  // 3 replaced: 4's 0.9 is now the closest
  signals.update(frame);
  EXPECT_DOUBLE_EQ(signals.danger(), 20);
  frame.sonar = {{0.12, 4, 5.0}};  // nothing heard: range max
  signals.update(frame);
  EXPECT_DOUBLE_EQ(signals.danger(), 0);
}

TEST(Signals, DangerTransducersComeFromSpec) {
  config::SignalSpec spec;
  spec.danger_sonars = {12};
  SignalProcessor signals(spec, 16);
  SensorFrame frame;
  frame.sonar = {{0.0, 3, 0.3}, {0.0, 12, 0.45}, {0.0, 99, 0.1}};  // 99 does not exist
  signals.update(frame);
  EXPECT_DOUBLE_EQ(signals.danger(), 70);
}

}  // namespace
}  // namespace dcabot::robot
