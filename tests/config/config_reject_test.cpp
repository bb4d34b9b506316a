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

TEST(ConfigReject, NegativeCellsNamesLineColumnAndKey) {
  EXPECT_EQ(rejection("experiment:\n  seed: 1\ndca:\n  cells: -3\n"),
            "experiments.yaml:4:10: dca.cells: expected a positive integer, got -3");
}

TEST(ConfigReject, UnknownKeySuggestsTheNearOne) {
  EXPECT_EQ(rejection("dca:\n  cels: 100\n"),
            "experiments.yaml:2:3: dca.cels: unknown key (did you mean 'cells'?)");
  EXPECT_EQ(rejection("colour: red\n"), "experiments.yaml:1:1: colour: unknown key");
}

TEST(ConfigReject, WrongTypes) {
  EXPECT_THAT(rejection("experiment: {duration_s: ten}"),
              HasSubstr("experiment.duration_s: expected a duration of 0.001..1e7 s, got ten"));
  EXPECT_THAT(rejection("experiment: {medians: 30}"),
              HasSubstr("experiment.medians: expected a list of a positive migration median"));
  EXPECT_THAT(rejection("experiment: {medians: [15, x]}"),
              HasSubstr("experiment.medians[1]: expected a positive migration median, got x"));
  EXPECT_THAT(rejection("sensors: {noise: maybe}"),
              HasSubstr("sensors.noise: expected true or false, got maybe"));
  EXPECT_THAT(rejection("dca: [1, 2]"), HasSubstr("dca: expected a mapping of keys, got a list"));
  EXPECT_THAT(rejection("dca: {cells: 2.5}"),
              HasSubstr("dca.cells: expected a positive integer, got 2.5"));
  EXPECT_THAT(rejection("experiment: {seed: -1}"),
              HasSubstr("experiment.seed: expected a non-negative integer, got -1"));
}

TEST(ConfigReject, OutOfRangeAndChoices) {
  EXPECT_THAT(rejection("analysis: {mcav_threshold: 1.5}"),
              HasSubstr("analysis.mcav_threshold: expected a fraction 0..1, got 1.5"));
  EXPECT_THAT(rejection("dca: {migration: {spread: 1}}"),
              HasSubstr("dca.migration.spread: expected a fraction 0 <= spread < 1, got 1"));
  EXPECT_THAT(rejection("device: robot"),
              HasSubstr("device: expected one of sim, p3dx, got robot"));
  EXPECT_THAT(rejection("dca: {assignment: fair}"),
              HasSubstr("expected one of random, round_robin, got fair"));
  EXPECT_THAT(rejection("p3dx: {baud: 12345}"), HasSubstr("p3dx.baud: expected one of 9600"));
  EXPECT_THAT(rejection("experiment: {medians: [30, 30]}"), HasSubstr("30 is listed twice"));
}

TEST(ConfigReject, CrossFieldRules) {
  EXPECT_THAT(rejection("dca: {cells: 3, thresholds: [1, 2]}"),
              HasSubstr("dca.thresholds: expected one threshold per cell (3), got 2"));
  EXPECT_THAT(rejection("robot: {antigen: {segment_deg: 25}}"),
              HasSubstr("robot.antigen: segment_deg: 25 does not divide 360"));
  EXPECT_THAT(rejection("sim: {physics_rate_hz: 95}"),
              HasSubstr("must be a whole multiple of robot.controller.rate_hz"));
  EXPECT_THAT(rejection("robot: {signals: {lut: [[0, 100], [0, 50]]}}"),
              HasSubstr("robot.signals.lut[1]: distances must increase strictly"));
  EXPECT_THAT(rejection("robot: {signals: {danger_sonars: [3, 16]}}"),
              HasSubstr("transducer 16 does not exist"));
  EXPECT_THAT(rejection("dca: {weights: {csm: [0, 0, 0]}}"),
              HasSubstr("dca.weights.csm: a weight row must not be all zero"));
}

TEST(ConfigReject, SyntaxErrorsDuplicatesAndMissingFiles) {
  EXPECT_THAT(rejection("dca:\n  cells: [1, 2\n"), HasSubstr("experiments.yaml:3:1: invalid YAML"));
  EXPECT_EQ(rejection("dca:\n  cells: 1\n  cells: 2\n"),
            "experiments.yaml:3:3: cells: duplicate key");
  EXPECT_THAT(rejection("scenario: nowhere.yaml"),
              HasSubstr("experiments.yaml:1:11: scenario: scenario file not found"));
  EXPECT_THROW(load_config("/nonexistent/experiments.yaml"), InputError);
  EXPECT_THAT(rejection("- 1\n- 2\n"), HasSubstr("expected a mapping of keys at the top level"));
}

TEST(ConfigReject, OverridesAreBlamedOnTheCommandLine) {
  EXPECT_EQ(rejection("", {"dca.cells=-3"}),
            "--set: dca.cells: expected a positive integer, got -3");
  EXPECT_THAT(rejection("", {"dca.cellz=3"}), HasSubstr("--set: dca.cellz: unknown key"));
  EXPECT_THAT(rejection("", {"nonsense"}), HasSubstr("--set nonsense: expected key.path=value"));
  EXPECT_THAT(rejection("", {"dca.cells.x=1"}),
              HasSubstr("dca.cells: expected a positive integer"));
}

}  // namespace
}  // namespace dcabot::config
