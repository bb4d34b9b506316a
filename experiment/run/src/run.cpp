// One run: device -> controller -> recorder (which scores as it records), cycle by cycle.
#include "dcabot/run/run.hpp"

#include <fmt/format.h>

#include <cmath>
#include <memory>
#include <optional>

#include "dcabot/classify/mlp.hpp"
#include "dcabot/common/files.hpp"
#include "dcabot/common/rng.hpp"
#include "dcabot/config/load.hpp"
#include "dcabot/config/locations.hpp"
#include "dcabot/record/recorder.hpp"
#include "dcabot/record/run_done.hpp"
#include "dcabot/robot/controller.hpp"
#include "dcabot/run/device.hpp"
#include "dcabot/run/fleet_run.hpp"
#include "dcabot/run/model.hpp"
#include "dcabot/run/run_loop.hpp"
#include "dcabot/sim/sim_device.hpp"
#include "dcabot/stream/camera_jpeg.hpp"
#include "dcabot/stream/stream_sensors.hpp"

namespace dcabot::experiment {
namespace fs = std::filesystem;

RunSeeds run_seeds(const config::Config& config, const RunKey& key) {
  const std::uint64_t base = config.experiment.seed;
  const auto median = static_cast<std::uint64_t>(key.median);
  const auto run = static_cast<std::uint64_t>(key.run);
  const bool paired = config.sweep.pairing != config::Pairing::independent;
  RunSeeds seeds;
  seeds.world =
      paired ? derive_seed(base, "world", {run}) : derive_seed(base, "world", {median, run});
  seeds.behaviour = paired ? derive_seed(base, "behaviour", {run})
                           : derive_seed(base, "behaviour", {median, run});
  seeds.dca = derive_seed(base, "dca", {median, run});
  // Its own stream: the world's and the DCA's draws do not move with the method.
  seeds.localisation = paired ? derive_seed(base, "localisation", {run})
                              : derive_seed(base, "localisation", {median, run});
  return seeds;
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

void check_not_trained_on(const config::Config& config, const classify::ClassifierModels& models,
                          const RunSeeds& seeds) {
  check_not_trained_on(config, models.mlp ? &*models.mlp : nullptr, seeds);
  if (!models.normal) return;
  const auto& trained = models.normal->training_seeds();
  if (std::find(trained.begin(), trained.end(), seeds.world) != trained.end())
    throw config::located_error(
        config, "robot.pamp.model",
        fmt::format("the model of normal was trained on this run's world (seed {}): not an "
                    "evaluation",
                    seeds.world));
}

config::Config run_config(const config::Config& base, int median) {
  config::Config c = base;
  c.dca.migration_median = median;
  return c;
}

fs::path run_folder(const RunKey& key) {
  return fs::path(fmt::format("M{:03d}", key.median)) / fmt::format("run{}", key.run);
}

namespace {

/// The recording of a run that is going or was cut short: the files and the stop.
RunSummary record(const RunModel& model, const config::Config& c, const RunKey& key,
                  const fs::path& dir, const RunOptions& options, const RunHooks& hooks) {
  const RunSeeds seeds = options.seeds ? *options.seeds : run_seeds(c, key);
  std::optional<classify::ClassifierModels> own;  // c's classifier files, unless the model has them
  const classify::ClassifierModels* models = model.classifier_models(c);
  if (!models) models = &own.emplace(classify::ClassifierModels::load(c));
  check_not_trained_on(c, *models, seeds);
  DeviceHandle handle = make_device(c, seeds.world);
  robot::Controller controller(c, model.vision(), seeds.behaviour, seeds.dca, models,
                               model.localisation_map(), seeds.localisation);
  StreamHeader header = stream_header(c, key, seeds, handle.sim != nullptr);
  std::optional<SensorRecorder> sensors;
  if (options.record_sensors) {
    header.sensors_hash = stream_config_hash(c, ReplayLevel::sensors);
    sensors.emplace(dir, header.sensors_hash);
  }
  std::optional<JpegRecorder> jpegs;
  if (options.record_camera) jpegs.emplace(dir);
  Recorder recorder(c, dir, header, model.theory(c), model.truth_epochs(c), model.event_truths(c));
  const std::uint64_t cycles = run_cycles(c);
  try {
    run_loop(
        *handle.device, controller_step(controller), cycles,
        [&](const robot::SensorFrame& frame, const robot::CycleRecord& record) {
          if (sensors) sensors->frame(frame);
          if (jpegs && frame.camera) jpegs->image(*frame.camera);
          recorder.cycle(frame, record);
        },
        hooks);
  } catch (const std::exception& e) {
    if (sensors) sensors->abandon();
    if (jpegs) jpegs->abandon();
    recorder.abandon();
    write_error(dir, e.what(), recorder.recording(), cycles);
    throw;
  }
  recorder.final_presentations(controller.finish(c.experiment.duration_s));
  const int collisions = handle.sim ? handle.sim->collision_count() : 0;
  Recording recording = recorder.finish(collisions);
  recording.device = device_done(handle);
  if (sensors) sensors->finish();
  if (jpegs) jpegs->finish();
  return mark_run(dir, model.theory(c), c, recording, collisions, seeds, header.ground_truth,
                  options.record_sensors);
}

}  // namespace

RunSummary run_one(const RunModel& model, const RunKey& key, const fs::path& dir,
                   const RunOptions& options, const RunHooks& hooks) {
  return run_one(model, run_config(model.config(), key.median), key, dir, options, hooks);
}

RunSummary run_one(const RunModel& model, const config::Config& c, const RunKey& key,
                   const fs::path& dir, const RunOptions& options, const RunHooks& hooks) {
  fs::create_directories(dir);
  clear_run_folder(dir);
  write_file_atomic(dir / "config.yaml", config::to_yaml(c));  // first: a cut run keeps it
  try {
    if (is_fleet(c)) return run_fleet(model, c, key, dir, options, hooks);
    return record(model, c, key, dir, options, hooks);
  } catch (const std::exception& e) {
    if (!fs::exists(dir / kErrorFile)) write_error(dir, e.what(), {}, run_cycles(c));
    throw;
  }
}

}  // namespace dcabot::experiment
