// The controller side of a run, and one whole run without files. The config
// is the shipped experiments.yaml at median 30, run 0, with the seeds the
// sweep gives that run, so the full-run bench is `dcabot run --median 30
// --run 0` minus the recorder and the output files.
#include <benchmark/benchmark.h>

#include <chrono>
#include <ctime>
#include <memory>
#include <vector>

#include <opencv2/core.hpp>

#include "dcabot/common/rng.hpp"
#include "dcabot/config/load.hpp"
#include "dcabot/robot/controller.hpp"
#include "dcabot/sim/sim_device.hpp"

namespace dcabot {
namespace {

constexpr int kMedian = 30;
constexpr int kRun = 0;

const config::Config& paper_config() {
  static const config::Config c = [] {
    cv::setNumThreads(1);  // as dcabot's main does: parallel runs, not parallel pixels
    config::Config out = config::load_config(DCABOT_SOURCE_DIR "/experiments.yaml");
    out.dca.migration_median = kMedian;
    return out;
  }();
  return c;
}

std::uint64_t seed(const char* purpose) {
  return derive_seed(paper_config().experiment.seed, purpose, {kMedian, kRun});
}

std::shared_ptr<const robot::VisionModel> model() {
  static const auto m = std::make_shared<const robot::VisionModel>(
      robot::VisionModel::from_file(paper_config().robot.vision));
  return m;
}

/// Every 30th frame of the run (200 frames, about a third show pink, as in the run).
const std::vector<robot::SensorFrame>& recorded_frames() {
  static const std::vector<robot::SensorFrame> frames = [] {
    const config::Config& c = paper_config();
    sim::SimDevice device(c, seed("world"));
    robot::Controller controller(c, robot::Vision(model()), seed("behaviour"), seed("dca"));
    std::vector<robot::SensorFrame> out;
    device.activate();
    for (int k = 0; k < 6000; ++k) {
      robot::SensorFrame frame = device.read();
      device.write(controller.step(frame).command);
      if (k % 30 == 0) out.push_back(std::move(frame));
    }
    device.deactivate();
    return out;
  }();
  return frames;
}

void BM_VisionModelBuild(benchmark::State& state) {
  for (auto _ : state) {
    benchmark::DoNotOptimize(robot::VisionModel::from_file(paper_config().robot.vision));
  }
}
BENCHMARK(BM_VisionModelBuild)->Unit(benchmark::kMillisecond);

/// Vision::analyse alone on the recorded camera frames.
void BM_VisionAnalyse(benchmark::State& state) {
  const auto& frames = recorded_frames();
  robot::Vision vision(model());
  std::size_t i = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(vision.analyse(*frames[i].camera));
    i = (i + 1) % frames.size();
  }
}
BENCHMARK(BM_VisionAnalyse)->Unit(benchmark::kMicrosecond);

/// One Controller::step (vision, signals, dead reckoning, antigen, DCA,
/// behaviours) on the recorded frames, stamped on so time keeps rising.
void BM_ControllerCycle(benchmark::State& state) {
  const auto& frames = recorded_frames();
  robot::Controller controller(paper_config(), robot::Vision(model()), seed("behaviour"),
                               seed("dca"));
  std::size_t i = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(controller.step(frames[i]).command);
    i = (i + 1) % frames.size();
  }
}
BENCHMARK(BM_ControllerCycle)->Unit(benchmark::kMicrosecond);

/// One whole 600 s run: SimDevice + Controller, no recorder, no files; the
/// vision model is built once outside, as a sweep shares it.
void BM_FullRun600s(benchmark::State& state) {
  const config::Config& c = paper_config();
  const auto vision_model = model();
  for (auto _ : state) {
    const auto start = std::chrono::steady_clock::now();
    const std::clock_t cpu_start = std::clock();
    sim::SimDevice device(c, seed("world"));
    robot::Controller controller(c, robot::Vision(vision_model), seed("behaviour"), seed("dca"));
    std::size_t presentations = 0;
    device.activate();
    for (int k = 0; k < 6000; ++k) {
      const robot::SensorFrame frame = device.read();
      const robot::CycleRecord record = controller.step(frame);
      device.write(record.command);
      presentations += record.presentations.size();
    }
    device.deactivate();
    presentations += controller.finish(c.experiment.duration_s).size();
    const double wall_s =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    const double cpu_s = double(std::clock() - cpu_start) / CLOCKS_PER_SEC;
    state.counters["realtime_x"] = device.time_s() / wall_s;
    state.counters["realtime_cpu_x"] = device.time_s() / cpu_s;
    state.counters["presentations"] = double(presentations);
  }
}
BENCHMARK(BM_FullRun600s)->Unit(benchmark::kSecond)->Iterations(1);

}  // namespace
}  // namespace dcabot
