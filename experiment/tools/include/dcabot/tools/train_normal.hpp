#pragma once
// `dcabot train --normal`: the model of normal (robot.pamp.source
// normal_model). Training runs of the UNCHANGED scenario (its events left
// out: objects absent at the start stay absent), on the seeds of
// training_seeds (purposes no evaluation run uses), each cycle's believed
// pose and reading (robot/normal.hpp) a sample of a k-nearest-neighbour
// regression (classify/normal_model.hpp).
#include <cstdint>
#include <filesystem>
#include <ostream>
#include <vector>

#include "dcabot/classify/normal_model.hpp"
#include "dcabot/config/spec.hpp"

namespace dcabot::experiment {

struct NormalTrainOptions {
  int runs{10};               ///< training runs
  std::filesystem::path out;  ///< the model file (FileStorage YAML)
  std::filesystem::path
      runs_dir;  ///< each run's samples; empty: <experiment.output>/training-normal
  int jobs{0};   ///< runs at a time; 0: the number of cores
  classify::NormalTrainParams params{};
  std::ostream* log{nullptr};  ///< progress; nullptr: std::cerr
};

/// The settings of a training of the model of normal, with their ranges.
template <class Archive>
void visit(Archive& a, NormalTrainOptions& o) {
  a(o.runs, "runs", {.range = {1, 1000}, .help = "training runs"});
  a(o.params.neighbours, "neighbours",
    {.range = {1, classify::kMaxNeighbours}, .help = "k: the prediction is the mean of k samples"});
  a(o.params.heading_weight_m, "heading_weight_m",
    {.unit = "m", .range = {0, 100}, .help = "a radian of heading counts as this many metres"});
}

struct NormalTrainResult {
  int recorded{0};  ///< training runs simulated now
  int reused{0};    ///< runs whose samples file was found complete
  std::size_t samples{0};
  std::vector<std::uint64_t> seeds;  ///< the world seeds, as the model file states them
};

/// The configuration the training runs use: `config` with the scenario's
/// events left out, the DCA as classifier and the PAMP from vision (neither
/// steers the robot).
config::Config normal_training_config(const config::Config& config);

/// Simulates (or reuses) the training runs, trains and saves the model.
NormalTrainResult train_normal(const config::Config& config, const NormalTrainOptions& options);

}  // namespace dcabot::experiment
