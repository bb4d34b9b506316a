#pragma once
// `dcabot train`: the MLP classifier's training set and network. Unlike the
// DCA the MLP is supervised: it learns from labelled cycles of training runs.
// Their seeds come from purposes ("training-world", "training-behaviour",
// "training-dca") that no evaluation run uses, so no training run shares a
// world or a path with any run of a sweep, a paired sweep or a comparison.
// Each cycle is labelled by the theoretical class of the antigen of the TRUE
// pose (the simulator's), not the dead-reckoned one the robot classifies.
#include <cstdint>
#include <filesystem>
#include <ostream>
#include <vector>

#include "dcabot/analysis/theory.hpp"
#include "dcabot/classify/mlp.hpp"
#include "dcabot/config/spec.hpp"
#include "dcabot/experiment/run.hpp"

namespace dcabot::experiment {

/// The seeds of training run `index` (0-based).
RunSeeds training_seeds(const config::Config& config, int index);

/// Appends one recorded stream's cycles to `set`, each labelled 1 when the
/// theoretical model calls the antigen of its true pose anomalous (a type the
/// model lacks is normal); PAMP from the recorded area with config's scale,
/// as a stream replay computes it. InputError for a stream without ground truth.
void add_training_stream(const std::filesystem::path& stream_file, const config::Config& config,
                         const analysis::TheoreticalModel& theory, classify::TrainingSet& set);

struct TrainOptions {
  int runs{10};                    ///< training runs
  std::filesystem::path out;       ///< the model file (FileStorage YAML)
  std::filesystem::path runs_dir;  ///< training run folders; empty: <experiment.output>/training
  int jobs{0};                     ///< runs at a time; 0: the number of cores
  int history{0};                  ///< earlier cycles in each input row
  classify::MlpTrainParams params{};
  std::ostream* log{nullptr};  ///< progress; nullptr: std::cerr
  bool force{false};           ///< remove what is not dcabot's in a training run folder
};

/// The settings of a training, with their ranges (`dcabot train`'s options
/// take their defaults and ranges from here; the paths, the log and -j are not keys).
template <class Archive>
void visit(Archive& a, TrainOptions& o) {
  a(o.runs, "runs", {.range = {1, 1000}, .help = "training runs"});
  a(o.history, "history", {.range = {0, 100}, .help = "earlier cycles in each input row"});
  a(o.params, "mlp", {.help = "the network and its training (classify::MlpTrainParams)"});
}

struct TrainResult {
  int recorded{0};  ///< training runs simulated now
  int reused{0};    ///< complete training run folders found
  std::size_t samples{0};
  std::size_t anomalous{0};          ///< samples labelled 1
  std::vector<std::uint64_t> seeds;  ///< the world seeds, as the model file states them
};

/// Records (or reuses) the training runs, builds the set, trains and saves.
/// The runs use config with classifier.kind dca (a stream does not depend on
/// the classifier). InputError when the set holds one class only.
TrainResult train_mlp(const config::Config& config, const TrainOptions& options);

/// InputError when kind mlp's network was trained on `seeds`' world: its
/// score would not be an evaluation.
void check_not_trained_on(const config::Config& config, const classify::MlpModel* model,
                          const RunSeeds& seeds);

}  // namespace dcabot::experiment
