#pragma once
// Scenario events: at t_s an object (a cylinder or a box of the scenario,
// named) appears, disappears, is moved, starts following waypoints at a
// speed, or changes its `anomalous` mark. An object that should enter later
// is listed with `present: false`. Events apply in time order, those of one
// time in list order; a later move or follow ends a path being followed.
#include <optional>
#include <string>
#include <vector>

#include "dcabot/common/schema.hpp"

namespace dcabot::config {

enum class EventAction { appear, disappear, move, follow, anomalous };

inline constexpr schema::Choice<EventAction> kEventActions[] = {
    {"appear", EventAction::appear},
    {"disappear", EventAction::disappear},
    {"move", EventAction::move},
    {"follow", EventAction::follow},
    {"anomalous", EventAction::anomalous}};

/// A point on the floor, pen frame.
struct PointSpec {
  double x_m{0};
  double y_m{0};
  bool operator==(const PointSpec&) const = default;
};

struct EventSpec {
  double t_s{0};
  std::string object;  ///< a cylinder's or a box's name
  EventAction action{EventAction::appear};
  std::vector<double> at;            ///< [x_m, y_m] or empty; move: where to; appear: where
  std::vector<PointSpec> waypoints;  ///< follow: the path from where it stands
  double speed_mps{0.1};             ///< follow
  bool anomalous{true};              ///< anomalous: the new mark
};

/// Longest event time: 24 h (experiment.duration_s's limit).
inline constexpr double kMaxEventTimeS = 86400;

template <class Archive>
void visit(Archive& a, PointSpec& p) {
  a(p.x_m, "x_m", {.unit = "m", .range = {-100, 100}, .required = true, .help = "pen frame"});
  a(p.y_m, "y_m", {.unit = "m", .range = {-100, 100}, .required = true, .help = "pen frame"});
}

template <class Archive>
void visit(Archive& a, EventSpec& e) {
  a(e.t_s, "t_s",
    {.unit = "s", .range = {0, kMaxEventTimeS}, .required = true, .help = "when, run time"});
  a(e.object, "object",
    {.size = {1, 200}, .required = true, .help = "the name of a cylinder or a box"});
  a.choice(e.action, "action", kEventActions,
           {.required = true, .help = "appear, disappear, move, follow or anomalous"});
  a(e.at, "at",
    {.unit = "m",
     .range = {-100, 100},
     .size = {0, 2},
     .help = "[x_m, y_m]; move: where to; appear: where (else where it was)"});
  a(e.waypoints, "waypoints",
    {.size = {0, 1000}, .flow = true, .tuple = true, .help = "follow: [x_m, y_m] points in order"});
  a(e.speed_mps, "speed_mps", {.unit = "m/s", .range = {0.001, 10}, .help = "follow: its speed"});
  a(e.anomalous, "anomalous", {.help = "anomalous: the object's new mark"});
  a.check(e.at.empty() || e.at.size() == 2, "at", "expected [x_m, y_m]");
  a.check(e.action != EventAction::move || !e.at.empty(), "at", "a move needs 'at'");
  a.check(e.action != EventAction::follow || !e.waypoints.empty(), "waypoints",
          "a follow needs at least one waypoint");
  a.check(e.action == EventAction::move || e.action == EventAction::appear || e.at.empty(), "at",
          "only a move or an appear takes 'at'");
  a.check(e.action == EventAction::follow || e.waypoints.empty(), "waypoints",
          "only a follow takes waypoints");
}

}  // namespace dcabot::config
