// Every rejection path: the message names file, line, column, key and reason.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "dcabot/config/load.hpp"

namespace dcabot::config {
namespace {

const std::filesystem::path kRoot = DCABOT_SOURCE_DIR;

std::string rejection(const std::string& yaml, const std::vector<std::string>& overrides = {}) {
  try {
    parse_config(yaml, "experiments.yaml", kRoot, overrides);
  } catch (const InputError& e) {
    return e.what();
  }
  return "accepted";
}

using ::testing::HasSubstr;
using ::testing::StartsWith;

TEST(ConfigReject, NegativeCellsNamesLineColumnAndKey) {
  EXPECT_EQ(rejection("experiment:\n  seed: 1\ndca:\n  cells: -3\n"),
            "experiments.yaml:4:10: dca.cells: expected an integer in 1..100000, got -3");
}

TEST(ConfigReject, UnknownKeySuggestsTheNearOne) {
  EXPECT_EQ(rejection("dca:\n  cels: 100\n"),
            "experiments.yaml:2:3: dca.cels: unknown key (did you mean 'cells'?)");
  EXPECT_EQ(rejection("colour: red\n"), "experiments.yaml:1:1: colour: unknown key");
}

TEST(ConfigReject, WrongTypes) {
  EXPECT_THAT(rejection("experiment: {duration_s: ten}"),
              HasSubstr("experiment.duration_s: expected a number in 0.01..86400 s, got ten"));
  EXPECT_THAT(rejection("experiment: {medians: 30}"),
              HasSubstr("experiment.medians: expected a list of 1..100 integers in 1..99999, "
                        "got 30"));
  EXPECT_THAT(rejection("experiment: {medians: [15, x]}"),
              HasSubstr("experiment.medians[1]: expected an integer in 1..99999, got x"));
  EXPECT_THAT(rejection("sensors: {noise: maybe}"),
              HasSubstr("sensors.noise: expected true or false, got maybe"));
  EXPECT_THAT(rejection("dca: [1, 2]"), HasSubstr("dca: expected a mapping of keys, got a list"));
  EXPECT_THAT(rejection("dca: {cells: 2.5}"),
              HasSubstr("dca.cells: expected an integer in 1..100000, got 2.5"));
  EXPECT_THAT(rejection("experiment: {seed: -1}"),
              HasSubstr("experiment.seed: expected a non-negative integer, got -1"));
  EXPECT_THAT(rejection("robot: {vision: {training_image: [a]}}"),
              HasSubstr("robot.vision.training_image: expected a non-empty text of at most 4096 "
                        "bytes, got a list"));
}

TEST(ConfigReject, NullAndEmptyValuesAreErrorsNotDefaults) {
  EXPECT_EQ(rejection("dca:\n  cells: ~\n"),
            "experiments.yaml:2:10: dca.cells: expected an integer in 1..100000, got nothing");
  EXPECT_THAT(rejection("dca:\n  cells:\n"),
              HasSubstr("dca.cells: expected an integer in 1..100000, got nothing"));
  EXPECT_THAT(rejection("robot:\n"), HasSubstr("robot: expected a mapping of keys, got nothing"));
  EXPECT_THAT(
      rejection("experiment: {name: ''}"),
      HasSubstr(
          "experiment.name: expected a non-empty text of at most 200 bytes, got an empty string"));
  EXPECT_THAT(rejection("dca: {migration: null}"),
              HasSubstr("dca.migration: expected a mapping of keys, got nothing"));
  EXPECT_EQ(rejection("", {"dca.cells="}),
            "--set: dca.cells: expected an integer in 1..100000, got nothing");
  EXPECT_EQ(rejection("p3dx: {laser_port: ''}"), "accepted");  // "" is a value: take it over ARCOS
}

TEST(ConfigReject, PhysicalRanges) {
  EXPECT_THAT(rejection("robot: {body: {wheel_diameter_m: 1e308}}"),
              HasSubstr("robot.body.wheel_diameter_m: expected a number in 0.01..1 m, got 1e308"));
  EXPECT_THAT(rejection("robot: {controller: {cruise_speed_mps: 3}}"),
              HasSubstr("expected a number in 0.01..2.2 m/s, got 3"));
  EXPECT_THAT(rejection("robot: {controller: {omega_max_dps: 1e308}}"),
              HasSubstr("expected a number in 1..500 deg/s"));
  EXPECT_THAT(rejection("robot: {body: {mass_kg: .inf}}"),
              HasSubstr("robot.body.mass_kg: expected a number in 0.5..500 kg, got .inf"));
  EXPECT_THAT(rejection("robot: {body: {wheel_base_m: 1e-300}}"),
              HasSubstr("robot.body.wheel_base_m: expected a number in 0.05..2 m"));
  EXPECT_THAT(rejection("experiment: {duration_s: 1e7}"), HasSubstr("0.01..86400 s, got 1e7"));
  EXPECT_THAT(rejection("analysis: {truth_grid_mm: 0.0001}"), HasSubstr("10..10000 mm"));
  EXPECT_THAT(rejection("robot: {antigen: {square_mm: 1}}"), HasSubstr("10..10000 mm"));
  EXPECT_THAT(rejection("analysis: {report_period_s: 1e-9}"), HasSubstr("0.01..3600 s"));
  EXPECT_THAT(rejection("dca: {thresholds: [.nan]}"),
              HasSubstr("dca.thresholds[0]: expected a number in 0..1e9 (0 excluded), got .nan"));
}

TEST(ConfigReject, OutOfRangeAndChoices) {
  EXPECT_THAT(rejection("analysis: {mcav_threshold: 1.5}"),
              HasSubstr("analysis.mcav_threshold: expected a number in 0..1, got 1.5"));
  EXPECT_THAT(rejection("dca: {migration: {spread: 1}}"),
              HasSubstr("dca.migration.spread: expected a number in 0..1 (1 excluded), got 1"));
  EXPECT_THAT(rejection("device: robot"),
              HasSubstr("device: expected one of sim, p3dx, got robot"));
  EXPECT_THAT(rejection("dca: {assignment: fair}"),
              HasSubstr("expected one of random, round_robin, got fair"));
  EXPECT_THAT(rejection("p3dx: {baud: 12345}"),
              HasSubstr("p3dx.baud: expected one of 9600, 19200, 38400, 57600, 115200, got 12345"));
  // The p3dx device checks the name against its model table; the loader only wants one.
  EXPECT_THAT(
      rejection("p3dx: {model: ''}"),
      HasSubstr(
          "p3dx.model: expected a non-empty text of at most 64 bytes, got an empty string"));
  EXPECT_THAT(rejection("p3dx: {sensor_timeout_s: 0}"),
              HasSubstr("p3dx.sensor_timeout_s: expected a number in 0.1..60 s, got 0"));
}

TEST(ConfigReject, MediansAreLocatedInTheFileEvenWithAnOverride) {
  // --duration adds an override under experiment; the medians are still the file's.
  EXPECT_EQ(rejection("experiment:\n  medians: [15, 30.5]\n", {"experiment.duration_s=5"}),
            "experiments.yaml:2:17: experiment.medians[1]: expected an integer in 1..99999, "
            "got 30.5");
  EXPECT_EQ(rejection("experiment:\n  medians: [30, 60, 30]\n", {"experiment.duration_s=5"}),
            "experiments.yaml:2:21: experiment.medians[2]: 30 is listed twice");
  EXPECT_EQ(rejection("", {"experiment.medians=[30, 30]"}),
            "--set: experiment.medians[1]: 30 is listed twice");
}

TEST(ConfigReject, CrossFieldRulesAreLocatedAtTheirKey) {
  EXPECT_EQ(rejection("dca: {cells: 3, thresholds: [1, 2]}"),
            "experiments.yaml:1:29: dca.thresholds: expected one threshold per cell (3), got 2");
  EXPECT_EQ(rejection("robot: {antigen: {segment_deg: 25}}"),
            "experiments.yaml:1:32: robot.antigen.segment_deg: 25 does not divide 360");
  EXPECT_EQ(rejection("robot:\n  controller: {rate_hz: 10}\nsim:\n  physics_rate_hz: 95\n"),
            "experiments.yaml:4:20: sim.physics_rate_hz: 95 Hz must be a whole multiple of "
            "robot.controller.rate_hz (10 Hz)");
  EXPECT_THAT(rejection("robot: {signals: {lut: [[0, 100], [0, 50]]}}"),
              HasSubstr("robot.signals.lut[1]: distances must increase strictly"));
  EXPECT_EQ(rejection("robot:\n  signals: {danger_sonars: [3, 16]}\n"),
            "experiments.yaml:2:32: robot.signals.danger_sonars[1]: transducer 16 does not exist "
            "(16 transducers)");
  EXPECT_THAT(rejection("dca: {weights: {csm: [0, 0, 0]}}"),
              HasSubstr("dca.weights.csm: a weight row must not be all zero"));
  EXPECT_THAT(rejection("robot: {body: {front_m: 0.6}}"),
              HasSubstr("robot.body.front_m: must be less than length_m"));
  EXPECT_THAT(rejection("sensors: {sonar: {range_min_m: 0.5, range_max_m: 0.4}}"),
              HasSubstr("sensors.sonar.range_min_m: must be less than range_max_m"));
  EXPECT_THAT(rejection("analysis: {report_period_s: 0.05}"),
              HasSubstr("analysis.report_period_s: 0.05 s is shorter than one control cycle"));
}

TEST(ConfigReject, WorkIsBoundedByTheArena) {
  const std::string big_pen =
      "scenario:\n  name: big\n  pen: {width_m: 100, depth_m: 100}\n"
      "  start: {x_m: 50, y_m: 50}\n";
  EXPECT_THAT(rejection(big_pen),
              HasSubstr("analysis.truth_grid_mm: the theoretical model would sample"));
  EXPECT_THAT(rejection(big_pen + "analysis: {truth_grid_mm: 300}\n"
                                  "robot: {antigen: {square_mm: 10}}\n"),
              HasSubstr("robot.antigen.square_mm: 10 mm squares number the arena up to 10000"));
  EXPECT_EQ(rejection(big_pen + "analysis: {truth_grid_mm: 300}\n"), "accepted");
}

TEST(ConfigReject, StartPoseUsesTheConfiguredBody) {
  // The shipped pen's start (1.5, 0.4) leaves 0.4 m to the south wall.
  EXPECT_EQ(rejection("robot: {body: {radius_m: 0.38}}"), "accepted");
  EXPECT_THAT(rejection("robot: {body: {radius_m: 0.45}}"),
              HasSubstr("scenario.start: start pose (1.5, 0.4) puts the robot (radius 0.45 m) "
                        "outside the arena"));
  EXPECT_THAT(rejection("robot: {body: {radius_m: 0.45}}"), HasSubstr("oates2007.yaml:14:8:"));
}

TEST(ConfigReject, SyntaxErrorsDuplicatesAndMissingFiles) {
  EXPECT_THAT(rejection("dca:\n  cells: [1, 2\n"), HasSubstr("experiments.yaml:3:1: invalid YAML"));
  EXPECT_EQ(rejection("dca:\n  cells: 1\n  cells: 2\n"),
            "experiments.yaml:3:3: cells: duplicate key");
  EXPECT_THAT(rejection("scenario: nowhere.yaml"),
              HasSubstr("experiments.yaml:1:11: scenario: scenario file not found"));
  EXPECT_THAT(rejection("scenario: scenarios"),
              HasSubstr("experiments.yaml:1:11: scenario: " + (kRoot / "scenarios").string() +
                        " is a folder, not a file"));
  EXPECT_THAT(rejection("- 1\n- 2\n"), HasSubstr("expected a mapping of keys at the top level"));
}

TEST(ConfigReject, FilesThatAreNotFiles) {
  EXPECT_THROW(load_config("/nonexistent/experiments.yaml"), InputError);
  try {
    load_config(kRoot / "scenarios");
    FAIL() << "a folder was loaded";
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr("scenarios: is a folder, not a file"));
  }
}

TEST(ConfigReject, OverridesAreBlamedOnTheCommandLine) {
  EXPECT_EQ(rejection("", {"dca.cells=-3"}),
            "--set: dca.cells: expected an integer in 1..100000, got -3");
  EXPECT_EQ(rejection("", {"dca.cellz=3"}),
            "--set: dca.cellz: unknown key (did you mean 'cells'?)");
  EXPECT_EQ(rejection("", {"dcaa.cells=3"}), "--set: dcaa: unknown key (did you mean 'dca'?)");
  EXPECT_THAT(rejection("", {"nonsense"}), HasSubstr("--set nonsense: expected key.path=value"));
  EXPECT_EQ(rejection("", {"dca.cells.x=1"}),
            "--set: dca.cells.x: dca.cells takes a value, not keys");
  EXPECT_THAT(rejection("", {"dca.cells=&a [*a]"}), StartsWith("--set dca.cells:1:"));
  EXPECT_THAT(rejection("", {"robot.body.front_m=0.6"}),
              HasSubstr("--set: robot.body.front_m: must be less than length_m"));
}

TEST(ConfigReject, LocalisationKeysAreStrict) {
  EXPECT_THAT(
      rejection("robot: {localisation: {method: amcl}}"),
      HasSubstr("robot.localisation.method: expected one of dead_reckoning, mcl, got amcl"));
  EXPECT_THAT(rejection("robot:\n  localisation:\n    z_hit: 0.95\n"),
              HasSubstr("robot.localisation.z_rand: z_hit + z_rand must not exceed 1"));
  EXPECT_THAT(rejection("robot: {localisation: {z_rand: 0}}"),
              HasSubstr("robot.localisation.z_rand: expected a number in 0..1 (0 excluded)"));
  EXPECT_THAT(rejection("robot: {localisation: {recovery_alpha_slow: 0.001}}"),
              HasSubstr("robot.localisation.recovery_alpha_slow: must be 0 or less than "
                        "recovery_alpha_fast"));
  EXPECT_THAT(rejection("robot: {localisation: {partcles: 10}}"),
              HasSubstr("did you mean 'particles'?"));
  EXPECT_EQ(rejection("robot: {localisation: {method: mcl, particles: 50}}"), "accepted");
}

}  // namespace
}  // namespace dcabot::config
