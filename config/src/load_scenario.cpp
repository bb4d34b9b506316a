// Scenario files: read through the schema (scenario.hpp), the pen expanded
// into walls after reading and taken out again before writing.
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <optional>

#include "dcabot/config/load.hpp"
#include "yaml_read.hpp"

namespace dcabot::config {
namespace {

/// Four walls whose inner faces bound [0, width] x [0, depth]; they overlap at the corners.
std::vector<WallSpec> pen_walls(const PenSpec& pen) {
  const double t = pen.wall_thickness_m, w = pen.width_m, d = pen.depth_m, h = t / 2;
  auto wall = [&](const char* name, double x0, double y0, double x1, double y1) {
    return WallSpec{name, x0, y0, x1, y1, t, pen.wall_height_m, pen.colour};
  };
  return {wall("south wall", -t, -h, w + t, -h), wall("north wall", -t, d + h, w + t, d + h),
          wall("west wall", -h, -t, -h, d + t), wall("east wall", w + h, -t, w + h, d + t)};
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

/// A scenario file's root read and checked; with a radius, also its start pose.
ScenarioSpec read_root(const YAML::Node& root, detail::Context& ctx,
                       std::optional<double> robot_radius_m) {
  if (root.IsDefined() && !root.IsNull() && !root.IsMap())
    throw InputError(located(ctx.file, 1, 1, "", "expected a mapping of keys at the top level"));
  ScenarioSpec s;
  detail::Reader reader(root, ctx, "");
  visit(reader, s);
  reader.finish();
  after_reading(s);
  if (robot_radius_m) {
    reader.check_with([&] { return start_pose_problem(s, *robot_radius_m); });
    reader.finish();  // reports it
  }
  return s;
}

}  // namespace

void after_reading(ScenarioSpec& s) {
  std::vector<WallSpec> walls = s.pen ? pen_walls(*s.pen) : std::vector<WallSpec>{};
  walls.insert(walls.end(), s.walls.begin(), s.walls.end());
  s.walls = std::move(walls);
  set_bounds(s);
}

ScenarioSpec before_writing(const ScenarioSpec& s) {
  ScenarioSpec out = s;
  if (s.pen)
    out.walls.erase(out.walls.begin(),
                    out.walls.begin() + std::min<std::ptrdiff_t>(4, std::ssize(out.walls)));
  return out;
}

namespace detail {

void read_scenario_file(const std::filesystem::path& file, KeyLocations* locations,
                        ScenarioSpec& out) {
  const std::string text = read_yaml_file(file, "scenario file");
  Context ctx{
      file.string(), std::filesystem::absolute(file).parent_path(), {}, locations, "scenario."};
  // The start pose is the config's to check: only it knows the robot's radius.
  out = read_root(parse_yaml(text, ctx.file), ctx, std::nullopt);
  out.source_file = std::filesystem::absolute(file).lexically_normal().string();
}

}  // namespace detail

ScenarioSpec parse_scenario(std::string_view yaml, const std::string& name, double robot_radius_m) {
  KeyLocations locations;
  detail::Context ctx{name, std::filesystem::current_path(), {}, &locations, ""};
  return read_root(detail::parse_yaml(yaml, name), ctx, robot_radius_m);
}

ScenarioSpec load_scenario(const std::filesystem::path& file, double robot_radius_m) {
  const std::string text = detail::read_yaml_file(file, "scenario file");
  KeyLocations locations;
  detail::Context ctx{
      file.string(), std::filesystem::absolute(file).parent_path(), {}, &locations, ""};
  ScenarioSpec scenario = read_root(detail::parse_yaml(text, ctx.file), ctx, robot_radius_m);
  scenario.source_file = std::filesystem::absolute(file).lexically_normal().string();
  return scenario;
}

}  // namespace dcabot::config
