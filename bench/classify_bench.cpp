// What classifying a recorded run costs, per classifier kind (issue 17: a
// replay of one classifier over one recorded 600 s run <= 0.2 s of CPU), and
// what training the MLP on 10 runs' cycles costs once the runs are recorded.
//   BM_ClassifierOnly/<kind>  the kind's classify::Classifier over the run's 6000 cycles alone
//   BM_ReplayStream/<kind>    dcabot's stream replay: classifier, run files, FP/FN score
//   BM_TrainMlp               add_training_stream x 10 (60 000 cycles) + RPROP training
// The recorded run is DCABOT_BENCH_RUN (a run folder of 600 s of the paper's
// pen), else one is recorded first into a temporary folder (about 10 s).
// Run with
//   build/bench/dcabot_classify_bench --benchmark_repetitions=3
//   --benchmark_report_aggregates_only=true
#include <benchmark/benchmark.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <memory>
#include <vector>

#include "dcabot/config/load.hpp"
#include "dcabot/replay/replay.hpp"
#include "dcabot/robot/vision.hpp"
#include "dcabot/run/model.hpp"
#include "dcabot/run/run.hpp"
#include "dcabot/stream/cycle_stream.hpp"
#include "dcabot/tools/train.hpp"

namespace dcabot::experiment {
namespace {
namespace fs = std::filesystem;
using config::ClassifierKind;

fs::path scratch() {
  static const fs::path dir =
      fs::temp_directory_path() / ("dcabot_classify_bench_" + std::to_string(getpid()));
  return dir;
}

const RunModel& model() {
  static const RunModel m(config::load_config(DCABOT_SOURCE_DIR "/experiments.yaml"));
  return m;
}

/// The recorded run's folder.
const fs::path& run_dir() {
  static const fs::path dir = [] {
    if (const char* given = std::getenv("DCABOT_BENCH_RUN")) return fs::path(given);
    const fs::path d = scratch() / "run";
    run_one(model(), {30, 0}, d);
    return d;
  }();
  return dir;
}

/// A trained network for kind mlp (trained on this very run: a cost, not a score).
const fs::path& mlp_file() {
  static const fs::path file = [] {
    classify::TrainingSet set;
    add_training_stream(run_dir() / kStreamFile, model().config(), model().theory(), set);
    const fs::path f = scratch() / "mlp.yml";
    fs::create_directories(scratch());
    classify::MlpModel::train(set, {}).save(f);
    return f;
  }();
  return file;
}

config::Config kind_config(ClassifierKind kind) {
  config::Config c = model().config();
  c.classifier.kind = kind;
  if (kind == ClassifierKind::mlp) c.classifier.mlp.model = mlp_file().string();
  return c;
}

void BM_ClassifierOnly(benchmark::State& state) {
  const config::Config c = kind_config(static_cast<ClassifierKind>(state.range(0)));
  const classify::ClassifierModels models = classify::ClassifierModels::load(c);
  const CycleStream stream = read_cycle_stream(run_dir() / kStreamFile);
  std::uint64_t presented = 0;
  std::vector<dca::Presentation> out;
  for (auto _ : state) {
    const auto classifier = classify::make_classifier(c, 7, models);
    std::uint64_t k = 0;
    for (const StreamRecord& r : stream.records) {
      out.clear();
      classifier->cycle({r.t_s, {r.pamp, r.danger, r.safe}, r.antigen, r.copies, k++}, out);
      presented += out.size();
    }
    out.clear();
    classifier->finish(600, out);
    presented += out.size();
  }
  benchmark::DoNotOptimize(presented);
}

void BM_ReplayStream(benchmark::State& state) {
  const config::Config c = kind_config(static_cast<ClassifierKind>(state.range(0)));
  const classify::ClassifierModels models = classify::ClassifierModels::load(c);
  const fs::path stream = run_dir() / kStreamFile;
  const RunSeeds seeds = replay_seeds(c, CycleStreamReader(stream).header(), std::nullopt);
  for (auto _ : state)
    replay_stream(model(), c, stream, seeds, scratch() / "replay", false, &models);
}

void BM_TrainMlp(benchmark::State& state) {
  const fs::path stream = run_dir() / kStreamFile;
  for (auto _ : state) {
    classify::TrainingSet set;
    for (int i = 0; i < 10; ++i)
      add_training_stream(stream, model().config(), model().theory(), set);
    benchmark::DoNotOptimize(classify::MlpModel::train(set, {}));
  }
}

void kinds(benchmark::internal::Benchmark* b) {
  for (int k = 0; k <= static_cast<int>(ClassifierKind::mlp); ++k) b->Arg(k);
  b->ArgName("kind")->Unit(benchmark::kMillisecond)->MeasureProcessCPUTime()->UseRealTime();
}

BENCHMARK(BM_ClassifierOnly)->Apply(kinds);
BENCHMARK(BM_ReplayStream)->Apply(kinds)->Iterations(3);
BENCHMARK(BM_TrainMlp)->Unit(benchmark::kMillisecond)->MeasureProcessCPUTime()->Iterations(1);

}  // namespace
}  // namespace dcabot::experiment

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  std::filesystem::remove_all(dcabot::experiment::scratch());
  return 0;
}
