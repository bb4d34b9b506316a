#pragma once
// The whole experiment's description as typed structs, each with its schema:
// a visit() beside it lists every key once with its unit, physical range,
// help line and replay level (common/schema.hpp). The robot's sections are in
// robot_spec.hpp, the sensors' and the simulation's in sensors_spec.hpp. The YAML reader and
// emitter, --set, the replay hash and the README's reference table
// (`dcabot config --reference`) are all built from these. Built once, never
// mutated by a run (runs keep their own state).
#include <array>
#include <cmath>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "dcabot/common/schema.hpp"
#include "dcabot/config/classifier_spec.hpp"
#include "dcabot/config/patrol_spec.hpp"
#include "dcabot/config/robot_spec.hpp"
#include "dcabot/config/scenario.hpp"
#include "dcabot/config/sensors_spec.hpp"
#include "dcabot/config/study.hpp"
#include "dcabot/dca/params.hpp"

namespace dcabot::config {

using schema::Replay;

struct ExperimentSpec {
  std::string name{"oates2007"};
  std::vector<int> medians{15, 30, 60, 120, 240};  ///< migration medians swept (CSM units)
  int runs_per_median{3};
  double duration_s{600.0};                 ///< simulated (or wall) seconds per run
  std::uint64_t seed{2007};                 ///< base of every derived seed
  std::string output{"results/oates2007"};  ///< sweep folder, relative to cwd
};

/// Longest run: 24 h of simulated time.
inline constexpr double kMaxDurationS = 86400;

template <class Archive>
void visit(Archive& a, ExperimentSpec& e) {
  a(e.name, "name", {.size = {1, 200}, .help = "label"});
  a(e.medians, "medians",
    {.range = {1, 99999},
     .size = {1, 100},
     .replay = Replay::sweep,
     .help = "migration threshold medians swept (run folders M015 ...)"});
  a(e.runs_per_median, "runs_per_median",
    {.range = {1, 1000}, .replay = Replay::sweep, .help = "runs per median"});
  a(e.duration_s, "duration_s",
    {.unit = "s",
     .range = {0.01, kMaxDurationS},
     .help = "per run (simulated; wall clock on a real robot)"});
  a(e.seed, "seed", {.help = "base of every derived seed"});
  a(e.output, "output",
    {.replay = Replay::sweep, .help = "sweep folder, relative to the working directory"});
  for (std::size_t i = 0; i < e.medians.size(); ++i)
    for (std::size_t j = 0; j < i; ++j)
      if (e.medians[i] == e.medians[j])
        a.check(false, "medians[" + std::to_string(i) + "]",
                std::to_string(e.medians[i]) + " is listed twice");
}

/// automatic: the study planner (experiment/plan.hpp): common random numbers,
/// one simulation per run index for cells that share a world; paired: the
/// same seeds and sharing (the name of the first version); independent: every
/// cell its own world.
enum class Pairing { independent, paired, automatic };

struct SweepSpec {
  Pairing pairing{Pairing::automatic};
};

inline constexpr schema::Choice<Pairing> kPairings[] = {{"independent", Pairing::independent},
                                                        {"paired", Pairing::paired},
                                                        {"auto", Pairing::automatic}};

template <class Archive>
void visit(Archive& a, SweepSpec& s) {
  a.choice(s.pairing, "pairing", kPairings,
           {.help = "auto: run r of every cell shares its seeds, cells differing only in keys "
                    "a stream replay varies share one simulation; paired: the same; "
                    "independent: each cell and run its own world"});
}

enum class DeviceKind { sim, p3dx };

inline constexpr schema::Choice<DeviceKind> kDevices[] = {{"sim", DeviceKind::sim},
                                                          {"p3dx", DeviceKind::p3dx}};

/// cumulative: MCAV over every presentation up to each report time (the
/// paper's measure); segment: over each analysis.segment_s of the run alone.
enum class Window { cumulative, segment };

inline constexpr schema::Choice<Window> kWindows[] = {{"cumulative", Window::cumulative},
                                                      {"segment", Window::segment}};

struct AnalysisSpec {
  double mcav_threshold{0.6};   ///< MCAV above this: anomalous
  double report_period_s{1.0};  ///< MCAV snapshots and FP/FN samples
  double truth_fov_half_deg{22.0};
  double truth_range_mm{1200.0};
  double truth_grid_mm{30.0};  ///< sampling step of positions in a square
  double truth_heading_step_deg{3.0};
  Window window{Window::cumulative};
  double segment_s{60.0};      ///< window segment: its length, and the report period
  double truth_epoch_s{10.0};  ///< an epoch of the truth while an object moves
};

template <class Archive>
void visit(Archive& a, AnalysisSpec& s) {
  a(s.mcav_threshold, "mcav_threshold",
    {.range = {0, 1}, .help = "MCAV above it: anomalous (the threshold itself is normal)"});
  a(s.report_period_s, "report_period_s",
    {.unit = "s", .range = {0.01, 3600}, .help = "MCAV reports and FP/FN samples"});
  a(s.truth_fov_half_deg, "truth_fov_half_deg",
    {.unit = "deg", .range = {0.1, 180}, .help = "the theoretical model's field"});
  a(s.truth_range_mm, "truth_range_mm",
    {.unit = "mm", .range = {10, 1e5}, .help = "the theoretical model's range"});
  a(s.truth_grid_mm, "truth_grid_mm",
    {.unit = "mm", .range = {10, 10000}, .help = "its sampling of positions in a square"});
  // Finer than the model's 0.5 deg ray step adds work and nothing else.
  a(s.truth_heading_step_deg, "truth_heading_step_deg",
    {.unit = "deg", .range = {0.5, 30}, .help = "its sampling of headings"});
  a.choice(s.window, "window", kWindows,
           {.since = 2,
            .help = "cumulative: MCAV over the run so far (the paper's); segment: per segment_s"});
  a(s.segment_s, "segment_s",
    {.unit = "s",
     .range = {0.01, 86400},
     .since = 2,
     .help = "window segment: each segment's length (its FP/FN rows come at their ends)"});
  a(s.truth_epoch_s, "truth_epoch_s",
    {.unit = "s",
     .range = {0.1, 3600},
     .since = 2,
     .help = "the theoretical model's epochs while a scenario object moves"});
}

/// The real robot (device: p3dx). Ports are device paths or tcp://host:port.
struct P3dxSpec {
  std::string port{"/dev/ttyS0"};
  int baud{9600};
  int max_baud{38400};
  std::string laser_port{"/dev/ttyS1"};  ///< "" or "arcos": take the laser over the ARCOS link
  int laser_baud{38400};
  std::string camera{"/dev/video0"};  ///< any OpenCV VideoCapture source
  std::string model{"auto"};  ///< "auto": from the robot's SYNC2 subclass; or a Pioneer model name
  double sensor_timeout_s{2.0};  ///< a configured sensor silent this long fails the run
};

inline constexpr int kBauds[] = {9600, 19200, 38400, 57600, 115200};

template <class Archive>
void visit(Archive& a, P3dxSpec& p) {
  a(p.port, "port", {.help = "the robot's serial port or tcp://host:port"});
  a.one_of(p.baud, "baud", kBauds, {.help = "first baud rate tried"});
  a.one_of(p.max_baud, "max_baud", kBauds, {.help = "highest baud rate negotiated"});
  a(p.laser_port, "laser_port",
    {.size = {0, 4096}, .help = "the LMS200; \"\" or arcos takes it over the ARCOS link"});
  a.one_of(p.laser_baud, "laser_baud", kBauds, {.help = "the LMS200's baud rate"});
  a(p.camera, "camera", {.size = {0, 4096}, .help = "any OpenCV VideoCapture source; \"\": none"});
  // The names are the p3dx device's model table's (p3dx/robot_model.hpp); it checks them.
  a(p.model, "model",
    {.size = {1, 64},
     .since = 2,
     .help = "auto (the robot's SYNC2 subclass) or a Pioneer model: p3dx, p3dx-sh, p3at, "
             "p3at-sh, p2dx, p2de, p2at, peoplebot-sh, amigo, amigo-sh, powerbot"});
  a(p.sensor_timeout_s, "sensor_timeout_s",
    {.unit = "s",
     .range = {0.1, 60},
     .since = 2,
     .help = "a sensor silent this long fails the run"});
}

/// One entry of `robots:` (patrol_spec.hpp), resolved: its sections are the
/// file's with the entry's overrides applied (robot_config puts them in a Config).
struct FleetRobot {
  std::string name;
  Pose2 start{};
  DeviceKind device{DeviceKind::sim};
  RobotSpec robot{};
  SensorsSpec sensors{};
  P3dxSpec p3dx{};
  std::string yaml;  ///< the entry as written, one flow line (config.yaml's robots list)
};

struct KeyLocations;  // dcabot/config/locations.hpp

struct Config {
  std::string source_file;  ///< absolute path it was read from (not saved)
  ExperimentSpec experiment{};
  SweepSpec sweep{};
  std::string scenario_file{"scenarios/oates2007.yaml"};  ///< absolute once resolved
  ScenarioSpec scenario{};                                ///< loaded from scenario_file
  DeviceKind device{DeviceKind::sim};
  RobotSpec robot{};
  SensorsSpec sensors{};
  SimSpec sim{};
  dca::Params dca{};
  AnalysisSpec analysis{};
  ClassifierSpec classifier{};
  P3dxSpec p3dx{};
  PatrolSpec patrol{};
  /// The `robots:` list (outside the schema, read by config/src/fleet_read.cpp);
  /// empty: one robot, the file's. A run's robots are fleet_robots(config).
  std::vector<FleetRobot> robots;
  /// The design of a sweep (config/study.hpp); outside the schema, absent in a run's config.
  std::optional<StudySpec> study;
  /// Where each key was written (file:line:column), for errors found after
  /// loading (config/locations.hpp); null for a Config built in code.
  std::shared_ptr<const KeyLocations> locations;
};

/// Physics steps per control cycle when the physics rate is a whole multiple
/// of the control rate (within 1e-6 of one), else nothing. The one tolerance.
inline std::optional<int> physics_steps_per_cycle(double physics_rate_hz, double control_rate_hz) {
  const double steps = physics_rate_hz / control_rate_hz;
  if (!(steps >= 1) || std::abs(steps - std::round(steps)) > 1e-6) return std::nullopt;
  return static_cast<int>(std::round(steps));
}

/// The first broken rule between sections (config/src/config_rules.cpp).
std::optional<schema::Problem> config_problem(const Config& c);

/// Why the theoretical model of this arena, grid and analysis would be too
/// big to build (at most 1e6 sampled positions and 2e6 antigen types, square
/// indices within +-999), or nothing. Checked by the loader and by
/// analysis::compute_theory itself, so no caller skips it.
std::optional<schema::Problem> theory_problem(const ScenarioSpec& scenario,
                                              const AntigenSpec& antigen,
                                              const AnalysisSpec& analysis);

template <class Archive>
void visit(Archive& a, Config& c) {
  a(c.experiment, "experiment", {.help = "what is run"});
  a(c.sweep, "sweep", {.replay = Replay::sweep, .help = "how runs share worlds"});
  a.file_or_section(c.scenario, c.scenario_file, "scenario",
                    {.help = "a scenario file (relative to this file), or one written inline"});
  a.choice(c.device, "device", kDevices, {.help = "sim, or p3dx (the real robot)"});
  a(c.robot, "robot", {.help = "the controller's description of the robot"});
  a(c.sensors, "sensors", {.help = "simulated sensors"});
  a(c.sim, "sim", {.help = "the simulation"});
  a(c.dca, "dca", {.replay = Replay::stream, .help = "the Dendritic Cell Algorithm"});
  a(c.analysis, "analysis", {.replay = Replay::stream, .help = "scoring"});
  a(c.classifier, "classifier",
    {.replay = Replay::stream,
     .since = 2,
     .help = "the classifier of the antigen: the DCA or another kind"});
  a(c.p3dx, "p3dx", {.help = "the real robot (device: p3dx)"});
  a(c.patrol, "patrol",
    {.since = 2, .help = "several robots (the robots: list): sharing, radio and route"});
  a.check(physics_steps_per_cycle(c.sim.physics_rate_hz, c.robot.controller.rate_hz).has_value(),
          "sim.physics_rate_hz",
          format_double(c.sim.physics_rate_hz) + " Hz must be a whole multiple of " +
              "robot.controller.rate_hz (" + format_double(c.robot.controller.rate_hz) + " Hz)");
  a.check_with([&] { return config_problem(c); });
}

}  // namespace dcabot::config
