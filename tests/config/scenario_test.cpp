// Scenario files: the pen as four walls, shipped scenarios, and geometric rejections.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "dcabot/config/load.hpp"

namespace dcabot::config {
namespace {

const std::filesystem::path kRoot = DCABOT_SOURCE_DIR;
using ::testing::HasSubstr;

std::string rejection(const std::string& yaml) {
  try {
    parse_scenario(yaml, "pen.yaml");
  } catch (const InputError& e) {
    return e.what();
  }
  return "accepted";
}

const std::string kPen =
    "name: t\npen: {width_m: 3, depth_m: 2, wall_height_m: 0.5, wall_thickness_m: 0.1}\n"
    "start: {x_m: 1.5, y_m: 1.0, heading_deg: 0}\n";

TEST(Scenario, PenBecomesFourWallsWhoseInnerFacesBoundTheArena) {
  const ScenarioSpec s = parse_scenario(kPen, "pen.yaml");
  ASSERT_EQ(s.walls.size(), 4u);
  const WallSpec& south = s.walls[0];
  EXPECT_DOUBLE_EQ(south.y0_m + south.thickness_m / 2, 0.0);  // inner face at y = 0
  const WallSpec& north = s.walls[1];
  EXPECT_DOUBLE_EQ(north.y0_m - north.thickness_m / 2, 2.0);
  const WallSpec& east = s.walls[3];
  EXPECT_DOUBLE_EQ(east.x0_m - east.thickness_m / 2, 3.0);
  EXPECT_EQ(s.max_x_m, 3.0);
  EXPECT_EQ(s.max_y_m, 2.0);
}

TEST(Scenario, ShippedScenariosLoad) {
  const ScenarioSpec paper = load_scenario(kRoot / "scenarios/oates2007.yaml");
  EXPECT_EQ(paper.cylinders.size(), 2u);
  EXPECT_DOUBLE_EQ(paper.start.heading_deg, 90);
  EXPECT_NEAR(paper.cylinders[0].colour.r, 1.0, 1e-12);
  const ScenarioSpec large = load_scenario(kRoot / "scenarios/large_pen.yaml");
  EXPECT_EQ(large.cylinders.size(), 3u);
  EXPECT_EQ(large.boxes.size(), 1u);
  EXPECT_EQ(large.max_x_m, 5.0);
}

TEST(Scenario, OverlapsNameBothObjects) {
  EXPECT_THAT(rejection(kPen + "cylinders:\n  - {name: A, x_m: 0.5, y_m: 0.5, radius_m: 0.2}\n"
                               "  - {name: B, x_m: 0.8, y_m: 0.5, radius_m: 0.2}\n"),
              HasSubstr("cylinder 'A' overlaps cylinder 'B'"));
  EXPECT_THAT(
      rejection(kPen + "cylinders: [{name: A, x_m: 0.5, y_m: 0.5, radius_m: 0.2}]\n"
                       "boxes: [{name: C, x_m: 0.85, y_m: 0.5, size_x_m: 0.4, size_y_m: 0.4}]\n"),
      HasSubstr("cylinder 'A' overlaps box 'C'"));
  // Rotated 45 degrees, the box's corner reaches 0.28 m: it hits a cylinder 0.35 m away.
  EXPECT_THAT(
      rejection(kPen +
                "boxes: [{name: C, x_m: 0.5, y_m: 0.5, size_x_m: 0.4, size_y_m: 0.4, yaw_deg: 45},"
                " {name: D, x_m: 0.9, y_m: 0.5, size_x_m: 0.2, size_y_m: 0.2, yaw_deg: 45}]\n"),
      HasSubstr("box 'C' overlaps box 'D'"));
  EXPECT_EQ(
      rejection(kPen +
                "boxes: [{name: C, x_m: 0.5, y_m: 0.5, size_x_m: 0.4, size_y_m: 0.4},"
                " {name: D, x_m: 0.9, y_m: 0.5, size_x_m: 0.2, size_y_m: 0.2, yaw_deg: 45}]\n"),
      "accepted");
  EXPECT_THAT(rejection(kPen + "cylinders: [{name: A, x_m: 2.95, y_m: 1, radius_m: 0.1}]\n"),
              HasSubstr("cylinder 'A' lies (partly) outside the arena"));
}

TEST(Scenario, StartPoseMustLeaveRoomToTurn) {
  EXPECT_THAT(rejection("name: t\npen: {width_m: 3, depth_m: 2}\n"
                        "start: {x_m: 0.1, y_m: 1, heading_deg: 0}\n"),
              HasSubstr("pen.yaml:3:8: start: start pose (0.1, 1) puts the robot (radius 0.25 m) "
                        "outside the arena"));
  EXPECT_THAT(rejection(kPen + "cylinders: [{name: A, x_m: 1.7, y_m: 1.0, radius_m: 0.1}]\n"),
              HasSubstr("start pose (1.5, 1) puts the robot (radius 0.25 m) inside cylinder 'A'"));
  EXPECT_EQ(rejection("name: t\npen: {width_m: 3, depth_m: 2}\n"),
            "pen.yaml:1:1: missing key start");
}

TEST(Scenario, StartPoseUsesTheGivenRadius) {
  const std::string near_wall =
      "name: t\npen: {width_m: 3, depth_m: 2}\nstart: {x_m: 0.2, y_m: 1, heading_deg: 0}\n";
  EXPECT_NO_THROW(parse_scenario(near_wall, "pen.yaml", 0.2));
  EXPECT_THROW(parse_scenario(near_wall, "pen.yaml", 0.25), InputError);
}

TEST(Scenario, StrictKeysAndNames) {
  EXPECT_THAT(
      rejection(kPen + "cylinders: [{name: A, x_m: 0.5, y_m: 0.5, radius: 0.1}]\n"),
      HasSubstr("pen.yaml:4:43: cylinders[0].radius: unknown key (did you mean 'radius_m'?)"));
  EXPECT_EQ(
      rejection(kPen + "cylinders: [{name: A, x_m: 0.5, y_m: 0.5}, {name: A, x_m: 2, y_m: 1.5}]\n"),
      "pen.yaml:4:51: cylinders[1].name: cylinder name 'A' is used twice");
  EXPECT_THAT(
      rejection(kPen + "cylinders: [{name: A, x_m: 0.5, y_m: 0.5, colour: [255, 0]}]\n"),
      HasSubstr("cylinders[0].colour: expected [r, g, b] with channels 0..255, got a list"));
  EXPECT_THAT(rejection("name: t\nstart: {x_m: 1, y_m: 1, heading_deg: 0}\n"),
              HasSubstr("a scenario needs a 'pen' or at least one wall"));
}

TEST(Scenario, RequiredKeysAreMissingNotMisplaced) {
  EXPECT_EQ(rejection(kPen + "cylinders: [{name: A, y_m: 0.5}]\n"),
            "pen.yaml:4:13: cylinders[0]: missing key x_m");
  EXPECT_EQ(rejection(kPen + "cylinders: [{x_m: 0.5, y_m: 0.5}]\n"),
            "pen.yaml:4:13: cylinders[0]: missing key name");
  EXPECT_EQ(rejection(kPen + "walls: [{name: w, x0_m: 1, y0_m: 1, x1_m: 2}]\n"),
            "pen.yaml:4:9: walls[0]: missing key y1_m");
  EXPECT_EQ(rejection("name: t\npen: {width_m: 3, depth_m: 2}\nstart: {y_m: 1}\n"),
            "pen.yaml:3:8: start: missing key x_m");
}

TEST(Scenario, WallsLieInsideThePen) {
  EXPECT_EQ(
      rejection("name: t\npen: {width_m: 3, depth_m: 3}\n"
                "start: {x_m: 1.5, y_m: 2, heading_deg: 0}\n"
                "walls: [{name: long, x0_m: 1, y0_m: 1, x1_m: 10, y1_m: 1}]\n"),
      "pen.yaml:4:9: walls[0]: wall 'long' ends at (10, 1), outside the pen [0, 3] x [0, 3] m");
  EXPECT_EQ(rejection(kPen + "walls: [{name: divider, x0_m: 1, y0_m: 0, x1_m: 1, y1_m: 0.5}]\n"),
            "accepted");
  EXPECT_THAT(
      rejection("name: t\nstart: {x_m: 1, y_m: 1}\n"
                "walls: [{name: a, x0_m: 0, y0_m: 0, x1_m: 0.2, y1_m: 0}]\n"),
      HasSubstr("walls: the walls span [0, 0.2] x [0, 0] m; an arena is 0.5..100 m a side"));
}

TEST(Scenario, PhysicalRanges) {
  EXPECT_THAT(rejection("name: t\npen: {width_m: 1e6, depth_m: 3}\nstart: {x_m: 1, y_m: 1}\n"),
              HasSubstr("pen.yaml:2:16: pen.width_m: expected a number in 0.5..100 m, got 1e6"));
  EXPECT_THAT(rejection("name: t\npen: {width_m: 1e308, depth_m: 3}\nstart: {x_m: 1, y_m: 1}\n"),
              HasSubstr("expected a number in 0.5..100 m, got 1e308"));
  EXPECT_THAT(rejection(kPen + "cylinders: [{name: A, x_m: .nan, y_m: 0.5}]\n"),
              HasSubstr("cylinders[0].x_m: expected a number in -100..100 m, got .nan"));
}

TEST(Scenario, ReadBackFromItsWrittenForm) {
  const ScenarioSpec s = load_scenario(kRoot / "scenarios/large_pen.yaml");
  const ScenarioSpec file_form = before_writing(s);
  EXPECT_TRUE(file_form.walls.empty());  // the pen's four are generated
  ScenarioSpec again = file_form;
  after_reading(again);
  ASSERT_EQ(again.walls.size(), s.walls.size());
  EXPECT_EQ(again.walls[2].name, "west wall");
  EXPECT_EQ(again.max_x_m, 5.0);
}

}  // namespace
}  // namespace dcabot::config
