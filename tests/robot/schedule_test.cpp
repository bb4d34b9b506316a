// robot.signals.schedule against hand-computed signals at zone and window edges.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "dcabot/config/load.hpp"
#include "dcabot/robot/cycle_record.hpp"
#include "dcabot/robot/schedule.hpp"

namespace dcabot::robot {
namespace {

/// The square [1, 2] x [1, 2] between 100 s and 200 s: safe halved, danger doubled, no PAMP.
config::ScheduleRule door() {
  config::ScheduleRule r;
  r.zone = {{1, 1}, {2, 1}, {2, 2}, {1, 2}};
  r.from_s = 100, r.to_s = 200;
  r.safe = 0.5, r.danger = 2, r.pamp = 0;
  return r;
}

TEST(Schedule, ZoneEdgesAreInsideAndAHairBeyondIsNot) {
  const auto zone = door().zone;
  EXPECT_TRUE(in_zone(zone, 1.5, 1.5));
  EXPECT_TRUE(in_zone(zone, 1.0, 1.5));  // on the west edge
  EXPECT_TRUE(in_zone(zone, 2.0, 2.0));  // a corner
  EXPECT_FALSE(in_zone(zone, 1.0 - 1e-6, 1.5));
  EXPECT_FALSE(in_zone(zone, 1.5, 2.0 + 1e-6));
  EXPECT_TRUE(in_zone({}, 50, 50));  // no zone: everywhere
  // A triangle (0,0) (2,0) (0,2): its hypotenuse x + y = 2.
  const std::vector<config::ZonePoint> tri{{0, 0}, {2, 0}, {0, 2}};
  EXPECT_TRUE(in_zone(tri, 1.0, 1.0));
  EXPECT_FALSE(in_zone(tri, 1.0, 1.0 + 1e-6));
}

TEST(Schedule, WindowsHoldFromTheirStartUpToTheirEnd) {
  const config::ScheduleRule r = door();
  EXPECT_FALSE(in_window(r, 99.999));
  EXPECT_TRUE(in_window(r, 100));
  EXPECT_TRUE(in_window(r, 199.999));
  EXPECT_FALSE(in_window(r, 200));
  config::ScheduleRule night;
  night.from_s = 72000, night.to_s = 86400, night.period_s = 86400;  // 20:00 to midnight
  EXPECT_TRUE(in_window(night, 86400 + 72000));
  EXPECT_FALSE(in_window(night, 86400 + 71999.9));
  EXPECT_FALSE(in_window(night, 86400));  // midnight: the next day's start
}

Sensed sensed(double t_s, double x_m, double y_m) {
  return {
      .cycle = 0, .t_s = t_s, .area_px = 1000, .danger = 30, .safe = 40, .believed = {x_m, y_m, 0}};
}

TEST(Schedule, TheCycleRecordCarriesTheScaledSignals) {
  config::RobotSpec robot;
  robot.vision.pamp_scale = 0.02;  // 1000 px: PAMP 20
  const CycleRecord plain = cycle_record(robot, sensed(150, 1.5, 1.5));
  EXPECT_DOUBLE_EQ(plain.pamp, 20);
  robot.signals.schedule = {door()};
  const CycleRecord in = cycle_record(robot, sensed(150, 1.5, 1.5));
  EXPECT_DOUBLE_EQ(in.safe, 20);
  EXPECT_DOUBLE_EQ(in.danger, 60);
  EXPECT_DOUBLE_EQ(in.pamp, 0);
  for (const CycleRecord& out : {cycle_record(robot, sensed(150, 0.5, 1.5)),  // outside the zone
                                 cycle_record(robot, sensed(200, 1.5, 1.5)),  // the window ended
                                 cycle_record(robot, sensed(99.9, 1.0, 1.0))}) {
    EXPECT_DOUBLE_EQ(out.safe, 40);
    EXPECT_DOUBLE_EQ(out.danger, 30);
    EXPECT_DOUBLE_EQ(out.pamp, 20);
  }
  // Two rules that hold multiply; a signal scaled past 100 is 100.
  config::ScheduleRule everywhere;
  everywhere.danger = 2;
  robot.signals.schedule.push_back(everywhere);
  EXPECT_DOUBLE_EQ(cycle_record(robot, sensed(150, 1.5, 1.5)).danger, 100);  // 30 x 2 x 2
  EXPECT_DOUBLE_EQ(cycle_record(robot, sensed(250, 1.5, 1.5)).danger, 60);
}

TEST(Schedule, ReadFromTheConfigAndRefusedAtItsLine) {
  const config::Config c = config::parse_config(
      "robot:\n  signals:\n    schedule:\n"
      "      - {zone: [[1, 1], [2, 1], [2, 2]], from_s: 100, to_s: 200, safe: 0.5}\n",
      "e.yaml", DCABOT_SOURCE_DIR);
  ASSERT_EQ(c.robot.signals.schedule.size(), 1u);
  EXPECT_EQ(c.robot.signals.schedule[0].zone.size(), 3u);
  EXPECT_DOUBLE_EQ(c.robot.signals.schedule[0].safe, 0.5);
  try {
    config::parse_config("robot:\n  signals:\n    schedule:\n      - {zone: [[1, 1], [2, 1]]}\n",
                         "e.yaml", DCABOT_SOURCE_DIR);
    FAIL() << "accepted";
  } catch (const InputError& e) {
    EXPECT_THAT(
        e.what(),
        ::testing::HasSubstr("e.yaml:4:16: robot.signals.schedule[0].zone: a zone needs 3 or more"));
  }
}

}  // namespace
}  // namespace dcabot::robot
