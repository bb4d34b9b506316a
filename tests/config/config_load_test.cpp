// Loading the shipped experiment, defaults, overrides and the resolved round trip.
#include <gtest/gtest.h>

#include <filesystem>

#include "dcabot/config/load.hpp"

namespace dcabot::config {
namespace {

const std::filesystem::path kRoot = DCABOT_SOURCE_DIR;

TEST(ConfigLoad, ShippedExperimentIsThePapers) {
  const Config c = load_config(kRoot / "experiments.yaml");
  EXPECT_EQ(c.experiment.medians, (std::vector<int>{15, 30, 60, 120, 240}));
  EXPECT_EQ(c.experiment.runs_per_median, 3);
  EXPECT_EQ(c.experiment.duration_s, 600);
  EXPECT_EQ(c.dca.cells, 100);
  EXPECT_EQ(c.dca.migration_spread, 0.5);
  EXPECT_EQ(c.analysis.mcav_threshold, 0.6);
  EXPECT_EQ(c.device, DeviceKind::sim);
  ASSERT_EQ(c.scenario.cylinders.size(), 2u);
  EXPECT_EQ(c.scenario.cylinders[0].name, "A");
  EXPECT_TRUE(c.scenario.cylinders[0].anomalous);
  EXPECT_LT(c.scenario.cylinders[0].height_m, c.sensors.laser.height_m);
  EXPECT_GT(c.scenario.cylinders[1].height_m, c.sensors.laser.height_m);
  EXPECT_TRUE(std::filesystem::path(c.scenario_file).is_absolute());
  EXPECT_TRUE(std::filesystem::exists(c.scenario_file));
  EXPECT_TRUE(std::filesystem::path(c.robot.vision.training_image).is_absolute());
}

TEST(ConfigLoad, EmptyFileGivesEveryDefault) {
  const Config c = parse_config("", "empty.yaml", kRoot);
  const Config defaults;
  EXPECT_EQ(c.experiment.medians, defaults.experiment.medians);
  EXPECT_EQ(c.robot.signals.lut.size(), 5u);
  EXPECT_EQ(c.robot.signals.lut[2].distance_mm, 600);
  EXPECT_EQ(c.robot.signals.lut[2].strength, 50);
  EXPECT_EQ(c.sensors.sonar.transducers.size(), 16u);
  EXPECT_DOUBLE_EQ(c.sensors.sonar.transducers[3].heading_deg, 10);
  EXPECT_DOUBLE_EQ(c.sensors.sonar.transducers[11].x_m, -0.255);
  EXPECT_EQ(c.scenario.name, "oates2007");  // the shipped default scenario
}

TEST(ConfigLoad, OverridesApplyOnTopOfTheFile) {
  const Config c =
      load_config(kRoot / "experiments.yaml", {"dca.cells=200", "experiment.medians=[30, 60]",
                                               "dca.migration.median=45", "sensors.noise=false"});
  EXPECT_EQ(c.dca.cells, 200);
  EXPECT_EQ(c.experiment.medians, (std::vector<int>{30, 60}));
  EXPECT_EQ(c.dca.migration_median, 45);
  EXPECT_FALSE(c.sensors.noise);
}

TEST(ConfigLoad, ResolvedYamlReadsBackToTheSameConfig) {
  const Config first = load_config(
      kRoot / "experiments.yaml",
      {"dca.thresholds=[1.5, 2.25]", "dca.cells=2", "experiment.seed=18446744073709551615"});
  const std::string text = to_yaml(first);
  const Config second = parse_config(text, "config.yaml", "/nonexistent");
  EXPECT_EQ(to_yaml(second), text);
  EXPECT_EQ(second.experiment.seed, 18446744073709551615ULL);
  EXPECT_EQ(second.dca.thresholds, (std::vector<double>{1.5, 2.25}));
  EXPECT_EQ(second.scenario.cylinders[1].colour, first.scenario.cylinders[1].colour);
  EXPECT_EQ(second.scenario.walls.size(), first.scenario.walls.size());
  EXPECT_EQ(second.robot.vision.training_image, first.robot.vision.training_image);
}

TEST(ConfigLoad, ResolvedYamlKeepsTheShortestExactNumbers) {
  const Config c = parse_config("robot: {controller: {cruise_speed_mps: 0.1}}", "x.yaml", kRoot);
  const std::string text = to_yaml(c);
  EXPECT_NE(text.find("cruise_speed_mps: 0.1\n"), std::string::npos) << text;
  EXPECT_DOUBLE_EQ(parse_config(text, "y.yaml", kRoot).robot.controller.cruise_speed_mps, 0.1);
}

TEST(ConfigLoad, RelativePathsResolveAgainstTheFilesFolder) {
  const Config c = parse_config(
      "scenario: scenarios/large_pen.yaml\n"
      "robot: {vision: {training_image: img/pink.png}}\n",
      "x.yaml", kRoot);
  EXPECT_EQ(c.scenario.name, "large_pen");
  EXPECT_EQ(c.robot.vision.training_image, (kRoot / "img/pink.png").lexically_normal().string());
}

TEST(ConfigLoad, KeysAddedLaterAreInConfigYamlAndInTheStableFormOnlyWhenSet) {
  const Config defaults = parse_config("", "x.yaml", kRoot);
  EXPECT_EQ(defaults.p3dx.model, "auto");
  EXPECT_EQ(defaults.p3dx.sensor_timeout_s, 2.0);
  EXPECT_NE(to_yaml(defaults).find("  model: auto\n  sensor_timeout_s: 2\n"), std::string::npos);
  // The form hashes use is what it was before p3dx.model existed.
  EXPECT_EQ(to_yaml(defaults, EmitKeys::stable).find("model:"), std::string::npos);
  const Config set = parse_config("p3dx: {model: p3at-sh, sensor_timeout_s: 0.5}", "x.yaml", kRoot);
  const std::string text = to_yaml(set, EmitKeys::stable);
  EXPECT_NE(text.find("  model: p3at-sh\n  sensor_timeout_s: 0.5\n"), std::string::npos) << text;
  const Config again = parse_config(text, "config.yaml", "/nonexistent");
  EXPECT_EQ(again.p3dx.model, "p3at-sh");
  EXPECT_EQ(again.p3dx.sensor_timeout_s, 0.5);
}

TEST(ConfigLoad, LocationsNameWhereEachKeyWasWritten) {
  const Config c = load_config(kRoot / "experiments.yaml", {"dca.cells=7"});
  ASSERT_TRUE(c.locations);
  const std::string file = (kRoot / "experiments.yaml").string();
  EXPECT_EQ(located_message(c, "robot.vision.pamp_scale", "bad"),
            file + ":22:17: robot.vision.pamp_scale: bad");
  // A key that kept its default: the nearest section written.
  EXPECT_EQ(located_message(c, "robot.vision.training_image", "cannot decode"),
            file + ":22:5: robot.vision.training_image: cannot decode");
  EXPECT_EQ(located_message(c, "dca.cells", "too many"), "--set: dca.cells: too many");
  EXPECT_EQ(located_message(c, "sim.physics_rate_hz", "x"), file + ": sim.physics_rate_hz: x");
  const std::string scenario = (kRoot / "scenarios/oates2007.yaml").string();
  EXPECT_EQ(located_message(c, "scenario.cylinders[0].x_m", "x"),
            scenario + ":17:20: scenario.cylinders[0].x_m: x");
  const InputError e = located_error(c, "robot.vision.pamp_scale", "bad");
  EXPECT_EQ(std::string(e.what()), file + ":22:17: robot.vision.pamp_scale: bad");
  const Config in_code;
  EXPECT_EQ(located_message(in_code, "dca.cells", "x"), "(configuration): dca.cells: x");
}

TEST(ConfigLoad, KeysAreListedForTheCommandLine) {
  const schema::KeyInfo* duration = find_config_key("experiment.duration_s");
  ASSERT_NE(duration, nullptr);
  EXPECT_EQ(duration->field.range.max, 86400);
  EXPECT_EQ(std::string(duration->field.unit), "s");
  ASSERT_NE(find_config_key("scenario.start.x_m"), nullptr);
  ASSERT_NE(find_config_key("dca.migration.median"), nullptr);
  EXPECT_EQ(find_config_key("dca.migration.median")->level, schema::Replay::stream);
  EXPECT_EQ(find_config_key("robot.vision.hue_bins")->level, schema::Replay::sensors);
  EXPECT_EQ(find_config_key("robot.vision.pamp_scale")->level, schema::Replay::stream);
  EXPECT_EQ(find_config_key("experiment.medians")->kind, schema::Kind::integers);
  EXPECT_EQ(find_config_key("dca.cellz"), nullptr);
}

}  // namespace
}  // namespace dcabot::config
