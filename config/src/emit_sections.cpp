// Emission of the robot, sensor, sim, DCA, analysis and p3dx sections.
#include <yaml-cpp/yaml.h>

#include "dcabot/common/files.hpp"
#include "dcabot/config/spec.hpp"
#include "emit.hpp"

namespace dcabot::config::detail {

void emit_robot(YAML::Emitter& out, const RobotSpec& r) {
  begin(out, "robot");
  const BodySpec& b = r.body;
  begin(out, "body");
  num(out, "length_m", b.length_m), num(out, "width_m", b.width_m), num(out, "front_m", b.front_m);
  num(out, "height_m", b.height_m), num(out, "radius_m", b.radius_m),
      num(out, "mass_kg", b.mass_kg);
  num(out, "wheel_base_m", b.wheel_base_m), num(out, "wheel_diameter_m", b.wheel_diameter_m);
  num(out, "ticks_per_rev", b.ticks_per_rev);
  out << YAML::EndMap;
  const ControllerSpec& c = r.controller;
  begin(out, "controller");
  num(out, "rate_hz", c.rate_hz), num(out, "cruise_speed_mps", c.cruise_speed_mps);
  num(out, "v_max_mps", c.v_max_mps), num(out, "omega_max_dps", c.omega_max_dps);
  num(out, "stop_distance_m", c.stop_distance_m), num(out, "avoid_distance_m", c.avoid_distance_m);
  num(out, "wander_turn_dps", c.wander_turn_dps), num(out, "wander_change_s", c.wander_change_s);
  kv(out, "teleop", c.teleop);
  out << YAML::EndMap;
  const VisionSpec& v = r.vision;
  begin(out, "vision");
  kv(out, "training_image", v.training_image), kv(out, "hue_bins", v.hue_bins);
  kv(out, "saturation_bins", v.saturation_bins), kv(out, "threshold", v.threshold);
  num(out, "min_region_px", v.min_region_px), num(out, "pamp_scale", v.pamp_scale);
  out << YAML::EndMap;
  begin(out, "signals");
  num(out, "fov_half_deg", r.signals.fov_half_deg);
  out << YAML::Key << "lut" << YAML::Value << YAML::Flow << YAML::BeginSeq;
  for (const auto& p : r.signals.lut)
    out << YAML::Flow << YAML::BeginSeq << format_double(p.distance_mm) << format_double(p.strength)
        << YAML::EndSeq;
  out << YAML::EndSeq;
  out << YAML::Key << "danger_sonars" << YAML::Value << YAML::Flow << r.signals.danger_sonars;
  out << YAML::EndMap;
  begin(out, "antigen");
  num(out, "square_mm", r.antigen.square_mm), num(out, "segment_deg", r.antigen.segment_deg);
  out << YAML::EndMap << YAML::EndMap;
}

void emit_sensors(YAML::Emitter& out, const SensorsSpec& s) {
  begin(out, "sensors");
  kv(out, "noise", s.noise);
  begin(out, "laser");
  const LaserSpec& l = s.laser;
  num(out, "rate_hz", l.rate_hz), kv(out, "beams", l.beams), num(out, "fov_deg", l.fov_deg);
  num(out, "range_max_m", l.range_max_m), num(out, "height_m", l.height_m);
  num(out, "mount_x_m", l.mount_x_m), num(out, "noise_sigma_m", l.noise_sigma_m);
  out << YAML::EndMap;
  const SonarSpec& so = s.sonar;
  begin(out, "sonar");
  num(out, "height_m", so.height_m), num(out, "cone_deg", so.cone_deg);
  kv(out, "cone_rings", so.cone_rings), kv(out, "rays_per_ring", so.rays_per_ring);
  num(out, "range_min_m", so.range_min_m), num(out, "range_max_m", so.range_max_m);
  num(out, "fire_period_s", so.fire_period_s), num(out, "noise_sigma_m", so.noise_sigma_m);
  out << YAML::Key << "transducers" << YAML::Value << YAML::BeginSeq;
  for (const auto& t : so.transducers) {
    out << YAML::Flow << YAML::BeginMap;
    num(out, "x_m", t.x_m), num(out, "y_m", t.y_m), num(out, "heading_deg", t.heading_deg);
    out << YAML::EndMap;
  }
  out << YAML::EndSeq << YAML::EndMap;
  const CameraSpec& c = s.camera;
  begin(out, "camera");
  kv(out, "width_px", c.width_px), kv(out, "height_px", c.height_px),
      num(out, "hfov_deg", c.hfov_deg);
  num(out, "rate_hz", c.rate_hz), num(out, "mount_x_m", c.mount_x_m),
      num(out, "mount_z_m", c.mount_z_m);
  num(out, "tilt_deg", c.tilt_deg);
  out << YAML::EndMap;
  begin(out, "encoders");
  num(out, "scale_error_sigma", s.encoders.scale_error_sigma),
      num(out, "slip_sigma", s.encoders.slip_sigma);
  out << YAML::EndMap << YAML::EndMap;
}

void emit_rest(YAML::Emitter& out, const Config& c) {
  begin(out, "sim");
  num(out, "physics_rate_hz", c.sim.physics_rate_hz),
      kv(out, "render_threads", c.sim.render_threads);
  out << YAML::EndMap;
  const dca::Params& d = c.dca;
  begin(out, "dca");
  kv(out, "variant", d.variant == dca::Variant::deterministic ? "deterministic" : "classic");
  kv(out, "cells", d.cells);
  begin(out, "weights");
  numbers(out, "csm", d.weights.csm), numbers(out, "semi", d.weights.semi);
  numbers(out, "mature", d.weights.mature);
  out << YAML::EndMap;
  begin(out, "ddca");
  num(out, "safe_weight", d.ddca.safe_weight);
  out << YAML::EndMap;
  begin(out, "migration");
  num(out, "median", d.migration_median), num(out, "spread", d.migration_spread);
  out << YAML::EndMap;
  numbers(out, "thresholds", d.thresholds);
  kv(out, "assignment", d.assignment == dca::Assignment::round_robin ? "round_robin" : "random");
  kv(out, "flush_at_end", d.flush_at_end);
  out << YAML::EndMap;
  const AnalysisSpec& a = c.analysis;
  begin(out, "analysis");
  num(out, "mcav_threshold", a.mcav_threshold), num(out, "report_period_s", a.report_period_s);
  num(out, "truth_fov_half_deg", a.truth_fov_half_deg),
      num(out, "truth_range_mm", a.truth_range_mm);
  num(out, "truth_grid_mm", a.truth_grid_mm),
      num(out, "truth_heading_step_deg", a.truth_heading_step_deg);
  out << YAML::EndMap;
  const P3dxSpec& p = c.p3dx;
  begin(out, "p3dx");
  kv(out, "port", p.port), kv(out, "baud", p.baud), kv(out, "max_baud", p.max_baud);
  kv(out, "laser_port", p.laser_port), kv(out, "laser_baud", p.laser_baud),
      kv(out, "camera", p.camera);
  kv(out, "model", p.model), num(out, "sensor_timeout_s", p.sensor_timeout_s);
  out << YAML::EndMap;
}

}  // namespace dcabot::config::detail
