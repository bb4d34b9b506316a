// dcabot train: the MLP classifier's training runs (seeds of their own) and
// network; with --normal the model of normal (robot.pamp.source normal_model).
#include <fmt/format.h>

#include <memory>
#include <sstream>
#include <stdexcept>

#include "command.hpp"
#include "dcabot/common/schema_validate.hpp"
#include "dcabot/tools/train.hpp"
#include "dcabot/tools/train_normal.hpp"
#include "options.hpp"

namespace dcabot::cli {
namespace {

/// The training's settings start at their schema defaults (experiment/train.hpp).
struct TrainCliOptions {
  ExperimentOptions experiment;
  experiment::TrainOptions train;
  experiment::NormalTrainOptions normal_train;
  std::string out;
  std::string runs_dir;
  bool force{false};
  bool normal{false};
  std::vector<const CLI::Option*> mlp_only;     ///< refused with --normal
  std::vector<const CLI::Option*> normal_only;  ///< refused without it
};

/// An option of the other training is an error, not ignored.
void refuse(const std::vector<const CLI::Option*>& options, const char* why) {
  for (const CLI::Option* o : options)
    if (o->count() > 0) throw InputError("train: " + o->get_name() + " " + why);
}

void train_normal_command(const TrainCliOptions& o) {
  refuse(o.mlp_only, "trains the MLP: not with --normal");
  experiment::NormalTrainOptions options = o.normal_train;
  options.runs = o.train.runs;
  options.out = o.out;
  options.runs_dir = o.runs_dir;
  options.jobs = o.train.jobs;
  try {
    schema::validate(options, "train");
  } catch (const std::invalid_argument& e) {
    throw InputError(e.what());
  }
  const auto r = experiment::train_normal(load(o.experiment), options);
  fmt::print(
      "{}: model of normal from {} samples of {} training runs ({} simulated, {} reused); world "
      "seeds {}\n",
      o.out, r.samples, r.recorded + r.reused, r.recorded, r.reused, fmt::join(r.seeds, " "));
}

void train_command(const TrainCliOptions& o) {
  if (o.normal) return train_normal_command(o);
  refuse(o.normal_only, "is --normal's");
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
          "save the network with its training seeds (OpenCV FileStorage YAML).\n"
          "With --normal: the model of normal for robot.pamp.source normal_model instead:\n"
          "N runs of the scenario without its events, each cycle's believed pose and\n"
          "reading (laser ranges across the camera's field, pink area) one sample.");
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
      opts->mlp_only.push_back(sub->add_flag(
          "--force", opts->force,
          "remove what is not dcabot's in a training run folder (each removal is named)"));
      opts->mlp_only.push_back(
          add_key_option<Train>(sub, "--history", opts->train.history, "history"));
      opts->mlp_only.push_back(
          add_key_option<Train>(sub, "--hidden", opts->train.params.hidden, "mlp.hidden"));
      sub->add_flag("--normal", opts->normal,
                    "train the model of normal (robot.pamp.source normal_model), not the MLP; "
                    "its samples go to --runs-dir (default <experiment.output>/training-normal)");
      using Normal = experiment::NormalTrainOptions;
      opts->normal_only.push_back(add_key_option<Normal>(
          sub, "--neighbours", opts->normal_train.params.neighbours, "neighbours"));
      opts->normal_only.push_back(add_key_option<Normal>(
          sub, "--heading-weight", opts->normal_train.params.heading_weight_m, "heading_weight_m"));
      sub->callback([opts] { train_command(*opts); });
    }};

}  // namespace
}  // namespace dcabot::cli
