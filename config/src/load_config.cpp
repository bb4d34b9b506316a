// The experiment file: every section read strictly into its typed spec.
#include <fmt/format.h>

#include <cmath>
#include <filesystem>

#include "dcabot/common/files.hpp"
#include "dcabot/config/load.hpp"
#include "readers.hpp"

#ifndef DCABOT_DATA_DIR
#error "DCABOT_DATA_DIR must name the folder that holds scenarios/"
#endif

namespace dcabot::config {
namespace {

namespace fs = std::filesystem;
using detail::MapReader;
using detail::non_negative;
using detail::positive;
using detail::within;

/// Relative paths given in a file resolve against its folder; defaults against the data dir.
std::string resolve(const std::string& value, const fs::path& base) {
  const fs::path p(value);
  return (p.is_absolute() ? p : fs::absolute(base / p)).lexically_normal().string();
}

void read_experiment(MapReader r, ExperimentSpec& e) {
  r.string("name", e.name);
  r.numbers("medians", e.medians, positive("a positive migration median"), 1);
  r.integer("runs_per_median", e.runs_per_median, 1, 100000, "a positive integer");
  r.number("duration_s", e.duration_s, within(1e-3, 1e7, "a duration of 0.001..1e7 s"));
  r.unsigned64("seed", e.seed);
  r.string("output", e.output);
  r.finish();
  for (double m : e.medians)
    if (m != std::floor(m) || m > 99999)
      r.fail_here(
          fmt::format("medians: {} is not a whole number up to 99999 (run folders are "
                      "named M030 etc.)",
                      m));
  for (std::size_t i = 0; i < e.medians.size(); ++i)
    for (std::size_t j = 0; j < i; ++j)
      if (e.medians[i] == e.medians[j])
        r.fail_here(fmt::format("medians: {} is listed twice", e.medians[i]));
}

void read_body(MapReader r, BodySpec& b) {
  r.number("length_m", b.length_m, positive());
  r.number("width_m", b.width_m, positive());
  r.number("front_m", b.front_m, positive());
  r.number("height_m", b.height_m, positive());
  r.number("radius_m", b.radius_m, positive());
  r.number("mass_kg", b.mass_kg, positive());
  r.number("wheel_base_m", b.wheel_base_m, positive());
  r.number("wheel_diameter_m", b.wheel_diameter_m, positive());
  r.number("ticks_per_rev", b.ticks_per_rev, positive());
  r.finish();
  if (b.front_m >= b.length_m) r.fail_here("front_m must be less than length_m");
}

void read_controller(MapReader r, ControllerSpec& c) {
  r.number("rate_hz", c.rate_hz, within(0.1, 1000, "a rate of 0.1..1000 Hz"));
  r.number("cruise_speed_mps", c.cruise_speed_mps, positive());
  r.number("v_max_mps", c.v_max_mps, positive());
  r.number("omega_max_dps", c.omega_max_dps, positive());
  r.number("stop_distance_m", c.stop_distance_m, non_negative());
  r.number("avoid_distance_m", c.avoid_distance_m, positive());
  r.number("wander_turn_dps", c.wander_turn_dps, non_negative());
  r.number("wander_change_s", c.wander_change_s, positive());
  r.boolean("teleop", c.teleop);
  r.finish();
}

void read_vision(MapReader r, VisionSpec& v, const fs::path& base) {
  if (r.has("training_image")) {
    r.string("training_image", v.training_image);
    v.training_image = resolve(v.training_image, base);
  } else {
    r.raw("training_image");
  }
  r.integer("hue_bins", v.hue_bins, 1, 180, "an integer 1..180");
  r.integer("saturation_bins", v.saturation_bins, 1, 256, "an integer 1..256");
  r.integer("threshold", v.threshold, 0, 255, "an integer 0..255");
  r.number("min_region_px", v.min_region_px, non_negative());
  r.number("pamp_scale", v.pamp_scale, non_negative());
  r.finish();
}

void read_signals(MapReader r, SignalSpec& s) {
  r.number("fov_half_deg", s.fov_half_deg, within(0.1, 180, "a half-angle of 0.1..180 degrees"));
  if (r.has("lut")) {
    s.lut.clear();
    const YAML::Node lut = r.raw("lut");
    if (!lut.IsSequence() || lut.size() < 2)
      r.fail(lut, "lut", "expected a list of at least two [distance_mm, strength] pairs");
    for (std::size_t i = 0; i < lut.size(); ++i) {
      std::vector<double> pair;
      r.numbers_of(lut[i], fmt::format("lut[{}]", i), pair,
                   non_negative("a [distance_mm, strength] number"), 2, 2);
      if (!s.lut.empty() && pair[0] <= s.lut.back().distance_mm)
        r.fail(lut[i], fmt::format("lut[{}]", i), "distances must increase strictly");
      s.lut.push_back({pair[0], pair[1]});
    }
  }
  r.integers("danger_sonars", s.danger_sonars, 0, 63);
  r.finish();
}

void read_antigen(MapReader r, AntigenSpec& a) {
  r.number("square_mm", a.square_mm, positive());
  r.number("segment_deg", a.segment_deg, within(1, 360, "an angle of 1..360 degrees"));
  r.finish();
  const double segments = 360.0 / a.segment_deg;
  if (std::abs(segments - std::round(segments)) > 1e-9)
    r.fail_here(fmt::format("segment_deg: {} does not divide 360", a.segment_deg));
}

void read_robot(MapReader r, RobotSpec& robot, const fs::path& base) {
  read_body(r.map("body"), robot.body);
  read_controller(r.map("controller"), robot.controller);
  read_vision(r.map("vision"), robot.vision, base);
  read_signals(r.map("signals"), robot.signals);
  read_antigen(r.map("antigen"), robot.antigen);
  r.finish();
}

}  // namespace

// Sensors, sim, dca, analysis and p3dx sections live in load_sections.cpp.
namespace detail {
void read_sensors(MapReader r, SensorsSpec& s);
void read_sim(MapReader r, SimSpec& s);
void read_dca(MapReader r, dca::Params& p);
void read_analysis(MapReader r, AnalysisSpec& a);
void read_p3dx(MapReader r, P3dxSpec& p);
void check_consistency(MapReader& root, const Config& c);
}  // namespace detail

Config parse_config(std::string_view yaml, const std::string& name, const fs::path& base_dir,
                    const std::vector<std::string>& overrides) {
  YAML::Node root = detail::parse_yaml(yaml, name);
  if (root.IsNull()) root = YAML::Node(YAML::NodeType::Map);
  auto source = std::make_shared<detail::Source>();
  source->file = name;
  source->overridden = detail::apply_overrides(root, overrides);
  MapReader r(root, source, "");
  Config c;
  read_experiment(r.map("experiment"), c.experiment);
  MapReader sweep = r.map("sweep");
  sweep.choice("pairing", c.sweep.pairing,
               {{"independent", Pairing::independent}, {"paired", Pairing::paired}});
  sweep.finish();
  const YAML::Node scenario = r.raw("scenario");
  if (scenario && scenario.IsMap()) {
    MapReader inline_scenario(scenario, source, "scenario");
    c.scenario = detail::read_scenario(inline_scenario);
    inline_scenario.finish();
    validate_scenario(c.scenario, name);
    c.scenario_file = "";
  } else {
    if (scenario) r.string("scenario", c.scenario_file);
    c.scenario_file = resolve(c.scenario_file, scenario ? base_dir : fs::path(DCABOT_DATA_DIR));
    if (!fs::is_regular_file(c.scenario_file))
      r.fail(scenario, "scenario", "scenario file not found: " + c.scenario_file);
    c.scenario = load_scenario(c.scenario_file);
  }
  r.choice("device", c.device, {{"sim", DeviceKind::sim}, {"p3dx", DeviceKind::p3dx}});
  if (!r.has("robot") || !r.map("robot").has("vision") ||
      !r.map("robot").map("vision").has("training_image"))
    c.robot.vision.training_image = resolve(c.robot.vision.training_image, DCABOT_DATA_DIR);
  read_robot(r.map("robot"), c.robot, base_dir);
  detail::read_sensors(r.map("sensors"), c.sensors);
  detail::read_sim(r.map("sim"), c.sim);
  detail::read_dca(r.map("dca"), c.dca);
  detail::read_analysis(r.map("analysis"), c.analysis);
  detail::read_p3dx(r.map("p3dx"), c.p3dx);
  r.finish();
  detail::check_consistency(r, c);
  return c;
}

Config load_config(const fs::path& file, const std::vector<std::string>& overrides) {
  if (!fs::is_regular_file(file)) throw InputError(file.string() + ": file not found");
  const fs::path base = fs::absolute(file).parent_path();
  Config c = parse_config(read_file(file), file.string(), base, overrides);
  c.source_file = fs::absolute(file).lexically_normal().string();
  return c;
}

}  // namespace dcabot::config
