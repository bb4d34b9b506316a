// The Pioneer model table against ARCOS.md's per-model table, and the SIP
// unit conversions against hand computation.
#include "dcabot/p3dx/robot_model.hpp"

#include <gtest/gtest.h>

#include <numbers>
#include <string>

namespace dcabot::p3dx {
namespace {

// ARCOS.md "Units differ by robot model", row by row, typed in from the table
// (front -1: not given). Laser mounts: ARCOS.md gives p3dx and p3dx-sh only.
struct Row {
  const char* name;
  double dist, vel, angle, range;
  int vel2;
  double radius, width, length, front;
  int sonars;
};
constexpr Row kArcosMd[] = {
    {"p3dx", 0.485, 1.0, 0.00153, 1.0, 20, 250, 425, 511, 210, 16},
    {"p3dx-sh", 1.0, 1.0, 0.00153, 1.0, 20, 250, 425, 511, 210, 16},
    {"p3at", 0.465, 1.0, 0.00153, 1.0, 20, 500, 505, 626, 313, 16},
    {"p3at-sh", 1.0, 1.0, 0.00153, 1.0, 20, 500, 505, 626, 313, 16},
    {"p2dx", 0.84, 1.0, 0.00153, 0.268, 20, 250, 425, 511, 210, 16},
    {"p2de", 0.969, 1.0, 0.00153, 0.268, 20, 250, 425, 511, 210, 16},
    {"p2at", 1.32, 1.0, 0.00153, 0.268, 20, 500, 505, 626, 313, 16},
    {"peoplebot-sh", 1.0, 1.0, 0.00153, 1.0, 20, 340, 425, 513, -1, 32},
    {"amigo", 0.5083, 0.6154, 0.00153, 1.0, 20, 180, 279, 330, 160, 8},
    {"amigo-sh", 1.0, 1.0, 0.00153, 1.0, 20, 180, 279, 330, 160, 8},
    {"powerbot", 0.5813, 1.0, 0.00153, 1.0, 20, 550, 680, 911, 369, 32},
};

const RobotModel& model(const char* name) {
  const RobotModel* m = find_robot_model(name);
  EXPECT_NE(m, nullptr) << name;
  return *m;
}

TEST(RobotModel, EveryRowMatchesArcosMd) {
  ASSERT_EQ(robot_models().size(), std::size(kArcosMd));
  for (const Row& row : kArcosMd) {
    SCOPED_TRACE(row.name);
    const RobotModel& m = model(row.name);
    EXPECT_EQ(m.name, row.name);
    EXPECT_DOUBLE_EQ(m.dist_conv_mm, row.dist);
    EXPECT_DOUBLE_EQ(m.vel_conv_mmps, row.vel);
    // ARCOS.md rounds 2 pi / 4096 = 0.0015339... to three figures.
    EXPECT_NEAR(m.angle_conv_rad, row.angle, 0.000005);
    EXPECT_DOUBLE_EQ(m.angle_conv_rad * 4096, 2 * std::numbers::pi);
    EXPECT_DOUBLE_EQ(m.range_conv_mm, row.range);
    EXPECT_EQ(m.vel2_divisor_mmps, row.vel2);
    EXPECT_DOUBLE_EQ(m.radius_mm, row.radius);
    EXPECT_DOUBLE_EQ(m.width_mm, row.width);
    EXPECT_DOUBLE_EQ(m.length_mm, row.length);
    if (row.front < 0) {
      EXPECT_FALSE(m.front_mm.has_value());
    } else {
      ASSERT_TRUE(m.front_mm.has_value());
      EXPECT_DOUBLE_EQ(*m.front_mm, row.front);
    }
    EXPECT_EQ(m.sonar_count, row.sonars);
  }
  EXPECT_DOUBLE_EQ(model("p3dx").laser_x_mm, 18);
  EXPECT_DOUBLE_EQ(model("p3dx-sh").laser_x_mm, 21);
}

TEST(RobotModel, LookupIsCaseInsensitiveAndUnknownIsNull) {
  EXPECT_EQ(find_robot_model("P3DX-SH"), &model("p3dx-sh"));
  EXPECT_EQ(find_robot_model("seekur"), nullptr);
  EXPECT_EQ(find_robot_model(""), nullptr);
  EXPECT_EQ(find_robot_model("p3dx-sh "), nullptr);
  EXPECT_EQ(robot_model_names(),
            "p3dx, p3dx-sh, p3at, p3at-sh, p2dx, p2de, p2at, peoplebot-sh, amigo, amigo-sh, "
            "powerbot");
}

TEST(RobotModel, PositionsScaleByDistConvFactorAndWrapAt15Bits) {
  const RobotModel& p3dx = model("p3dx");
  const RobotModel& sh = model("p3dx-sh");
  EXPECT_EQ(p3dx.position_raw(1.0), 2062);  // 1000 / 0.485 = 2061.86
  EXPECT_NEAR(p3dx.position_delta_m(0, 2062), 2062 * 0.485 / 1000, 1e-12);
  EXPECT_EQ(sh.position_raw(1.0), 1000);
  EXPECT_EQ(sh.position_raw(-0.001), 0x7FFF);
  EXPECT_EQ(sh.position_raw(32.768), 0);
  EXPECT_NEAR(sh.position_delta_m(0x7FF0, 0x0010), 0.032, 1e-12);
  EXPECT_NEAR(sh.position_delta_m(0x0010, 0x7FF0), -0.032, 1e-12);
  // The same 32 units across the wrap are 15.52 mm on a p3dx.
  EXPECT_NEAR(p3dx.position_delta_m(0x7FF0, 0x0010), 0.01552, 1e-12);
  // A p3dx wraps every 0x8000 x 0.485 mm = 15.89 m: -1 m is 30707 units.
  EXPECT_EQ(p3dx.position_raw(-1.0), 0x8000 - 2062);
  EXPECT_NEAR(p3dx.position_delta_m(0, p3dx.position_raw(-1.0)), -2062 * 0.485 / 1000, 1e-12);
}

TEST(RobotModel, HeadingHas4096UnitsPerRevolution) {
  const RobotModel& m = model("p3dx");
  EXPECT_EQ(m.heading_raw(std::numbers::pi), -2048);
  EXPECT_EQ(m.heading_raw(std::numbers::pi / 2), 1024);
  EXPECT_EQ(m.heading_raw(-5 * std::numbers::pi / 2), -1024);
  EXPECT_NEAR(m.heading_rad(-1024), -std::numbers::pi / 2, 1e-12);
  EXPECT_NEAR(m.heading_rad(2047), std::numbers::pi * 2047 / 2048, 1e-12);
}

TEST(RobotModel, VelocitiesAndSonarRangesUseTheirOwnFactors) {
  const RobotModel& amigo = model("amigo");
  EXPECT_NEAR(amigo.velocity_mps(1000), 0.6154, 1e-12);
  EXPECT_EQ(amigo.velocity_raw(0.6154), 1000);
  EXPECT_EQ(amigo.velocity_raw(0.3), 487);  // 300 / 0.6154 = 487.5 -> 487 (487.49...)
  const RobotModel& p2dx = model("p2dx");
  EXPECT_EQ(p2dx.range_mm(1000), 268);
  EXPECT_EQ(p2dx.range_raw(268), 1000);
  EXPECT_EQ(p2dx.range_raw(0), 0);  // no echo stays no echo
  EXPECT_EQ(model("p3dx").range_mm(1234), 1234);
}

}  // namespace
}  // namespace dcabot::p3dx
