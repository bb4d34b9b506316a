// What robot.localisation.method mcl adds to a run (issue 16: at most 25% of
// its wall time at the defaults). The same 120 s run of the shipped
// experiment, once with dead reckoning and once with MCL, in one invocation:
//   BM_Run/0   dead_reckoning
//   BM_Run/1   mcl (the map and likelihood field are built in the RunModel,
//              outside the timing, once per scenario as a sweep does)
//   BM_BuildMap  that map and field alone (once per scenario)
// Run with
//   build/bench/dcabot_localisation_bench --benchmark_repetitions=5
//   --benchmark_report_aggregates_only=true
#include <benchmark/benchmark.h>
#include <unistd.h>

#include <filesystem>
#include <string>

#include "dcabot/config/load.hpp"
#include "dcabot/robot/localiser.hpp"
#include "dcabot/run/model.hpp"
#include "dcabot/run/run.hpp"

namespace dcabot::experiment {
namespace {
namespace fs = std::filesystem;
const fs::path kRoot = DCABOT_SOURCE_DIR;

config::Config bench_config(const char* method) {
  return config::load_config(
      kRoot / "experiments.yaml",
      {std::string("robot.localisation.method=") + method, "experiment.duration_s=120"});
}

void BM_Run(benchmark::State& state) {
  const bool mcl = state.range(0) == 1;
  const RunModel model(bench_config(mcl ? "mcl" : "dead_reckoning"));
  const fs::path dir =
      fs::temp_directory_path() / ("dcabot_localisation_bench_" + std::to_string(::getpid()));
  for (auto _ : state) benchmark::DoNotOptimize(run_one(model, {30, 0}, dir));
  fs::remove_all(dir);
  state.SetLabel(mcl ? "mcl" : "dead_reckoning");
}
BENCHMARK(BM_Run)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond)->Iterations(1);

void BM_BuildMap(benchmark::State& state) {
  const config::Config c = bench_config("mcl");
  for (auto _ : state) {
    const robot::LocalisationMap map(c);
    benchmark::DoNotOptimize(map.field().log_p(1.0, 1.0));
  }
}
BENCHMARK(BM_BuildMap)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace dcabot::experiment

BENCHMARK_MAIN();
