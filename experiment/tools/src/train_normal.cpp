// dcabot train --normal: runs of the unchanged scenario, their (pose, reading)
// samples, the model of normal.
#include "dcabot/tools/train_normal.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <iostream>
#include <optional>
#include <sstream>
#include <thread>

#include "dcabot/common/error.hpp"
#include "dcabot/common/files.hpp"
#include "dcabot/common/hash.hpp"
#include "dcabot/config/load.hpp"
#include "dcabot/pool/process_pool.hpp"
#include "dcabot/record/own_files.hpp"
#include "dcabot/record/recorder.hpp"
#include "dcabot/robot/controller.hpp"
#include "dcabot/robot/normal.hpp"
#include "dcabot/run/device.hpp"
#include "dcabot/run/model.hpp"
#include "dcabot/run/run_loop.hpp"
#include "dcabot/tools/train.hpp"

namespace dcabot::experiment {
namespace fs = std::filesystem;

config::Config normal_training_config(const config::Config& config) {
  config::Config c = config;
  c.scenario.events.clear();  // the unchanged scenario: what is absent at the start stays absent
  c.classifier = {};
  c.robot.pamp = {};
  return c;
}

namespace {

/// The first line of a run's samples file: what the samples depend on.
std::string samples_header(const config::Config& c, int i) {
  return fmt::format("# dcabot train --normal: run {} world {} config fnv1a64:{:016x}", i,
                     training_seeds(c, i).world, fnv1a64(config::to_yaml(c)));
}

/// Simulates training run `i` and returns its samples file's text.
std::string simulate(const RunModel& model, const classify::NormalFeatures& f, int i) {
  const config::Config& c = model.config();
  const RunSeeds seeds = training_seeds(c, i);
  DeviceHandle handle = make_device(c, seeds.world);
  robot::Controller controller(c, model.vision(), seeds.behaviour, seeds.dca, nullptr,
                               model.localisation_map(), seeds.localisation);
  std::string text = samples_header(c, i) + '\n';
  std::optional<robot::LaserScan> scan;  // the latest, as the controller holds it
  run_loop(*handle.device, controller_step(controller), run_cycles(c),
           [&](const robot::SensorFrame& frame, const robot::CycleRecord& r) {
             if (frame.laser) scan = frame.laser;
             if (!scan) return;
             text += fmt::format("{:.9g} {:.9g} {:.9g}", r.est_x_m, r.est_y_m, r.est_heading_deg);
             for (double v : robot::normal_reading(f, *scan, r.area_px))
               text += fmt::format(" {:.9g}", v);
             text += '\n';
           });
  return text;
}

/// The samples of a run's file, or none when it is not this run's or not whole.
std::optional<std::vector<classify::NormalSample>> read_samples(const fs::path& file,
                                                                const std::string& header,
                                                                int outputs) {
  if (!fs::is_regular_file(file)) return std::nullopt;
  std::istringstream in(read_file(file));
  std::string line;
  if (!std::getline(in, line) || line != header) return std::nullopt;
  std::vector<classify::NormalSample> samples;
  while (std::getline(in, line)) {
    std::vector<double> v;
    const char* at = line.data();
    const char* end = line.data() + line.size();
    while (at < end) {
      double x = 0;
      const auto [next, ec] = std::from_chars(at, end, x);
      if (ec != std::errc() || !std::isfinite(x)) return std::nullopt;
      v.push_back(x);
      at = next == end ? end : next + 1;
    }
    if (v.size() != static_cast<std::size_t>(3 + outputs)) return std::nullopt;
    samples.push_back({v[0], v[1], v[2], std::vector<double>(v.begin() + 3, v.end())});
  }
  return samples;
}

fs::path samples_file(const fs::path& dir, int i) {
  return dir / fmt::format("normal-run{}.txt", i);
}

std::string normal_description(const config::Config& c, const NormalTrainOptions& o,
                               std::size_t n) {
  return fmt::format(
      "dcabot train --normal: {} training runs of {} s on scenario {} without its events "
      "(experiment.seed {}; world seeds derive_seed(seed, \"training-world\", {{i}}) as listed "
      "in training_seeds); {} samples of (believed pose, reading); k {}; heading weight {} m",
      o.runs, c.experiment.duration_s, c.scenario.name, c.experiment.seed, n, o.params.neighbours,
      o.params.heading_weight_m);
}

}  // namespace

NormalTrainResult train_normal(const config::Config& config, const NormalTrainOptions& options) {
  if (options.runs < 1) throw InputError("--runs: expected at least 1 training run");
  std::ostream& log = options.log ? *options.log : std::cerr;
  const RunModel model(normal_training_config(config));
  const config::Config& c = model.config();
  const classify::NormalFeatures f = robot::normal_features(c);
  const fs::path dir = options.runs_dir.empty() ? fs::path(c.experiment.output) / "training-normal"
                                                : options.runs_dir;
  check_out_dir(dir);
  fs::create_directories(dir);
  const FolderLock lock(dir, "train");
  std::vector<int> todo;
  for (int i = 0; i < options.runs; ++i) {
    refuse_links(dir, samples_file(dir, i).filename());
    if (!read_samples(samples_file(dir, i), samples_header(c, i), f.outputs())) todo.push_back(i);
  }
  NormalTrainResult result;
  result.recorded = static_cast<int>(todo.size());
  result.reused = options.runs - result.recorded;
  if (!todo.empty()) {
    const int jobs = std::max(
        1, options.jobs > 0 ? options.jobs : static_cast<int>(std::thread::hardware_concurrency()));
    // Worker processes, as train's: llvmpipe renders one frame at a time per process.
    ProcessPool pool(std::min<int>(jobs, static_cast<int>(todo.size())),
                     [&](std::size_t k, TaskReport& report) {
                       write_file_atomic(samples_file(dir, todo[k]), simulate(model, f, todo[k]));
                       report.run_finished(fmt::format("training run {} simulated", todo[k]));
                     });
    LineReport lines(log);
    const std::vector<TaskFailure> failures = pool.run(todo.size(), lines);
    if (!failures.empty())
      throw std::runtime_error(
          fmt::format("training run {} failed: {}", todo[failures[0].index], failures[0].what));
  }
  classify::NormalSet set;
  set.features = f;
  for (int i = 0; i < options.runs; ++i) {
    auto samples = read_samples(samples_file(dir, i), samples_header(c, i), f.outputs());
    if (!samples) throw std::runtime_error(samples_file(dir, i).string() + ": not whole");
    set.samples.insert(set.samples.end(), samples->begin(), samples->end());
    set.run_seeds.push_back(training_seeds(c, i).world);
  }
  if (set.samples.size() < static_cast<std::size_t>(options.params.neighbours))
    throw InputError(fmt::format("{} samples are fewer than --neighbours {}", set.samples.size(),
                                 options.params.neighbours));
  set.description = normal_description(c, options, set.samples.size());
  classify::NormalModel::train(set, options.params).save(options.out);
  result.samples = set.samples.size();
  result.seeds = set.run_seeds;
  return result;
}

}  // namespace dcabot::experiment
