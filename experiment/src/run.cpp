// One run: device -> controller -> recorder, cycle by cycle, then the files.
#include "dcabot/experiment/run.hpp"

#include <fmt/format.h>

#include <bit>
#include <cmath>
#include <memory>
#include <opencv2/core/utility.hpp>

#include "dcabot/analysis/fpfn.hpp"
#include "dcabot/common/files.hpp"
#include "dcabot/common/rng.hpp"
#include "dcabot/config/load.hpp"
#include "dcabot/p3dx/p3dx_device.hpp"
#include "dcabot/robot/antigen.hpp"
#include "dcabot/robot/controller.hpp"
#include "dcabot/sim/sim_device.hpp"
#include "recorder.hpp"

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

namespace {

struct DeviceHandle {
  std::unique_ptr<robot::Device> device;
  const sim::SimDevice* sim{nullptr};  ///< ground truth, when simulated
};

DeviceHandle make_device(const config::Config& c, const RunSeeds& seeds) {
  DeviceHandle handle;
  if (c.device == config::DeviceKind::sim) {
    auto device = std::make_unique<sim::SimDevice>(c, seeds.world);
    handle.sim = device.get();
    handle.device = std::move(device);
  } else {
    handle.device = std::make_unique<p3dx::P3dxDevice>(c);
  }
  return handle;
}

/// Stops the robot however the run ends (a real robot must never keep moving).
struct StopGuard {
  robot::Device& device;
  ~StopGuard() {
    try {
      device.stop();
    } catch (...) {  // nothing more can be done while unwinding
    }
  }
};

}  // namespace

RunSummary run_one(const config::Config& base, const RunKey& key, const fs::path& dir,
                   const analysis::TruthTable& truth, const RunHooks& hooks) {
  cv::setNumThreads(1);  // parallel runs, not parallel pixels
  const config::Config c = run_config(base, key.median);
  const RunSeeds seeds = run_seeds(c, key);
  const std::string config_yaml = config::to_yaml(c);
  fs::create_directories(dir);
  fs::remove(dir / kRunDoneFile);

  DeviceHandle handle = make_device(c, seeds);
  StopGuard guard{*handle.device};
  robot::Controller controller(c, seeds.behaviour, seeds.dca);
  Recorder recorder(c, handle.sim != nullptr);

  const double period_s = 1.0 / c.robot.controller.rate_hz;
  const auto cycles = static_cast<std::uint64_t>(std::llround(c.experiment.duration_s / period_s));
  double next_second_s = 1.0;
  for (std::uint64_t k = 0; k < cycles; ++k) {
    const robot::SensorFrame frame = handle.device->read();
    const robot::DriveCommand command = controller.step(frame);
    handle.device->write(command);
    const config::Pose2 truth_pose = handle.sim ? handle.sim->true_pose() : config::Pose2{};
    recorder.cycle(controller.last_cycle(), handle.sim ? &truth_pose : nullptr);
    if (controller.mcav_report_due()) recorder.mcav_snapshot(frame.stamp_s, controller.mcav());
    if (hooks.on_second && frame.stamp_s + 1e-9 >= next_second_s) {
      hooks.on_second(frame.stamp_s);
      next_second_s += 1.0;
    }
  }
  handle.device->stop();
  recorder.final_presentations(controller.finish(c.experiment.duration_s));

  RunSummary summary = recorder.write(dir, truth, config_yaml);
  summary.cycles = cycles;
  summary.collisions = handle.sim ? handle.sim->collision_count() : 0;
  write_file_atomic(dir / kRunDoneFile, recorder.done_text(summary, seeds));
  return summary;
}

}  // namespace dcabot::experiment
