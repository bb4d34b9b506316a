// Loading the shipped experiment, defaults, overrides and the resolved round trip.
#include <gtest/gtest.h>

#include <filesystem>

#include "dcabot/config/load.hpp"

namespace dcabot::config {
namespace {

const std::filesystem::path kRoot = DCABOT_SOURCE_DIR;

TEST(ConfigLoad, ShippedExperimentIsThePapers) {
  const Config c = load_config(kRoot / "experiments.yaml");
  EXPECT_EQ(c.experiment.medians, (std::vector<double>{15, 30, 60, 120, 240}));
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
  EXPECT_EQ(c.experiment.medians, (std::vector<double>{30, 60}));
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

}  // namespace
}  // namespace dcabot::config
