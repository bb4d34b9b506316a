#pragma once
// Internal to fleet_run.cpp: one robot of a fleet run, its configuration,
// seeds, controller, recorder and merged score, in its own folder.
#include <filesystem>
#include <memory>
#include <optional>
#include <string>

#include "dcabot/classify/make.hpp"
#include "dcabot/config/spec.hpp"
#include "dcabot/record/recorder.hpp"
#include "dcabot/robot/controller.hpp"
#include "dcabot/stream/run_key.hpp"
#include "fleet_score.hpp"

namespace dcabot::experiment {

class RunModel;

struct FleetMember {
  /// Builds the robot's parts into `dir` (created, config.yaml written first).
  FleetMember(const RunModel& model, config::Config config, const RunKey& key,
              const RunSeeds& seeds, const std::filesystem::path& dir, bool simulated);

  std::string name;
  config::Config config;  ///< robot_config of the run's: referred to by the parts below
  RunSeeds seeds;
  std::filesystem::path dir;
  std::optional<classify::ClassifierModels> own_models;  ///< when the RunModel has not its files
  const classify::ClassifierModels* models{nullptr};
  std::unique_ptr<robot::Controller> controller;
  std::unique_ptr<Recorder> recorder;
  std::unique_ptr<ScoreFile> merged;  ///< fpfn_merged.csv: own and learnt presentations
  bool ground_truth{false};
  std::optional<std::string> lost;  ///< why its link failed (a real robot), if it did
};

}  // namespace dcabot::experiment
