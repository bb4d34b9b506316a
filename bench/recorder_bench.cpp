// What recording a run's files costs (issue 14: presentations.csv and
// mcav.csv were 9 of a run's 11 MB). 600 s of control cycles (6000) are made
// once by the DCA on a random walk of signals, the antigen jumping among
// 300 types (about 150 000 presentations of 300 types, as a real run), then timed:
//   BM_RecordRun              the Recorder writing and scoring every per-cycle file of the run
//   BM_PresentationRows       formatting presentations.csv alone
//   BM_McavChangedTypes       mcav.csv as written now: the types presented since the last report
//   BM_McavEveryType          mcav.csv as it was: every type seen so far at every report
// Run with
//   build/bench/dcabot_recorder_bench --benchmark_repetitions=5
//   --benchmark_report_aggregates_only=true
#include <benchmark/benchmark.h>
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <vector>

#include "dcabot/analysis/run_files.hpp"
#include "dcabot/classify/classifier.hpp"
#include "dcabot/common/files.hpp"
#include "dcabot/common/rng.hpp"
#include "dcabot/dca/mcav.hpp"
#include "dcabot/record/recorder.hpp"
#include "dcabot/robot/controller.hpp"

namespace dcabot::experiment {
namespace {
namespace fs = std::filesystem;

constexpr int kCycles = 6000;  // 600 s at 10 Hz

struct Cycle {
  robot::SensorFrame frame;
  robot::CycleRecord record;
};

const config::Config& bench_config() {
  static const config::Config c;
  return c;
}

/// A run's cycles: signals and the antigen wander; the DCA presents as in a run.
const std::vector<Cycle>& cycles() {
  static const std::vector<Cycle> made = [] {
    std::vector<Cycle> out(kCycles);
    const auto classifier = classify::make_dca(bench_config().dca, 7);
    Rng rng(2007);
    double pamp = 0, danger = 0, safe = 50;
    int square = 150;
    for (int k = 0; k < kCycles; ++k) {
      auto walk = [&](double& v, double step) {
        v = std::clamp(v + step * (rng.uniform01() - 0.5), 0.0, 100.0);
      };
      walk(pamp, 20), walk(danger, 20), walk(safe, 20);
      if (rng.uniform01() < 0.05) square = static_cast<int>(rng.below(300));  // a new type
      robot::CycleRecord& r = out[static_cast<std::size_t>(k)].record;
      r.cycle = static_cast<std::uint64_t>(k);
      r.t_s = 0.1 * (k + 1);
      r.pamp = pamp, r.danger = danger, r.safe = safe;
      r.x_m = 0.3 * (square % 10) + 0.15, r.y_m = 0.3 * (square / 10 % 10) + 0.15;
      r.heading_deg = 30.0 * (square / 100) + 15;
      r.antigen = 10000000000ULL + static_cast<std::uint64_t>(square);
      r.copies = 2 + static_cast<int>(rng.below(49));  // about a real run's 26 a cycle
      r.behaviour = robot::BehaviourId::wander;
      classifier->cycle({r.t_s, {pamp, danger, safe}, r.antigen, r.copies, r.cycle},
                        r.presentations);
      Cycle& c = out[static_cast<std::size_t>(k)];
      c.frame.stamp_s = r.t_s;
      c.frame.true_pose = config::Pose2{r.x_m + 0.01, r.y_m, r.heading_deg};
    }
    return out;
  }();
  return made;
}

fs::path bench_dir() {
  const fs::path dir =
      fs::temp_directory_path() / ("dcabot_recorder_bench_" + std::to_string(getpid()));
  fs::create_directories(dir);
  return dir;
}

void BM_RecordRun(benchmark::State& state) {
  const fs::path dir = bench_dir();
  std::size_t presented = 0;
  const analysis::TheoreticalModel theory;  // every type normal: the scoring's cost is the same
  for (auto _ : state) {
    Recorder recorder(bench_config(), dir, StreamHeader{}, theory);
    for (const Cycle& c : cycles()) recorder.cycle(c.frame, c.record);
    presented = recorder.finish(0).presentations;
  }
  state.counters["presentations"] = static_cast<double>(presented);
  fs::remove_all(dir);
}
BENCHMARK(BM_RecordRun)->Unit(benchmark::kMillisecond);

void BM_PresentationRows(benchmark::State& state) {
  for (auto _ : state) {
    std::string out;
    out.reserve(8 << 20);
    for (const Cycle& c : cycles())
      for (const auto& p : c.record.presentations)
        analysis::append_presentation_row(out, {p.t_s, p.cell, p.antigen, p.context, p.antigen});
    benchmark::DoNotOptimize(out.data());
    state.counters["bytes"] = static_cast<double>(out.size());
  }
}
BENCHMARK(BM_PresentationRows)->Unit(benchmark::kMillisecond);

/// mcav.csv's rows of one run: every type seen so far (`every`) or only those
/// presented since the previous report, at each whole second.
std::string mcav_rows(bool every) {
  dca::McavTable table;
  std::vector<std::uint64_t> changed;
  std::string out;
  for (const Cycle& c : cycles()) {
    for (const auto& p : c.record.presentations) {
      table.add(p);
      changed.push_back(p.antigen);
    }
    if (c.record.cycle % 10 != 9) continue;  // a report a second
    std::sort(changed.begin(), changed.end());
    changed.erase(std::unique(changed.begin(), changed.end()), changed.end());
    const std::string t = format_fixed(c.record.t_s, 3);
    for (const auto& [antigen, entry] : table.entries()) {
      if (!every && !std::binary_search(changed.begin(), changed.end(), antigen)) continue;
      out += t + ',' + std::to_string(antigen) + ',' + format_fixed(entry.mcav(), 6) + ',' +
             std::to_string(entry.presentations) + '\n';
    }
    changed.clear();
  }
  return out;
}

void BM_McavChangedTypes(benchmark::State& state) {
  for (auto _ : state) {
    const std::string out = mcav_rows(false);
    benchmark::DoNotOptimize(out.data());
    state.counters["bytes"] = static_cast<double>(out.size());
  }
}
BENCHMARK(BM_McavChangedTypes)->Unit(benchmark::kMillisecond);

void BM_McavEveryType(benchmark::State& state) {
  for (auto _ : state) {
    const std::string out = mcav_rows(true);
    benchmark::DoNotOptimize(out.data());
    state.counters["bytes"] = static_cast<double>(out.size());
  }
}
BENCHMARK(BM_McavEveryType)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace dcabot::experiment

BENCHMARK_MAIN();
