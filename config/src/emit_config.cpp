// The resolved configuration as YAML: every field, defaults filled in, the
// scenario inline and paths absolute, so the file alone reproduces the run.
#include <yaml-cpp/yaml.h>

#include <cmath>

#include "dcabot/common/files.hpp"
#include "dcabot/config/load.hpp"
#include "emit.hpp"

namespace dcabot::config {
namespace {

using detail::kv;
using detail::num;
using detail::numbers;

void colour(YAML::Emitter& out, const char* key, const Rgb& c) {
  out << YAML::Key << key << YAML::Value << YAML::Flow << YAML::BeginSeq;
  for (double v : {c.r, c.g, c.b}) out << format_double(std::round(v * 255.0 * 1e6) / 1e6);
  out << YAML::EndSeq;
}

void emit_scenario(YAML::Emitter& out, const ScenarioSpec& s) {
  out << YAML::BeginMap;
  kv(out, "name", s.name);
  const std::size_t pen_walls = s.pen ? 4 : 0;
  if (s.pen) {
    out << YAML::Key << "pen" << YAML::Value << YAML::BeginMap;
    num(out, "width_m", s.pen->width_m);
    num(out, "depth_m", s.pen->depth_m);
    num(out, "wall_height_m", s.pen->wall_height_m);
    num(out, "wall_thickness_m", s.pen->wall_thickness_m);
    colour(out, "colour", s.pen->colour);
    out << YAML::EndMap;
  }
  out << YAML::Key << "walls" << YAML::Value << YAML::BeginSeq;
  for (std::size_t i = pen_walls; i < s.walls.size(); ++i) {
    const auto& w = s.walls[i];
    out << YAML::Flow << YAML::BeginMap;
    kv(out, "name", w.name);
    num(out, "x0_m", w.x0_m), num(out, "y0_m", w.y0_m), num(out, "x1_m", w.x1_m),
        num(out, "y1_m", w.y1_m);
    num(out, "thickness_m", w.thickness_m), num(out, "height_m", w.height_m);
    colour(out, "colour", w.colour);
    out << YAML::EndMap;
  }
  out << YAML::EndSeq << YAML::Key << "cylinders" << YAML::Value << YAML::BeginSeq;
  for (const auto& c : s.cylinders) {
    out << YAML::Flow << YAML::BeginMap;
    kv(out, "name", c.name);
    num(out, "x_m", c.x_m), num(out, "y_m", c.y_m), num(out, "radius_m", c.radius_m);
    num(out, "height_m", c.height_m);
    colour(out, "colour", c.colour);
    kv(out, "anomalous", c.anomalous);
    out << YAML::EndMap;
  }
  out << YAML::EndSeq << YAML::Key << "boxes" << YAML::Value << YAML::BeginSeq;
  for (const auto& b : s.boxes) {
    out << YAML::Flow << YAML::BeginMap;
    kv(out, "name", b.name);
    num(out, "x_m", b.x_m), num(out, "y_m", b.y_m), num(out, "size_x_m", b.size_x_m);
    num(out, "size_y_m", b.size_y_m), num(out, "height_m", b.height_m),
        num(out, "yaw_deg", b.yaw_deg);
    colour(out, "colour", b.colour);
    kv(out, "anomalous", b.anomalous);
    out << YAML::EndMap;
  }
  out << YAML::EndSeq;
  colour(out, "floor_colour", s.floor_colour);
  out << YAML::Key << "light" << YAML::Value << YAML::Flow << YAML::BeginMap;
  num(out, "x_m", s.light.x_m), num(out, "y_m", s.light.y_m), num(out, "z_m", s.light.z_m);
  num(out, "ambient", s.light.ambient), num(out, "diffuse", s.light.diffuse);
  out << YAML::EndMap << YAML::Key << "start" << YAML::Value << YAML::Flow << YAML::BeginMap;
  num(out, "x_m", s.start.x_m), num(out, "y_m", s.start.y_m),
      num(out, "heading_deg", s.start.heading_deg);
  out << YAML::EndMap << YAML::EndMap;
}

// robot, sensors and the rest: emit_sections.cpp
}  // namespace

namespace detail {
void emit_robot(YAML::Emitter& out, const RobotSpec& r);
void emit_sensors(YAML::Emitter& out, const SensorsSpec& s);
void emit_rest(YAML::Emitter& out, const Config& c);
}  // namespace detail

std::string to_yaml(const Config& c) {
  YAML::Emitter out;
  out.SetIndent(2);
  out << YAML::BeginMap;
  out << YAML::Key << "experiment" << YAML::Value << YAML::BeginMap;
  kv(out, "name", c.experiment.name);
  numbers(out, "medians", c.experiment.medians);
  kv(out, "runs_per_median", c.experiment.runs_per_median);
  num(out, "duration_s", c.experiment.duration_s);
  kv(out, "seed", c.experiment.seed);
  kv(out, "output", c.experiment.output);
  out << YAML::EndMap;
  out << YAML::Key << "sweep" << YAML::Value << YAML::BeginMap;
  kv(out, "pairing", c.sweep.pairing == Pairing::paired ? "paired" : "independent");
  out << YAML::EndMap;
  out << YAML::Key << "scenario" << YAML::Value;
  emit_scenario(out, c.scenario);
  kv(out, "device", c.device == DeviceKind::p3dx ? "p3dx" : "sim");
  detail::emit_robot(out, c.robot);
  detail::emit_sensors(out, c.sensors);
  detail::emit_rest(out, c);
  out << YAML::EndMap;
  return std::string("# dcabot resolved configuration: every default filled in.\n") + out.c_str() +
         "\n";
}

}  // namespace dcabot::config
