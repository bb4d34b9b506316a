// dcabot train: training runs on seeds of their own, labelled cycles, the MLP.
#include "dcabot/experiment/train.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <thread>

#include "dcabot/common/error.hpp"
#include "dcabot/common/rng.hpp"
#include "dcabot/config/load.hpp"
#include "dcabot/config/locations.hpp"
#include "dcabot/experiment/cycle_stream.hpp"
#include "dcabot/experiment/model.hpp"
#include "dcabot/experiment/own_files.hpp"
#include "dcabot/robot/vision.hpp"
#include "dcabot/robot_io/antigen.hpp"
#include "process_pool.hpp"

namespace dcabot::experiment {
namespace fs = std::filesystem;

RunSeeds training_seeds(const config::Config& config, int index) {
  const std::uint64_t base = config.experiment.seed;
  const auto i = static_cast<std::uint64_t>(index);
  return {derive_seed(base, "training-world", {i}), derive_seed(base, "training-behaviour", {i}),
          derive_seed(base, "training-dca", {i})};
}

void add_training_stream(const fs::path& stream_file, const config::Config& c,
                         const analysis::TheoreticalModel& theory, classify::TrainingSet& set) {
  CycleStreamReader reader(stream_file);
  if (!reader.header().ground_truth)
    throw InputError(stream_file.string() + ": no true pose (a real robot's run) to label from");
  classify::FeatureWindow window(set.history);
  StreamRecord r;
  while (reader.next(r)) {
    const dca::Signals s{robot::pamp_from_area(r.area_px, c.robot.vision.pamp_scale), r.danger,
                         r.safe};
    const auto& row = window.push(s);
    set.rows.insert(set.rows.end(), row.begin(), row.end());
    const auto* entry =
        theory.find(robot::antigen_id(c.robot.antigen, r.true_x_m, r.true_y_m, r.true_heading_deg));
    set.labels.push_back(entry && entry->anomalous ? 1 : 0);
  }
}

namespace {

/// A complete folder of training run `i` with this configuration and its seeds.
bool reusable(const RunModel& model, int i, const fs::path& dir) {
  return run_complete(dir, config::to_yaml(model.config())) &&
         CycleStreamReader(dir / kStreamFile).header().seeds == training_seeds(model.config(), i);
}

/// Records training run `i` into `dir`.
void record_training_run(const RunModel& model, int i, const fs::path& dir) {
  const RunKey key{static_cast<int>(std::lround(model.config().dca.migration_median)), i};
  run_one(model, key, dir, {.seeds = training_seeds(model.config(), i)});
}

std::string description(const config::Config& c, const TrainOptions& o,
                        const classify::TrainingSet& set, std::size_t anomalous) {
  std::string behaviour;
  for (int i = 0; i < o.runs; ++i)
    behaviour += (i ? " " : "") + std::to_string(training_seeds(c, i).behaviour);
  return fmt::format(
      "dcabot train: {} training runs of {} s on scenario {} (experiment.seed {}); world seeds "
      "derive_seed(seed, \"training-world\", {{i}}) as listed in training_seeds, behaviour seeds "
      "{}; {} cycles labelled by the theoretical class of the true pose's antigen ({} "
      "anomalous); history {}; hidden layers {}",
      o.runs, c.experiment.duration_s, c.scenario.name, c.experiment.seed, behaviour, set.samples(),
      anomalous, set.history, fmt::join(o.params.hidden, ","));
}

}  // namespace

TrainResult train_mlp(const config::Config& config, const TrainOptions& options) {
  if (options.runs < 1) throw InputError("--runs: expected at least 1 training run");
  std::ostream& log = options.log ? *options.log : std::cerr;
  config::Config c = config;
  c.classifier = {};  // the recording's classifier: the stream does not depend on it
  const RunModel model(c);
  const fs::path runs_dir =
      options.runs_dir.empty() ? fs::path(c.experiment.output) / "training" : options.runs_dir;
  TrainResult result;
  check_out_dir(runs_dir);
  fs::create_directories(runs_dir);
  const FolderLock lock(runs_dir, "train");
  std::vector<int> todo;  // training runs without a complete folder
  for (int i = 0; i < options.runs; ++i) {
    const fs::path folder = fmt::format("run{}", i);
    refuse_links(runs_dir, folder);
    if (reusable(model, i, runs_dir / folder)) continue;
    check_run_folder(runs_dir, folder, options.force, log, "train");  // run_one clears the rest
    todo.push_back(i);
  }
  result.recorded = static_cast<int>(todo.size());
  result.reused = options.runs - result.recorded;
  if (!todo.empty()) {
    const int jobs = std::max(
        1, options.jobs > 0 ? options.jobs : static_cast<int>(std::thread::hardware_concurrency()));
    // Worker processes, not threads: llvmpipe renders one frame at a time per process.
    ProcessPool pool(
        std::min<int>(jobs, static_cast<int>(todo.size())), [&](std::size_t k, TaskReport& report) {
          record_training_run(model, todo[k], runs_dir / fmt::format("run{}", todo[k]));
          report.run_finished(fmt::format("training run {} recorded", todo[k]));
        });
    LineReport lines(log);
    const std::vector<TaskFailure> failures = pool.run(todo.size(), lines);
    if (!failures.empty())
      throw std::runtime_error(
          fmt::format("training run {} failed: {}", todo[failures[0].index], failures[0].what));
  }

  classify::TrainingSet set;
  set.history = options.history;
  for (int i = 0; i < options.runs; ++i) {
    add_training_stream(runs_dir / fmt::format("run{}", i) / kStreamFile, c, model.theory(), set);
    set.run_seeds.push_back(training_seeds(c, i).world);
  }
  result.samples = set.samples();
  result.anomalous = static_cast<std::size_t>(std::count(set.labels.begin(), set.labels.end(), 1));
  if (result.anomalous == 0 || result.anomalous == result.samples)
    throw InputError(fmt::format("the {} training cycles hold one class only: nothing to learn",
                                 result.samples));
  set.description = description(c, options, set, result.anomalous);
  classify::MlpModel::train(set, options.params).save(options.out);
  result.seeds = set.run_seeds;
  return result;
}

void check_not_trained_on(const config::Config& config, const classify::MlpModel* model,
                          const RunSeeds& seeds) {
  if (!model) return;
  const auto& trained = model->training_seeds();
  if (std::find(trained.begin(), trained.end(), seeds.world) != trained.end())
    throw config::located_error(
        config, "classifier.mlp.model",
        fmt::format("the network was trained on this run's world (seed {}): not an evaluation",
                    seeds.world));
}

}  // namespace dcabot::experiment
