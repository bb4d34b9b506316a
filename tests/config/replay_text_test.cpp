// The replay classification from the schema against the hand-picked list it
// replaced (experiment/src/stream.cpp before the schema): the same text, so
// the same hash, for every configuration, so recorded streams still replay.
#include <gtest/gtest.h>

#include "dcabot/config/load.hpp"

namespace dcabot::config {
namespace {

const std::filesystem::path kRoot = DCABOT_SOURCE_DIR;

/// The list stream_config_hash reset by hand before the schema existed.
std::string hand_picked(const Config& config, bool sensors) {
  Config c = config;
  c.dca = {};
  c.analysis = {};
  c.classifier = {};  // added with schema version 2, stream-level
  c.sweep = {};
  c.experiment.medians = {};
  c.experiment.runs_per_median = 0;
  c.experiment.output = {};
  c.robot.antigen = {};
  c.robot.vision.pamp_scale = VisionSpec{}.pamp_scale;
  if (sensors) {
    c.robot.vision = {};
    c.robot.signals = {};
  }
  return to_yaml(c, EmitKeys::stable);
}

std::vector<Config> configs() {
  const auto file = kRoot / "experiments.yaml";
  return {
      load_config(file), parse_config("", "defaults", kRoot),
      load_config(file, {"dca.cells=7", "dca.variant=deterministic", "analysis.truth_grid_mm=60",
                         "robot.antigen.square_mm=250", "robot.vision.pamp_scale=0.5",
                         "robot.vision.hue_bins=20", "robot.signals.fov_half_deg=30",
                         "classifier.kind=threshold", "classifier.threshold.pamp_min=50",
                         "sweep.pairing=paired", "experiment.medians=[7]",
                         "experiment.runs_per_median=9", "experiment.output=elsewhere"}),
      load_config(file, {"scenario=scenarios/large_pen.yaml", "sensors.noise=false",
                         "experiment.seed=5", "p3dx.model=p3at"})};
}

TEST(ReplayText, TheSchemaLevelsResetWhatTheHandPickedListDid) {
  for (const Config& c : configs()) {
    EXPECT_EQ(replay_text(c, schema::Replay::stream), hand_picked(c, false));
    EXPECT_EQ(replay_text(c, schema::Replay::sensors), hand_picked(c, true));
  }
}

TEST(ReplayText, WorldKeysChangeItAndStreamKeysDoNot) {
  const Config base = load_config(kRoot / "experiments.yaml");
  const std::string stream = replay_text(base, schema::Replay::stream);
  Config c = base;
  c.dca.migration_median = 60;
  c.robot.vision.pamp_scale = 1;
  c.experiment.medians = {60};
  EXPECT_EQ(replay_text(c, schema::Replay::stream), stream);
  c.robot.signals.fov_half_deg = 30;  // sensors level: only a raw-sensor replay may vary it
  EXPECT_NE(replay_text(c, schema::Replay::stream), stream);
  EXPECT_EQ(replay_text(c, schema::Replay::sensors), replay_text(base, schema::Replay::sensors));
  c = base;
  c.p3dx.sensor_timeout_s = 3;  // world level, added later: in the text once it is not the default
  EXPECT_NE(replay_text(c, schema::Replay::stream), stream);
  c = base;
  c.sensors.laser.noise_sigma_m = 0.02;
  EXPECT_NE(replay_text(c, schema::Replay::sensors), replay_text(base, schema::Replay::sensors));
}

}  // namespace
}  // namespace dcabot::config
