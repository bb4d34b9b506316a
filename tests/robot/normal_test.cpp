// PAMP from the model of normal (robot.pamp.source normal_model): the reading
// made from a hand-made scan, the error scaled and clipped, zero PAMP where
// the sensors read what the model predicts, and the vision PAMP untouched.
#include "dcabot/robot/normal.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "dcabot/common/units.hpp"
#include "dcabot/config/load.hpp"
#include "dcabot/robot/cycle_record.hpp"

namespace dcabot::robot {
namespace {

/// 181 beams over -90..+90 deg; beam i reads 0.05 i m (beam 90, straight ahead, 4.5 m).
LaserScan fan() {
  LaserScan s;
  s.angle_min_rad = deg_to_rad(-90);
  s.angle_increment_rad = deg_to_rad(1);
  s.range_max_m = 8;
  for (int i = 0; i < 181; ++i) s.range_m.push_back(0.05F * static_cast<float>(i));
  return s;
}

classify::NormalFeatures three_beams() {
  classify::NormalFeatures f;
  f.beams = 3;
  f.fov_half_deg = 20;
  f.range_max_m = 8;
  f.area_full_px = 5000;
  return f;
}

TEST(NormalReading, SamplesTheBeamsAcrossTheFieldAndThePinkArea) {
  // Angles -20, 0, +20 deg: beams 70, 90, 110, at 3.5, 4.5 and 5.5 m; / 8 m.
  const std::vector<double> r = normal_reading(three_beams(), fan(), 2500);
  ASSERT_EQ(r.size(), 4U);
  EXPECT_NEAR(r[0], 3.5 / 8, 1e-7);
  EXPECT_NEAR(r[1], 4.5 / 8, 1e-7);
  EXPECT_NEAR(r[2], 5.5 / 8, 1e-7);
  EXPECT_DOUBLE_EQ(r[3], 0.5);  // 2500 px of 5000
  // Clipped: a range past range_max_m, an area past area_full_px; no beam there, or no
  // finite range: nothing seen (1).
  LaserScan far = fan();
  far.range_m[90] = 20;
  far.range_m[110] = NAN;
  classify::NormalFeatures f = three_beams();
  f.fov_half_deg = 100;  // -100 deg: outside the scan's -90..+90
  const std::vector<double> clipped = normal_reading(f, far, 9000);
  EXPECT_DOUBLE_EQ(clipped[0], 1);
  EXPECT_DOUBLE_EQ(clipped[1], 1);
  EXPECT_DOUBLE_EQ(clipped[2], 1);
  EXPECT_DOUBLE_EQ(clipped[3], 1);
  f.beams = 1;  // one beam: straight ahead
  EXPECT_NEAR(normal_reading(f, fan(), 0)[0], 4.5 / 8, 1e-7);
  EXPECT_DOUBLE_EQ(normal_reading(f, fan(), 0)[1], 0);
}

TEST(NormalReading, FeaturesComeFromTheCameraLaserAndPampScale) {
  const config::Config c = config::load_config(DCABOT_SOURCE_DIR "/experiments.yaml");
  const classify::NormalFeatures f = normal_features(c);
  EXPECT_EQ(f.beams, 5);
  EXPECT_DOUBLE_EQ(f.fov_half_deg, c.sensors.camera.hfov_deg / 2);
  EXPECT_DOUBLE_EQ(f.range_max_m, c.sensors.laser.range_max_m);
  EXPECT_DOUBLE_EQ(f.area_full_px, 100 / c.robot.vision.pamp_scale);  // vision's PAMP 100
}

TEST(NormalPamp, TheErrorScaledAndClipped) {
  EXPECT_DOUBLE_EQ(pamp_from_error(0, 250), 0);
  EXPECT_DOUBLE_EQ(pamp_from_error(0.1, 250), 25);
  EXPECT_DOUBLE_EQ(pamp_from_error(0.5, 250), 100);  // 125, clipped
  config::RobotSpec robot;
  robot.pamp.source = config::PampSource::normal_model;
  robot.pamp.error_scale = 400;
  Sensed s{.cycle = 0, .t_s = 1, .area_px = 3000, .believed = {1, 1, 0}};
  s.normal_error = 0.05;
  EXPECT_DOUBLE_EQ(cycle_record(robot, s).pamp, 20);  // 0.05 x 400; the area plays no part
  // A stream replay's recorded PAMP stays as recorded, the schedule already in it.
  config::ScheduleRule halve;
  halve.pamp = 0.5;
  robot.signals.schedule = {halve};
  s.recorded_pamp = 33;
  EXPECT_DOUBLE_EQ(cycle_record(robot, s).pamp, 33);
  s.recorded_pamp.reset();
  EXPECT_DOUBLE_EQ(cycle_record(robot, s).pamp, 10);  // 20 x 0.5 when computed here
  // The vision PAMP (the default) ignores both.
  robot = {};
  robot.vision.pamp_scale = 0.01;
  s.recorded_pamp = 33;
  EXPECT_DOUBLE_EQ(cycle_record(robot, s).pamp, 30);  // 3000 px x 0.01
}

TEST(NormalPamp, ZeroWhereTheSensorsReadWhatTheModelPredicts) {
  // One sample at (1, 1, 90 deg) holding what fan() and 2500 px read (ranges of
  // 0.05 i m in floats: the reading is stored as floats, so compare in floats).
  const classify::NormalFeatures f = three_beams();
  LaserScan scan = fan();
  scan.range_m[70] = 2, scan.range_m[90] = 4, scan.range_m[110] = 1;  // exact in float / 8
  classify::NormalSet set;
  set.features = f;
  set.samples = {{1, 1, 90, normal_reading(f, scan, 2500)}, {2, 2, 270, {1, 1, 1, 1}}};
  set.run_seeds = {1};
  const classify::NormalModel model = classify::NormalModel::train(set, {.neighbours = 1});
  EXPECT_DOUBLE_EQ(normal_error_at(model, {1.1, 0.9, 85}, scan, 2500), 0);
  // The object ahead moved: beam 90 reads 2 m, not 4: one of four readings is 0.25 off.
  scan.range_m[90] = 2;
  const double error = normal_error_at(model, {1.1, 0.9, 85}, scan, 2500);
  EXPECT_DOUBLE_EQ(error, std::sqrt(0.25 * 0.25 / 4));  // 0.125
  EXPECT_DOUBLE_EQ(pamp_from_error(error, 250), 31.25);
}

}  // namespace
}  // namespace dcabot::robot
