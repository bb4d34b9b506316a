// dcabot train: the MLP classifier's training runs (seeds of their own) and network.
#include <fmt/format.h>

#include <memory>
#include <sstream>

#include "command.hpp"
#include "dcabot/tools/train.hpp"
#include "options.hpp"

namespace dcabot::cli {
namespace {

struct TrainCliOptions {
  ExperimentOptions experiment;
  int runs{10};
  std::string out;
  std::string runs_dir;
  int jobs{0};
  int history{0};
  std::vector<int> hidden{8};
};

void train_command(const TrainCliOptions& o) {
  if (o.runs < 1 || o.runs > 1000) throw InputError("--runs: expected an integer in 1..1000");
  if (o.history < 0 || o.history > 100)
    throw InputError("--history: expected an integer in 0..100");
  if (o.jobs < 0 || o.jobs > 1024) throw InputError("-j: expected an integer in 0..1024");
  for (int h : o.hidden)
    if (h < 1 || h > 1000) throw InputError("--hidden: expected integers in 1..1000");
  experiment::TrainOptions options;
  options.runs = o.runs;
  options.out = o.out;
  options.runs_dir = o.runs_dir;
  options.jobs = o.jobs;
  options.history = o.history;
  options.params.hidden = o.hidden;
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
      auto* sub = app.add_subcommand(
          "train",
          "Train the MLP classifier (classifier.kind mlp; supervised, unlike the DCA): record or "
          "reuse N training runs on seeds no evaluation run uses, label every cycle by the "
          "theoretical class of the antigen of the TRUE pose, train, and save the network with "
          "its training seeds (OpenCV FileStorage YAML)");
      add_experiment_options(sub, opts->experiment);
      sub->add_option("--runs", opts->runs, "training runs (default 10)");
      sub->add_option("--out", opts->out, "the model file, e.g. model.yml")
          ->required()
          ->check(kNonEmpty);
      sub->add_option("--runs-dir", opts->runs_dir,
                      "training run folders (default: <experiment.output>/training); complete "
                      "ones are reused")
          ->check(kNonEmpty);
      sub->add_option("-j,--jobs", opts->jobs, "runs at a time (default: the number of cores)");
      sub->add_option("--history", opts->history, "earlier cycles in each input row (default 0)");
      sub->add_option("--hidden", opts->hidden, "neurons per hidden layer (default 8)")
          ->delimiter(',');
      sub->callback([opts] { train_command(*opts); });
    }};

}  // namespace
}  // namespace dcabot::cli
