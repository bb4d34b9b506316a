// Geometric rules of a scenario: names unique, walls inside the pen, the
// arena of sane size, obstacles inside it and apart, and a start pose from
// which the robot can turn in place. Each broken rule names its key.
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <set>

#include "dcabot/config/load.hpp"
#include "dcabot/config/timeline.hpp"
#include "geometry2d.hpp"

namespace dcabot::config {
namespace {

using detail::Footprint;

/// Cylinders then boxes, with the key of each.
std::vector<std::pair<Footprint, std::string>> obstacle_footprints(const ScenarioSpec& s) {
  std::vector<std::pair<Footprint, std::string>> out;
  for (std::size_t i = 0; i < s.cylinders.size(); ++i) {
    const auto& c = s.cylinders[i];
    if (!c.present) continue;
    out.push_back({{Footprint::Kind::circle,
                    {c.x_m, c.y_m},
                    c.radius_m,
                    0,
                    0,
                    0,
                    "cylinder '" + c.name + "'"},
                   fmt::format("cylinders[{}]", i)});
  }
  for (std::size_t i = 0; i < s.boxes.size(); ++i) {
    const auto& b = s.boxes[i];
    if (!b.present) continue;
    out.push_back({{Footprint::Kind::rect,
                    {b.x_m, b.y_m},
                    0,
                    b.size_x_m / 2,
                    b.size_y_m / 2,
                    b.yaw_deg * std::numbers::pi / 180,
                    "box '" + b.name + "'"},
                   fmt::format("boxes[{}]", i)});
  }
  return out;
}

std::vector<Footprint> wall_footprints(const ScenarioSpec& s) {
  std::vector<Footprint> out;
  for (const auto& w : s.walls) {
    const double length = std::hypot(w.x1_m - w.x0_m, w.y1_m - w.y0_m);
    out.push_back({Footprint::Kind::rect,
                   {(w.x0_m + w.x1_m) / 2, (w.y0_m + w.y1_m) / 2},
                   0,
                   length / 2,
                   w.thickness_m / 2,
                   std::atan2(w.y1_m - w.y0_m, w.x1_m - w.x0_m),
                   "wall '" + w.name + "'"});
  }
  return out;
}

/// Half-extents of a footprint's bounding box, for the inside-the-arena test.
void extent(const Footprint& f, double& hx, double& hy) {
  if (f.kind == Footprint::Kind::circle) {
    hx = hy = f.radius_m;
    return;
  }
  const double c = std::abs(std::cos(f.yaw_rad)), s = std::abs(std::sin(f.yaw_rad));
  hx = c * f.half_x_m + s * f.half_y_m;
  hy = s * f.half_x_m + c * f.half_y_m;
}

std::string arena_text(const ScenarioSpec& s) {
  return fmt::format("[{}, {}] x [{}, {}] m", format_double(s.min_x_m), format_double(s.max_x_m),
                     format_double(s.min_y_m), format_double(s.max_y_m));
}

/// `file_walls` are the walls the file lists (after the pen's, in `s.walls`).
std::optional<schema::Problem> name_problem(const ScenarioSpec& s, std::size_t file_walls) {
  std::set<std::string> seen;
  const std::size_t first_file_wall = s.walls.size() - file_walls;
  for (std::size_t i = 0; i < s.walls.size(); ++i)
    if (!seen.insert(s.walls[i].name).second)
      return schema::Problem{fmt::format("walls[{}].name", i - first_file_wall),
                             fmt::format("wall name '{}' is used twice", s.walls[i].name)};
  for (std::size_t i = 0; i < s.cylinders.size(); ++i)
    if (!seen.insert(s.cylinders[i].name).second)
      return schema::Problem{fmt::format("cylinders[{}].name", i),
                             fmt::format("cylinder name '{}' is used twice", s.cylinders[i].name)};
  for (std::size_t i = 0; i < s.boxes.size(); ++i)
    if (!seen.insert(s.boxes[i].name).second)
      return schema::Problem{fmt::format("boxes[{}].name", i),
                             fmt::format("box name '{}' is used twice", s.boxes[i].name)};
  return std::nullopt;
}

std::optional<schema::Problem> arena_problem(const ScenarioSpec& file_form, const ScenarioSpec& s) {
  constexpr double kTolM = 1e-9;
  if (s.pen) {
    for (std::size_t i = 0; i < file_form.walls.size(); ++i) {
      const WallSpec& w = file_form.walls[i];
      for (const auto& [x, y] : {std::pair{w.x0_m, w.y0_m}, std::pair{w.x1_m, w.y1_m}})
        if (x < -kTolM || x > s.max_x_m + kTolM || y < -kTolM || y > s.max_y_m + kTolM)
          return schema::Problem{
              fmt::format("walls[{}]", i),
              fmt::format("wall '{}' ends at ({}, {}), outside the pen {}", w.name,
                          format_double(x), format_double(y), arena_text(s))};
    }
    return std::nullopt;
  }
  const double width = s.max_x_m - s.min_x_m, depth = s.max_y_m - s.min_y_m;
  if (std::max(width, depth) > 100 || std::max(width, depth) < 0.5)
    return schema::Problem{
        "walls", fmt::format("the walls span {}; an arena is 0.5..100 m a side", arena_text(s))};
  return std::nullopt;
}

std::optional<schema::Problem> obstacle_problem(const ScenarioSpec& s) {
  const auto obstacles = obstacle_footprints(s);
  const auto walls = wall_footprints(s);
  for (std::size_t i = 0; i < obstacles.size(); ++i) {
    const auto& [o, key] = obstacles[i];
    double hx = 0, hy = 0;
    extent(o, hx, hy);
    if (o.centre.x - hx < s.min_x_m || o.centre.x + hx > s.max_x_m || o.centre.y - hy < s.min_y_m ||
        o.centre.y + hy > s.max_y_m)
      return schema::Problem{
          key, fmt::format("{} lies (partly) outside the arena {}", o.name, arena_text(s))};
    for (std::size_t j = i + 1; j < obstacles.size(); ++j)
      if (detail::overlap(o, obstacles[j].first))
        return schema::Problem{obstacles[j].second,
                               fmt::format("{} overlaps {}", o.name, obstacles[j].first.name)};
    for (const auto& w : walls)
      if (detail::overlap(o, w))
        return schema::Problem{key, fmt::format("{} overlaps {}", o.name, w.name)};
  }
  return std::nullopt;
}

constexpr int kMaxPathChecks = 2000;  ///< states checked along one follow event's path
constexpr double kPathCheckM = 0.01;  ///< at most this far apart

/// The times the world is checked at for the events (each an event's index):
/// every event's own, and along a path every centimetre; in time order.
std::vector<std::pair<double, std::size_t>> check_times(const ScenarioSpec& s) {
  std::vector<std::pair<double, std::size_t>> out;
  for (std::size_t i = 0; i < s.events.size(); ++i) {
    const EventSpec& e = s.events[i];
    out.push_back({e.t_s, i});
    if (e.action != EventAction::follow) continue;
    const double end_s = arrival_s(s, i);
    const double step_s = std::max((end_s - e.t_s) / kMaxPathChecks, kPathCheckM / e.speed_mps);
    for (int k = 1; e.t_s + k * step_s < end_s; ++k) out.push_back({e.t_s + k * step_s, i});
    out.push_back({end_s, i});
  }
  std::stable_sort(out.begin(), out.end(),
                   [](const auto& a, const auto& b) { return a.first < b.first; });
  return out;
}

/// The first event that names no object, or whose world (at its time or
/// along its path) breaks a rule of obstacle_problem or, with a radius, the
/// start pose's. The world was right before, so the first failing check is
/// the event's that made it.
std::optional<schema::Problem> events_problem(const ScenarioSpec& s,
                                              std::optional<double> robot_radius_m) {
  for (std::size_t i = 0; i < s.events.size(); ++i)
    if (!find_object(s, s.events[i].object))
      return schema::Problem{fmt::format("events[{}].object", i),
                             fmt::format("no cylinder or box is named '{}'", s.events[i].object)};
  for (const auto& [t_s, i] : check_times(s)) {
    const ScenarioSpec now = scenario_at(s, t_s);
    std::optional<std::string> why;
    if (auto p = obstacle_problem(now)) why = p->reason;
    if (!why && robot_radius_m) {
      try {
        check_pose(now, now.start, "", "start pose", *robot_radius_m);
      } catch (const InputError& e) {
        why = e.what();
        if (why->rfind(": ", 0) == 0) why->erase(0, 2);  // check_pose's empty file name
      }
    }
    if (why)
      return schema::Problem{
          fmt::format("events[{}]", i),
          fmt::format("at t = {} s: {}", format_double(std::round(t_s * 1e3) / 1e3), *why)};
  }
  return std::nullopt;
}

}  // namespace

std::optional<schema::Problem> geometry_problem(const ScenarioSpec& file_form) {
  if (!file_form.pen && file_form.walls.empty())
    return schema::Problem{"", "a scenario needs a 'pen' or at least one wall"};
  ScenarioSpec s = file_form;
  after_reading(s);
  if (auto p = name_problem(s, file_form.walls.size())) return p;
  if (auto p = arena_problem(file_form, s)) return p;
  if (auto p = obstacle_problem(s)) return p;
  return events_problem(s, std::nullopt);
}

std::optional<schema::Problem> start_pose_problem(const ScenarioSpec& s, double robot_radius_m) {
  try {
    check_pose(s, s.start, "", "start pose", robot_radius_m);
  } catch (const InputError& e) {
    std::string what = e.what();
    if (what.rfind(": ", 0) == 0) what.erase(0, 2);  // check_pose's empty file name
    return schema::Problem{"start", what};
  }
  return events_problem(s, robot_radius_m);
}

void validate_scenario(const ScenarioSpec& s, const std::string& name) {
  if (const auto p = geometry_problem(before_writing(s)))
    throw InputError(located(name, 0, 0, p->key, p->reason));
  check_pose(s, s.start, name, "start pose");
}

void check_pose(const ScenarioSpec& s, const Pose2& pose, const std::string& name,
                const std::string& what, double robot_radius_m) {
  const Footprint robot{Footprint::Kind::circle, {pose.x_m, pose.y_m}, robot_radius_m, 0, 0, 0, ""};
  const std::string at =
      fmt::format("{} ({}, {})", what, format_double(pose.x_m), format_double(pose.y_m));
  if (!std::isfinite(pose.x_m) || !std::isfinite(pose.y_m) || !std::isfinite(pose.heading_deg))
    throw InputError(fmt::format("{}: {} is not a finite pose", name, at));
  if (pose.x_m - robot_radius_m < s.min_x_m || pose.x_m + robot_radius_m > s.max_x_m ||
      pose.y_m - robot_radius_m < s.min_y_m || pose.y_m + robot_radius_m > s.max_y_m)
    throw InputError(fmt::format("{}: {} puts the robot (radius {} m) outside the arena {}", name,
                                 at, format_double(robot_radius_m), arena_text(s)));
  for (const auto& [f, key] : obstacle_footprints(s))
    if (detail::overlap(robot, f))
      throw InputError(fmt::format("{}: {} puts the robot (radius {} m) inside {}", name, at,
                                   format_double(robot_radius_m), f.name));
  for (const auto& f : wall_footprints(s))
    if (detail::overlap(robot, f))
      throw InputError(fmt::format("{}: {} puts the robot (radius {} m) inside {}", name, at,
                                   format_double(robot_radius_m), f.name));
}

}  // namespace dcabot::config
