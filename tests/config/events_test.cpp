// Scenario events: the timeline of objects (hand-computed positions along a
// path, epochs) and the rejections of an event that would put an object
// inside a wall, another object or the robot's start pose, at file:line.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "dcabot/config/load.hpp"
#include "dcabot/config/timeline.hpp"

namespace dcabot::config {
namespace {

using ::testing::ElementsAre;
using ::testing::HasSubstr;

const std::string kPen =
    "name: t\npen: {width_m: 3, depth_m: 3}\n"
    "start: {x_m: 1.5, y_m: 0.4, heading_deg: 90}\n"
    "cylinders:\n"
    "  - {name: A, x_m: 0.9, y_m: 2.1, radius_m: 0.1, anomalous: true}\n"
    "  - {name: I, x_m: 0.3, y_m: 1.5, radius_m: 0.1, present: false}\n"
    "boxes: [{name: K, x_m: 2.5, y_m: 2.5, size_x_m: 0.2, size_y_m: 0.2}]\n";

std::string rejection(const std::string& yaml) {
  try {
    parse_scenario(yaml, "pen.yaml");
  } catch (const InputError& e) {
    return e.what();
  }
  return "accepted";
}

TEST(Events, AnObjectFollowsItsWaypointsAtItsSpeed) {
  const ScenarioSpec s = parse_scenario(
      kPen +
          "events:\n"
          "  - {t_s: 300, object: I, action: appear}\n"
          "  - {t_s: 300, object: I, action: follow, waypoints: [[2.7, 1.5], [2.7, 0.5]], "
          "speed_mps: 0.2}\n"
          "  - {t_s: 400, object: A, action: anomalous, anomalous: false}\n"
          "  - {t_s: 50, object: K, action: move, at: [2.0, 2.6]}\n",
      "pen.yaml");
  ASSERT_EQ(s.events.size(), 4u);
  EXPECT_FALSE(scenario_at(s, 299).cylinders[1].present);
  EXPECT_TRUE(scenario_at(s, 300).cylinders[1].present);
  // 2.4 m to the first waypoint at 0.2 m/s: 12 s; then 1 m down in 5 s more.
  EXPECT_NEAR(scenario_at(s, 306).cylinders[1].x_m, 0.3 + 1.2, 1e-12);
  EXPECT_NEAR(scenario_at(s, 314.5).cylinders[1].y_m, 1.5 - 0.5, 1e-12);
  EXPECT_NEAR(scenario_at(s, 314.5).cylinders[1].x_m, 2.7, 1e-12);
  EXPECT_NEAR(scenario_at(s, 1000).cylinders[1].y_m, 0.5, 1e-12);
  EXPECT_DOUBLE_EQ(arrival_s(s, 1), 317.0);
  EXPECT_TRUE(scenario_at(s, 399).cylinders[0].anomalous);
  EXPECT_FALSE(scenario_at(s, 400).cylinders[0].anomalous);
  EXPECT_DOUBLE_EQ(scenario_at(s, 49).boxes[0].x_m, 2.5);
  EXPECT_DOUBLE_EQ(scenario_at(s, 50).boxes[0].x_m, 2.0);
  // Epochs: 0, the move, the appear, every 5 s of the path, its arrival, the mark.
  EXPECT_THAT(epoch_starts(s, 5, 600), ElementsAre(0, 50, 300, 305, 310, 315, 317, 400));
  EXPECT_THAT(epoch_starts(s, 5, 310), ElementsAre(0, 50, 300, 305));
  EXPECT_DOUBLE_EQ(epoch_sample_s({0, 50, 300}, 1, 600), 175);
  EXPECT_DOUBLE_EQ(epoch_sample_s({0, 50, 300}, 2, 600), 450);
}

TEST(Events, NoEventsIsOneEpoch) {
  const ScenarioSpec s = parse_scenario(kPen, "pen.yaml");
  EXPECT_THAT(epoch_starts(s, 10, 600), ElementsAre(0));
  EXPECT_TRUE(changing_objects(s).empty());
}

TEST(Events, AnAbsentObjectMayStandWhereAnotherIsUntilItAppears) {
  // I (absent) overlaps nothing present at the start; appearing into A is refused.
  EXPECT_EQ(rejection(kPen + "events: [{t_s: 10, object: I, action: appear}]\n"), "accepted");
  EXPECT_THAT(
      rejection(kPen + "events:\n"
                       "  - {t_s: 10, object: I, action: appear, at: [0.95, 2.1]}\n"),
      HasSubstr("pen.yaml:9:5: events[0]: at t = 10 s: cylinder 'A' overlaps cylinder 'I'"));
}

TEST(Events, AnEventIntoAWallOrAnObjectOrTheStartIsRefusedAtItsLine) {
  EXPECT_THAT(
      rejection(kPen + "events:\n"
                       "  - {t_s: 10, object: K, action: move, at: [2.95, 1.0]}\n"),
      HasSubstr("pen.yaml:9:5: events[0]: at t = 10 s: box 'K' lies (partly) outside the arena"));
  // A path through A at 0.1 m/s: 1.6 m west, then south until K's edge (0.1 m from its
  // centre) passes A's (0.1 m from y = 2.1): 1.8 m, touching at t = 19 s, overlapping after.
  EXPECT_THAT(rejection(kPen + "events:\n"
                               "  - {t_s: 1, object: K, action: follow, waypoints: [[0.9, 2.5], "
                               "[0.9, 1.5]]}\n"),
              HasSubstr("pen.yaml:9:5: events[0]: at t = 19.1 s: cylinder 'A' overlaps box 'K'"));
  EXPECT_THAT(
      rejection(kPen + "events:\n"
                       "  - {t_s: 10, object: K, action: move, at: [1.5, 0.5]}\n"),
      HasSubstr("pen.yaml:9:5: events[0]: at t = 10 s: start pose (1.5, 0.4) puts the robot"));
  EXPECT_THAT(rejection(kPen + "events: [{t_s: 10, object: Z, action: disappear}]\n"),
              HasSubstr("events[0].object: no cylinder or box is named 'Z'"));
  EXPECT_THAT(rejection(kPen + "events: [{t_s: 10, object: K, action: move}]\n"),
              HasSubstr("events[0].at: a move needs 'at'"));
  EXPECT_THAT(rejection(kPen + "events: [{t_s: 10, object: K, action: jump}]\n"),
              HasSubstr("expected one of appear, disappear, move, follow, anomalous"));
}

TEST(Events, AnObjectsNameNeedsNoCsvQuoting) {
  // Its name is a field of events.csv and latency.csv.
  const std::string head =
      "name: t\npen: {width_m: 3, depth_m: 3}\nstart: {x_m: 1.5, y_m: 0.4}\nboxes:\n";
  EXPECT_THAT(rejection(head + "  - {name: \"K,2\", x_m: 1.5, y_m: 2.5}\n"),
              HasSubstr("pen.yaml:5:12: boxes[0].name: a name may not hold a comma"));
  EXPECT_THAT(rejection("name: t\npen: {width_m: 3, depth_m: 3}\n"
                        "start: {x_m: 1.5, y_m: 0.4}\n"
                        "cylinders: [{name: 'say \"hi\"', x_m: 1, y_m: 1}]\n"),
              HasSubstr("cylinders[0].name: a name may not hold a comma, a double quote"));
  EXPECT_EQ(rejection(head + "  - {name: K-2_b, x_m: 1.5, y_m: 2.5}\n"), "accepted");
}

}  // namespace
}  // namespace dcabot::config
