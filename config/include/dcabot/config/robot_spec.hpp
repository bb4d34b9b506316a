#pragma once
// The robot as the controller describes it: body, controller, vision,
// signals and antigen, each with its schema (common/schema.hpp).
#include <cmath>
#include <string>
#include <vector>

#include "dcabot/common/files.hpp"
#include "dcabot/common/schema.hpp"
#include "dcabot/config/aria_wander_spec.hpp"
#include "dcabot/config/localisation_spec.hpp"
#include "dcabot/config/schedule_spec.hpp"

namespace dcabot::config {

using schema::Replay;

/// P3-DX body and drive geometry (figures from the P3-DX parameter files).
struct BodySpec {
  double length_m{0.511};
  double width_m{0.425};
  double front_m{0.210};   ///< body extent ahead of the wheel axle centre
  double height_m{0.237};  ///< top plate above the floor
  double radius_m{0.25};   ///< swept radius when turning in place
  double mass_kg{9.0};
  double wheel_base_m{0.357};  ///< effective distance between wheels
  double wheel_diameter_m{0.195};
  double ticks_per_rev{19150.0};  ///< 500-line encoder x 38.3:1 gearing
};

template <class Archive>
void visit(Archive& a, BodySpec& b) {
  a(b.length_m, "length_m", {.unit = "m", .range = {0.1, 2}, .help = "body length"});
  a(b.width_m, "width_m", {.unit = "m", .range = {0.1, 2}, .help = "body width"});
  a(b.front_m, "front_m", {.unit = "m", .range = {0.01, 2}, .help = "ahead of the axle centre"});
  a(b.height_m, "height_m", {.unit = "m", .range = {0.05, 2}, .help = "top plate height"});
  a(b.radius_m, "radius_m",
    {.unit = "m", .range = {0.05, 1.5}, .help = "swept radius when turning in place"});
  a(b.mass_kg, "mass_kg", {.unit = "kg", .range = {0.5, 500}, .help = "mass"});
  a(b.wheel_base_m, "wheel_base_m",
    {.unit = "m", .range = {0.05, 2}, .help = "effective distance between the wheels"});
  a(b.wheel_diameter_m, "wheel_diameter_m", {.unit = "m", .range = {0.01, 1}, .help = "wheel"});
  a(b.ticks_per_rev, "ticks_per_rev",
    {.range = {1, 1e6}, .help = "encoder ticks per wheel turn (500 lines x 38.3:1)"});
  a.check(b.front_m < b.length_m, "front_m", "must be less than length_m");
}

/// Subsumption controller: stop > avoid > wander (tele-operation optional on top).
struct ControllerSpec {
  double rate_hz{10.0};                    ///< control (and DCA) cycle rate
  double cruise_speed_mps{0.3};            ///< wander's forward speed
  double v_max_mps{0.3};                   ///< equation 2's full speed
  double omega_max_dps{45.0};              ///< equation 2's full turn rate; avoid's turn rate
  double stop_distance_m{0.12};            ///< obstacle this close (from the body): stop and turn
  double avoid_distance_m{0.45};           ///< obstacle this close (from the body): steer away
  double wander_turn_dps{15.0};            ///< magnitude of wander's random heading changes
  double wander_change_s{3.0};             ///< mean time between wander's turn changes
  bool teleop{false};                      ///< accept tele-operation commands on top
  Behaviour behaviour{Behaviour::dcabot};  ///< whose wander drives the robot
  AriaWanderSpec aria_wander{};            ///< behaviour aria_wander's parameters
};

/// A P3-DX's absolute limits (ARCOS): no configured speed may exceed them.
inline constexpr double kMaxSpeedMps = 2.2;
inline constexpr double kMaxTurnDps = 500;

template <class Archive>
void visit(Archive& a, ControllerSpec& c) {
  a(c.rate_hz, "rate_hz", {.unit = "Hz", .range = {1, 100}, .help = "control and DCA cycle rate"});
  a(c.cruise_speed_mps, "cruise_speed_mps",
    {.unit = "m/s", .range = {0.01, kMaxSpeedMps}, .help = "wander speed"});
  a(c.v_max_mps, "v_max_mps",
    {.unit = "m/s", .range = {0.01, kMaxSpeedMps}, .help = "equation 2's full speed"});
  a(c.omega_max_dps, "omega_max_dps",
    {.unit = "deg/s",
     .range = {1, kMaxTurnDps},
     .help = "equation 2's full turn rate (also the turn rate used to avoid)"});
  a(c.stop_distance_m, "stop_distance_m",
    {.unit = "m", .range = {0, 5}, .help = "obstacle this close to the body: stop and turn"});
  a(c.avoid_distance_m, "avoid_distance_m",
    {.unit = "m", .range = {0.01, 5}, .help = "obstacle this close: steer away"});
  a(c.wander_turn_dps, "wander_turn_dps",
    {.unit = "deg/s", .range = {0, kMaxTurnDps}, .help = "size of wander's random turns"});
  a(c.wander_change_s, "wander_change_s",
    {.unit = "s", .range = {0.01, 3600}, .help = "mean time between wander's turn changes"});
  a(c.teleop, "teleop", {.help = "accept tele-operation commands on top of the behaviours"});
  a.choice(c.behaviour, "behaviour", kBehaviours,
           {.since = 2,
            .help = "dcabot (stop > avoid > random wander, the default) or aria_wander (Aria's "
                    "wander example, steered through the firmware's heading control)"});
  a(c.aria_wander, "aria_wander",
    {.since = 2, .help = "behaviour aria_wander: its actions' parameters (Aria's names)"});
}

/// PAMP from the camera: HSV back-projection of one training image.
struct VisionSpec {
  std::string training_image{"scenarios/pink_training.png"};  ///< absolute once resolved
  int hue_bins{30};
  int saturation_bins{32};
  int threshold{40};           ///< back-projection cut-off, 0..255
  double min_region_px{12.0};  ///< smaller regions are noise
  double pamp_scale{0.02};     ///< PAMP = area_px * scale (from `dcabot calibrate`)
};

template <class Archive>
void visit(Archive& a, VisionSpec& v) {
  a.path(v.training_image, "training_image",
         {.help = "the single training image of the pink object"});
  a(v.hue_bins, "hue_bins", {.range = {1, 180}, .help = "H bins of the H-S histogram"});
  a(v.saturation_bins, "saturation_bins", {.range = {1, 256}, .help = "S bins"});
  a(v.threshold, "threshold", {.range = {0, 255}, .help = "back-projection cut-off"});
  a(v.min_region_px, "min_region_px",
    {.unit = "px", .range = {0, 1e6}, .help = "smaller regions are noise"});
  a(v.pamp_scale, "pamp_scale",
    {.range = {0, 100},
     .replay = Replay::stream,
     .help = "PAMP = area_px x scale, clipped to 0..100 (`dcabot calibrate`)"});
}

struct LutPoint {
  double distance_mm{0};
  double strength{0};
};

template <class Archive>
void visit(Archive& a, LutPoint& p) {
  a(p.distance_mm, "distance_mm",
    {.unit = "mm", .range = {0, 1e5}, .required = true, .help = "distance from the body"});
  a(p.strength, "strength",
    {.range = {0, 100}, .required = true, .help = "signal strength at that distance"});
}

/// Table 1 of the paper, shared by the safe (laser) and danger (sonar) signals.
struct SignalSpec {
  double fov_half_deg{22.0};  ///< field -fov..+fov ahead of the robot
  std::vector<LutPoint> lut{{0, 100}, {300, 90}, {600, 50}, {900, 20}, {1200, 0}};
  std::vector<int> danger_sonars{3, 4};  ///< transducers facing into the field
  std::vector<ScheduleRule> schedule;    ///< sensitivity by place and time (schedule_spec.hpp)
};

template <class Archive>
void visit(Archive& a, SignalSpec& s) {
  a(s.fov_half_deg, "fov_half_deg",
    {.unit = "deg", .range = {0.1, 180}, .help = "the safe and danger field, -fov..+fov"});
  a(s.lut, "lut",
    {.size = {2, 64},
     .flow = true,
     .tuple = true,
     .help = "Table 1: [distance_mm, strength], linear between points, 0 beyond"});
  a(s.danger_sonars, "danger_sonars",
    {.range = {0, 31}, .size = {0, 32}, .help = "the sonar transducers facing the field"});
  a(s.schedule, "schedule",
    {.size = {0, 100},
     .since = 2,
     .help = "rules scaling safe, danger and PAMP in a zone and a time window"});
  for (std::size_t i = 1; i < s.lut.size(); ++i)
    if (s.lut[i].distance_mm <= s.lut[i - 1].distance_mm)
      a.check(false, "lut[" + std::to_string(i) + "]", "distances must increase strictly");
}

struct AntigenSpec {
  double square_mm{300.0};   ///< grid square side
  double segment_deg{30.0};  ///< heading segment width (360 / segment_deg segments)
};

template <class Archive>
void visit(Archive& a, AntigenSpec& g) {
  a(g.square_mm, "square_mm", {.unit = "mm", .range = {10, 10000}, .help = "grid square side"});
  a(g.segment_deg, "segment_deg",
    {.unit = "deg", .range = {1, 360}, .help = "heading segment width"});
  const double segments = 360.0 / g.segment_deg;
  a.check(std::abs(segments - std::round(segments)) <= 1e-9, "segment_deg",
          format_double(g.segment_deg) + " does not divide 360");
}

/// Where the PAMP comes from: the camera's pink area (the paper's), or the
/// prediction error of a model of the unchanged scenario (`dcabot train --normal`).
enum class PampSource { vision, normal_model };

inline constexpr schema::Choice<PampSource> kPampSources[] = {
    {"vision", PampSource::vision}, {"normal_model", PampSource::normal_model}};

/// robot.pamp: PAMP = error x error_scale, clipped to 0..100, where error is
/// the root mean square difference between what the sensors read and what
/// the model of normal predicts at the believed pose (classify/normal_model.hpp).
struct PampSpec {
  PampSource source{PampSource::vision};
  std::string model;          ///< `dcabot train --normal`'s output; absolute once resolved
  double error_scale{250.0};  ///< PAMP per unit of RMS error (readings are 0..1)
};

template <class Archive>
void visit(Archive& a, PampSpec& p) {
  a.choice(p.source, "source", kPampSources,
           {.help = "vision (pink area x robot.vision.pamp_scale) or normal_model (the "
                    "prediction error of a model of the unchanged scenario)"});
  a.path(p.model, "model",
         {.size = {0, 4096},
          .help = "source normal_model: the model (dcabot train --normal), relative to this file"});
  a(p.error_scale, "error_scale",
    {.range = {0, 100000},
     .help = "source normal_model: PAMP = RMS prediction error (0..1) x scale, clipped to 0..100"});
  a.check(p.source != PampSource::normal_model || !p.model.empty(), "model",
          "source normal_model needs a model (dcabot train --normal ... --out normal.yml)");
}

struct RobotSpec {
  BodySpec body{};
  ControllerSpec controller{};
  VisionSpec vision{};
  SignalSpec signals{};
  AntigenSpec antigen{};
  LocalisationSpec localisation{};
  PampSpec pamp{};
};

template <class Archive>
void visit(Archive& a, RobotSpec& r) {
  a(r.body, "body", {.help = "P3-DX body"});
  a(r.controller, "controller", {.help = "stop > avoid > wander"});
  a(r.vision, "vision", {.replay = Replay::sensors, .help = "PAMP from the camera"});
  a(r.signals, "signals", {.replay = Replay::sensors, .help = "safe and danger signals"});
  a(r.antigen, "antigen", {.replay = Replay::stream, .help = "the antigen grid"});
  // It never steers, so a replay of the raw sensors may localise again.
  a(r.localisation, "localisation",
    {.replay = Replay::sensors, .since = 2, .help = "where the robot believes it is"});
  // Sensors-level: the normal model reads laser ranges, which only sensors.bin holds.
  a(r.pamp, "pamp", {.replay = Replay::sensors, .since = 2, .help = "where the PAMP comes from"});
}

}  // namespace dcabot::config
