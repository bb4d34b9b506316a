// One run: device -> controller -> recorder, cycle by cycle, then the files.
#include "dcabot/experiment/run.hpp"

#include <fmt/format.h>

#include <cmath>
#include <memory>
#include <opencv2/core/utility.hpp>
#include <optional>

#include "dcabot/common/files.hpp"
#include "dcabot/common/rng.hpp"
#include "dcabot/config/load.hpp"
#include "dcabot/robot/controller.hpp"
#include "dcabot/sim/sim_device.hpp"
#include "device.hpp"
#include "recorder.hpp"
#include "run_loop.hpp"
#include "stream_sensors.hpp"

namespace dcabot::experiment {
namespace fs = std::filesystem;

RunSeeds run_seeds(const config::Config& config, const RunKey& key) {
  const std::uint64_t base = config.experiment.seed;
  const auto median = static_cast<std::uint64_t>(key.median);
  const auto run = static_cast<std::uint64_t>(key.run);
  const bool paired = config.sweep.pairing == config::Pairing::paired;
  RunSeeds seeds;
  seeds.world =
      paired ? derive_seed(base, "world", {run}) : derive_seed(base, "world", {median, run});
  seeds.behaviour = paired ? derive_seed(base, "behaviour", {run})
                           : derive_seed(base, "behaviour", {median, run});
  seeds.dca = derive_seed(base, "dca", {median, run});
  return seeds;
}

config::Config run_config(const config::Config& base, int median) {
  config::Config c = base;
  c.dca.migration_median = median;
  return c;
}

fs::path run_folder(const RunKey& key) {
  return fs::path(fmt::format("M{:03d}", key.median)) / fmt::format("run{}", key.run);
}

bool run_complete(const fs::path& dir, const std::string& config_yaml) {
  std::error_code ec;
  if (!fs::is_regular_file(dir / kRunDoneFile, ec) || !fs::is_regular_file(dir / "config.yaml", ec))
    return false;
  try {
    return read_file(dir / "config.yaml") == config_yaml;
  } catch (const std::exception&) {
    return false;
  }
}

std::uint64_t run_cycles(const config::Config& c) {
  const double period_s = 1.0 / c.robot.controller.rate_hz;
  return static_cast<std::uint64_t>(std::llround(c.experiment.duration_s / period_s));
}

RunSummary run_one(const config::Config& base, const RunKey& key, const fs::path& dir,
                   const analysis::TruthTable& truth, const RunHooks& hooks) {
  cv::setNumThreads(1);  // parallel runs, not parallel pixels
  const config::Config c = run_config(base, key.median);
  const RunSeeds seeds = run_seeds(c, key);
  fs::create_directories(dir);
  fs::remove(dir / kRunDoneFile);

  DeviceHandle handle = make_device(c, seeds.world);
  robot::Controller controller(c, seeds.behaviour, seeds.dca);
  Recorder recorder(c, handle.sim != nullptr);
  std::optional<SensorRecorder> sensors;
  if (hooks.record_sensors) sensors.emplace(dir);
  const std::uint64_t cycles = run_cycles(c);
  run_loop(
      *handle.device, controller, cycles,
      [&](const robot::SensorFrame& frame, const robot::CycleRecord& record) {
        if (sensors) sensors->frame(frame);
        recorder.cycle(record, frame.true_pose);
      },
      hooks.on_second);

  StreamHeader header = stream_header(c, key, seeds, handle.sim != nullptr);
  header.collisions = handle.sim ? handle.sim->collision_count() : 0;
  if (sensors) header.sensors_hash = sensors->finish(stream_config_hash(c, ReplayLevel::sensors));
  return finish_run(recorder, controller.finish(c.experiment.duration_s), dir, truth,
                    config::to_yaml(c), header, cycles);
}

}  // namespace dcabot::experiment
