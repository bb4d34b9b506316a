// Geometric checks of a scenario: obstacles inside the arena and apart, names
// unique, and a start pose from which the robot can turn in place.
#include <fmt/format.h>

#include <cmath>
#include <numbers>
#include <set>

#include "dcabot/config/load.hpp"
#include "geometry2d.hpp"

namespace dcabot::config {
namespace {

using detail::Footprint;

std::vector<Footprint> obstacle_footprints(const ScenarioSpec& s) {
  std::vector<Footprint> out;
  for (const auto& c : s.cylinders)
    out.push_back({Footprint::Kind::circle,
                   {c.x_m, c.y_m},
                   c.radius_m,
                   0,
                   0,
                   0,
                   "cylinder '" + c.name + "'"});
  for (const auto& b : s.boxes)
    out.push_back({Footprint::Kind::rect,
                   {b.x_m, b.y_m},
                   0,
                   b.size_x_m / 2,
                   b.size_y_m / 2,
                   b.yaw_deg * std::numbers::pi / 180,
                   "box '" + b.name + "'"});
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

void check_names(const ScenarioSpec& s, const std::string& name) {
  std::set<std::string> seen;
  auto add = [&](const std::string& n, const char* kind) {
    if (!seen.insert(n).second)
      throw InputError(fmt::format("{}: {} name '{}' is used twice", name, kind, n));
  };
  for (const auto& w : s.walls) add(w.name, "wall");
  for (const auto& c : s.cylinders) add(c.name, "cylinder");
  for (const auto& b : s.boxes) add(b.name, "box");
}

}  // namespace

void validate_scenario(const ScenarioSpec& s, const std::string& name) {
  check_names(s, name);
  const auto obstacles = obstacle_footprints(s);
  const auto walls = wall_footprints(s);
  for (std::size_t i = 0; i < obstacles.size(); ++i) {
    double hx = 0, hy = 0;
    extent(obstacles[i], hx, hy);
    const auto& c = obstacles[i].centre;
    if (c.x - hx < s.min_x_m || c.x + hx > s.max_x_m || c.y - hy < s.min_y_m ||
        c.y + hy > s.max_y_m)
      throw InputError(fmt::format("{}: {} lies (partly) outside the arena [{}, {}] x [{}, {}] m",
                                   name, obstacles[i].name, s.min_x_m, s.max_x_m, s.min_y_m,
                                   s.max_y_m));
    for (std::size_t j = i + 1; j < obstacles.size(); ++j)
      if (detail::overlap(obstacles[i], obstacles[j]))
        throw InputError(
            fmt::format("{}: {} overlaps {}", name, obstacles[i].name, obstacles[j].name));
    for (const auto& w : walls)
      if (detail::overlap(obstacles[i], w))
        throw InputError(fmt::format("{}: {} overlaps {}", name, obstacles[i].name, w.name));
  }
  check_pose(s, s.start, name, "start pose");
}

void check_pose(const ScenarioSpec& s, const Pose2& pose, const std::string& name,
                const std::string& what, double robot_radius_m) {
  const Footprint robot{Footprint::Kind::circle, {pose.x_m, pose.y_m}, robot_radius_m, 0, 0, 0, ""};
  if (pose.x_m - robot_radius_m < s.min_x_m || pose.x_m + robot_radius_m > s.max_x_m ||
      pose.y_m - robot_radius_m < s.min_y_m || pose.y_m + robot_radius_m > s.max_y_m)
    throw InputError(fmt::format(
        "{}: {} ({}, {}) puts the robot (radius {} m) outside the arena [{}, {}] x [{}, {}] m",
        name, what, pose.x_m, pose.y_m, robot_radius_m, s.min_x_m, s.max_x_m, s.min_y_m,
        s.max_y_m));
  for (const auto& group : {obstacle_footprints(s), wall_footprints(s)})
    for (const auto& f : group)
      if (detail::overlap(robot, f))
        throw InputError(fmt::format("{}: {} ({}, {}) puts the robot (radius {} m) inside {}", name,
                                     what, pose.x_m, pose.y_m, robot_radius_m, f.name));
}

}  // namespace dcabot::config
