// Scenario files: strict reading, the pen expanded into walls, and geometric
// validation (overlaps, start pose) that names the objects involved.
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <filesystem>

#include "dcabot/common/files.hpp"
#include "dcabot/config/load.hpp"
#include "geometry2d.hpp"
#include "readers.hpp"

namespace dcabot::config {
namespace detail {

void read_colour(MapReader& r, const char* key, Rgb& out) {
  std::vector<double> rgb;
  r.numbers(key, rgb, within(0, 255, "a colour channel 0..255"), 3, 3);
  if (rgb.size() == 3) out = {rgb[0] / 255.0, rgb[1] / 255.0, rgb[2] / 255.0};
}

namespace {

PenSpec read_pen(MapReader r) {
  PenSpec pen;
  r.number("width_m", pen.width_m, positive());
  r.number("depth_m", pen.depth_m, positive());
  r.number("wall_height_m", pen.wall_height_m, positive());
  r.number("wall_thickness_m", pen.wall_thickness_m, positive());
  read_colour(r, "colour", pen.colour);
  r.finish();
  return pen;
}

/// Four walls whose inner faces bound [0, width] x [0, depth]; they overlap at the corners.
std::vector<WallSpec> pen_walls(const PenSpec& pen) {
  const double t = pen.wall_thickness_m, w = pen.width_m, d = pen.depth_m, h = t / 2;
  auto wall = [&](const char* name, double x0, double y0, double x1, double y1) {
    return WallSpec{name, x0, y0, x1, y1, t, pen.wall_height_m, pen.colour};
  };
  return {wall("south wall", -t, -h, w + t, -h), wall("north wall", -t, d + h, w + t, d + h),
          wall("west wall", -h, -t, -h, d + t), wall("east wall", w + h, -t, w + h, d + t)};
}

void read_cylinder(MapReader& r, CylinderSpec& c) {
  r.string("name", c.name);
  r.number("x_m", c.x_m);
  r.number("y_m", c.y_m);
  r.number("radius_m", c.radius_m, positive());
  r.number("height_m", c.height_m, positive());
  read_colour(r, "colour", c.colour);
  r.boolean("anomalous", c.anomalous);
}

void read_box(MapReader& r, BoxSpec& b) {
  r.string("name", b.name);
  r.number("x_m", b.x_m);
  r.number("y_m", b.y_m);
  r.number("size_x_m", b.size_x_m, positive());
  r.number("size_y_m", b.size_y_m, positive());
  r.number("height_m", b.height_m, positive());
  r.number("yaw_deg", b.yaw_deg, within(-360, 360, "an angle in -360..360 degrees"));
  read_colour(r, "colour", b.colour);
  r.boolean("anomalous", b.anomalous);
}

void read_wall(MapReader& r, WallSpec& w) {
  r.string("name", w.name);
  r.number("x0_m", w.x0_m);
  r.number("y0_m", w.y0_m);
  r.number("x1_m", w.x1_m);
  r.number("y1_m", w.y1_m);
  r.number("thickness_m", w.thickness_m, positive());
  r.number("height_m", w.height_m, positive());
  read_colour(r, "colour", w.colour);
  if (w.x0_m == w.x1_m && w.y0_m == w.y1_m) r.fail_here("a wall needs two distinct end points");
}

void set_bounds(ScenarioSpec& s) {
  if (s.pen) {
    s.min_x_m = 0, s.min_y_m = 0, s.max_x_m = s.pen->width_m, s.max_y_m = s.pen->depth_m;
    return;
  }
  s.min_x_m = s.min_y_m = 1e300;
  s.max_x_m = s.max_y_m = -1e300;
  for (const auto& w : s.walls) {
    s.min_x_m = std::min({s.min_x_m, w.x0_m, w.x1_m});
    s.max_x_m = std::max({s.max_x_m, w.x0_m, w.x1_m});
    s.min_y_m = std::min({s.min_y_m, w.y0_m, w.y1_m});
    s.max_y_m = std::max({s.max_y_m, w.y0_m, w.y1_m});
  }
}

}  // namespace

ScenarioSpec read_scenario(MapReader& r) {
  ScenarioSpec s;
  r.string("name", s.name);
  if (r.has("pen")) s.pen = read_pen(r.map("pen"));
  if (s.pen) s.walls = pen_walls(*s.pen);
  r.list("walls", [&](MapReader& e, std::size_t) { read_wall(e, s.walls.emplace_back()); });
  r.list("cylinders",
         [&](MapReader& e, std::size_t) { read_cylinder(e, s.cylinders.emplace_back()); });
  r.list("boxes", [&](MapReader& e, std::size_t) { read_box(e, s.boxes.emplace_back()); });
  read_colour(r, "floor_colour", s.floor_colour);
  MapReader light = r.map("light");
  light.number("x_m", s.light.x_m);
  light.number("y_m", s.light.y_m);
  light.number("z_m", s.light.z_m, positive());
  light.number("ambient", s.light.ambient, within(0, 1, "a fraction 0..1"));
  light.number("diffuse", s.light.diffuse, within(0, 1, "a fraction 0..1"));
  light.finish();
  MapReader start = r.map("start");
  if (!r.has("start")) r.fail_here("missing key 'start' (the robot's start pose)");
  start.number("x_m", s.start.x_m);
  start.number("y_m", s.start.y_m);
  start.number("heading_deg", s.start.heading_deg,
               within(-360, 360, "an angle in -360..360 degrees"));
  start.finish();
  if (s.walls.empty()) r.fail_here("a scenario needs a 'pen' or at least one wall");
  set_bounds(s);
  return s;
}

}  // namespace detail

ScenarioSpec parse_scenario(std::string_view yaml, const std::string& name) {
  YAML::Node root = detail::parse_yaml(yaml, name);
  auto source = std::make_shared<detail::Source>(detail::Source{name, {}});
  detail::MapReader reader(root, source, "");
  ScenarioSpec scenario = detail::read_scenario(reader);
  reader.finish();
  validate_scenario(scenario, name);
  return scenario;
}

ScenarioSpec load_scenario(const std::filesystem::path& file) {
  if (!std::filesystem::is_regular_file(file))
    throw InputError(file.string() + ": scenario file not found");
  ScenarioSpec scenario = parse_scenario(read_file(file), file.string());
  scenario.source_file = std::filesystem::absolute(file).lexically_normal().string();
  return scenario;
}

}  // namespace dcabot::config
