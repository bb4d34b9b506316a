// The configuration's cost per run: loading the shipped experiment (with its
// scenario file), writing config.yaml, the replay hash's text, and refusing
// a ten-level alias bomb. A sweep calls to_yaml once per run to compare folders.
#include <benchmark/benchmark.h>

#include <string>

#include "dcabot/config/load.hpp"

namespace {

const std::string kRoot = DCABOT_SOURCE_DIR;

void BM_LoadExperiment(benchmark::State& state) {
  for (auto _ : state)
    benchmark::DoNotOptimize(dcabot::config::load_config(kRoot + "/experiments.yaml"));
}
BENCHMARK(BM_LoadExperiment)->Unit(benchmark::kMicrosecond);

void BM_ToYaml(benchmark::State& state) {
  const auto c = dcabot::config::load_config(kRoot + "/experiments.yaml");
  for (auto _ : state) benchmark::DoNotOptimize(dcabot::config::to_yaml(c));
}
BENCHMARK(BM_ToYaml)->Unit(benchmark::kMicrosecond);

void BM_ReplayText(benchmark::State& state) {
  const auto c = dcabot::config::load_config(kRoot + "/experiments.yaml");
  for (auto _ : state)
    benchmark::DoNotOptimize(dcabot::config::replay_text(c, dcabot::schema::Replay::stream));
}
BENCHMARK(BM_ReplayText)->Unit(benchmark::kMicrosecond);

void BM_RefuseAliasBomb(benchmark::State& state) {
  std::string text = "a0: &a0 [lol]\n";
  for (int i = 1; i <= 10; ++i) {
    text += "a" + std::to_string(i) + ": &a" + std::to_string(i) + " [";
    for (int j = 0; j < 10; ++j) text += (j ? ", *a" : "*a") + std::to_string(i - 1);
    text += "]\n";
  }
  for (auto _ : state) {
    try {
      dcabot::config::parse_config(text, "bomb.yaml", kRoot);
    } catch (const dcabot::InputError&) {
    }
  }
}
BENCHMARK(BM_RefuseAliasBomb)->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
