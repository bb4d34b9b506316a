// dcabot train: the MLP classifier's training runs (seeds of their own) and network.
#include <fmt/format.h>

#include <memory>
#include <sstream>
#include <stdexcept>

#include "command.hpp"
#include "dcabot/common/schema_validate.hpp"
#include "dcabot/experiment/train.hpp"
#include "options.hpp"

namespace dcabot::cli {
namespace {

/// The training's settings start at their schema defaults (experiment/train.hpp).
struct TrainCliOptions {
  ExperimentOptions experiment;
  experiment::TrainOptions train;
  std::string out;
  std::string runs_dir;
  bool force{false};
};

void train_command(const TrainCliOptions& o) {
  experiment::TrainOptions options = o.train;
  options.out = o.out;
  options.runs_dir = o.runs_dir;
  options.force = o.force;
  try {  // the schema's ranges (CLI11 checked each value; this the list's length too)
    schema::validate(options, "train");
  } catch (const std::invalid_argument& e) {
    throw InputError(e.what());
  }
  const auto r = experiment::train_mlp(load(o.experiment), options);
  fmt::print(
      "{}: trained on {} cycles ({} anomalous) of {} training runs ({} recorded, {} reused); "
      "world seeds {}\n",
      o.out, r.samples, r.anomalous, r.recorded + r.reused, r.recorded, r.reused,
      fmt::join(r.seeds, " "));
}

const Registrar reg{
    45, [](CLI::App& app) {
      auto opts = std::make_shared<TrainCliOptions>();
      auto* sub =
          app.add_subcommand("train", "train the MLP classifier on training runs of its own");
      sub->footer(
          "Train the MLP classifier (classifier.kind mlp; supervised, unlike the DCA):\n"
          "record or reuse N training runs on seeds no evaluation run uses, label every\n"
          "cycle by the theoretical class of the antigen of the TRUE pose, train, and\n"
          "save the network with its training seeds (OpenCV FileStorage YAML).");
      add_experiment_options(sub, opts->experiment);
      using Train = experiment::TrainOptions;
      add_key_option<Train>(sub, "--runs", opts->train.runs, "runs");
      sub->add_option("--out", opts->out, "the model file, e.g. model.yml")
          ->required()
          ->check(kNonEmpty);
      sub->add_option("--runs-dir", opts->runs_dir,
                      "training run folders (default: <experiment.output>/training); complete "
                      "ones are reused")
          ->check(kOutFolder);
      add_jobs_option(sub, opts->train.jobs);
      sub->add_flag("--force", opts->force,
                    "remove what is not dcabot's in a training run folder (each removal is named)");
      add_key_option<Train>(sub, "--history", opts->train.history, "history");
      add_key_option<Train>(sub, "--hidden", opts->train.params.hidden, "mlp.hidden");
      sub->callback([opts] { train_command(*opts); });
    }};

}  // namespace
}  // namespace dcabot::cli
