// Replays of a recorded run: the stream through a bare classifier, or the raw
// sensors through a Controller; both go through the run loop into the
// Recorder a run uses.
#include "dcabot/replay/replay.hpp"

#include <fmt/format.h>

#include <cmath>
#include <iostream>

#include "dcabot/classify/make.hpp"
#include "dcabot/common/error.hpp"
#include "dcabot/common/files.hpp"
#include "dcabot/config/load.hpp"
#include "dcabot/record/own_files.hpp"
#include "dcabot/record/recorder.hpp"
#include "dcabot/record/run_done.hpp"
#include "dcabot/robot/controller.hpp"
#include "dcabot/run/run_loop.hpp"
#include "dcabot/stream/part_file.hpp"
#include "dcabot/stream/stream_sensors.hpp"
#include "dcabot/run/fleet_run.hpp"
#include "dcabot/tools/run_identity.hpp"
#include "replay_parts.hpp"

namespace dcabot::experiment {
namespace fs = std::filesystem;

using namespace detail;

fs::path recorded_stream(const fs::path& run_dir) {
  const fs::path whole = run_dir / kStreamFile;
  if (!fs::exists(whole) && fs::is_regular_file(part_path(whole))) return part_path(whole);
  return whole;
}

RunSeeds replay_seeds(const config::Config& config, const StreamHeader& header,
                      std::optional<std::uint64_t> dca_seed) {
  RunSeeds seeds = header.seeds;
  // A recording made with dead reckoning names no localisation seed: a sensors
  // replay with mcl takes the one a run of this key would have.
  if (!header.estimate)
    seeds.localisation = run_seeds(config, replay_key(config, header)).localisation;
  if (dca_seed) {
    seeds.dca = *dca_seed;
    return seeds;
  }
  const double median = config.dca.migration_median;
  if (median != std::round(median))
    throw InputError(
        fmt::format("dca.migration.median {} is not an integer: runs are keyed by "
                    "integer medians, so give the DCA seed (--dca-seed)",
                    median));
  seeds.dca = run_seeds(config, replay_key(config, header)).dca;
  return seeds;
}

RunSummary replay_stream(const RunModel& model, const config::Config& config,
                         const fs::path& stream_file, const RunSeeds& seeds, const fs::path& out,
                         bool partial, const classify::ClassifierModels* models) {
  const StreamInfo info = scan_stream(stream_file, partial);
  check_hash(info.header.config_hash, config, ReplayLevel::stream, "stream");
  check_length(stream_file, info, config, partial);
  std::optional<classify::ClassifierModels> own;  // before any output: a bad file leaves nothing
  if (!models) models = models_for(model, config);
  if (!models) models = &own.emplace(classify::ClassifierModels::load(config));
  check_not_trained_on(config, *models, seeds);
  prepare_output(out, config);
  CycleStreamReader reader(stream_file, partial);
  StreamDevice device(reader);
  const std::unique_ptr<classify::Classifier> classifier =
      classify::make_classifier(config, seeds.dca, *models);
  Recorder recorder(config, out, output_header(config, info.header, seeds), model.theory(config),
                    model.truth_epochs(config), model.event_truths(config));
  std::uint64_t cycle = 0;
  const CycleStep step = [&](const robot::SensorFrame&) {
    robot::CycleRecord r = stream_cycle(device.current(), cycle++, config.robot);
    // As Controller::step: this cycle's signals and antigen, tagged with the cycle index.
    classifier->cycle({r.t_s, {r.pamp, r.danger, r.safe}, r.antigen, r.copies, r.cycle},
                      r.presentations);
    return r;
  };
  run_loop(device, step, info.records,
           [&](const robot::SensorFrame& frame, const robot::CycleRecord& record) {
             recorder.cycle(frame, record);
           });
  std::vector<dca::Presentation> last;
  classifier->finish(partial ? info.last_t_s : config.experiment.duration_s, last);
  recorder.final_presentations(last);
  const Recording recording = recorder.finish(info.header.collisions, partial);
  return mark_run(out, model.theory(config), config, recording, info.header.collisions, seeds,
                  info.header.ground_truth, false,
                  partial ? std::optional(PartialRun{run_cycles(config)}) : std::nullopt);
}

RunSummary replay_sensors(const RunModel& model, const config::Config& config,
                          const fs::path& run_dir, const RunSeeds& seeds, const fs::path& out) {
  const fs::path stream_file = run_dir / kStreamFile;
  const StreamInfo info = scan_stream(stream_file, false);
  if (info.header.sensors_hash.empty())
    throw InputError(run_dir.string() +
                     ": the run kept no raw sensors (dcabot run --record-sensors)");
  check_hash(info.header.sensors_hash, config, ReplayLevel::sensors, "sensors");
  check_length(stream_file, info, config, false);
  RecordedDevice device(run_dir, info.header.sensors_hash);
  prepare_output(out, config);
  robot::Controller controller(config, model.vision(), seeds.behaviour, seeds.dca,
                               models_for(model, config), model.localisation_map(),
                               seeds.localisation);
  Recorder recorder(config, out, output_header(config, info.header, seeds), model.theory(config),
                    model.truth_epochs(config), model.event_truths(config));
  run_loop(device, controller_step(controller), info.records,
           [&](const robot::SensorFrame& frame, const robot::CycleRecord& record) {
             recorder.cycle(frame, record);
           });
  recorder.final_presentations(controller.finish(config.experiment.duration_s));
  const Recording recording = recorder.finish(info.header.collisions);
  return mark_run(out, model.theory(config), config, recording, info.header.collisions, seeds,
                  info.header.ground_truth, false);
}

namespace {

/// `dcabot replay` of a fleet run folder: its robots' streams (fleet_run.hpp).
RunSummary replay_fleet_run(const fs::path& run_dir, const fs::path& out,
                            const ReplayOptions& options, const config::Config& config) {
  if (options.partial || options.source == ReplaySource::sensors)
    throw InputError(run_dir.string() +
                     ": a fleet run replays from its robots' streams only (no --partial, no "
                     "--from sensors)");
  check_override_levels(options.overrides, ReplayLevel::stream);
  const StreamHeader header = CycleStreamReader(run_dir / robot_folder(0) / kStreamFile).header();
  RunSeeds seeds = run_seeds(config, replay_key(config, header));
  if (options.dca_seed) seeds.dca = *options.dca_seed;
  const DoneSeeds recorded = read_run_done(run_dir / kRunDoneFile).seeds;
  seeds.world = recorded.world;  // the world and paths as recorded
  seeds.behaviour = recorded.behaviour;
  const RunModel model(config, {.vision = false, .localisation = false});
  check_out_folder(out, config::to_yaml(model.config()), options.force,
                   options.log ? *options.log : std::cerr, "replay");
  fs::create_directories(out);
  const FolderLock lock(out, "replay");
  return replay_fleet_stream(model, model.config(), run_dir, seeds, out);
}

}  // namespace

RunSummary replay_run(const fs::path& run_dir, const fs::path& out, const ReplayOptions& options) {
  std::error_code ec;
  if (fs::equivalent(run_dir, out, ec))
    throw InputError(out.string() + ": a replay must not overwrite the run it replays");
  if (!options.partial) {
    if (const RunCheck check = verify_run(run_dir); !check)
      throw InputError(fmt::format(
          "{}: not a complete run folder ({}){}", run_dir.string(), check.problem,
          fs::exists(run_dir / kRunDoneFile) ? ""
                                             : "; an interrupted run's recording replays with "
                                               "--partial"));
  } else if (options.source == ReplaySource::sensors) {
    throw InputError("--partial replays the stream only (--from stream)");
  }
  if (!fs::is_regular_file(run_dir / "config.yaml"))
    throw InputError((run_dir / "config.yaml").string() + ": missing: not a run folder");
  const config::Config config = config::load_config(run_dir / "config.yaml", options.overrides);
  if (is_fleet(config)) return replay_fleet_run(run_dir, out, options, config);
  const fs::path stream_file = recorded_stream(run_dir);
  const StreamHeader header = CycleStreamReader(stream_file, options.partial).header();
  // The header against the folder's own config.yaml (without the replay's --set).
  check_stream_header(
      header, options.overrides.empty() ? config : config::load_config(run_dir / "config.yaml"),
      stream_file.string());
  const RunSeeds seeds = replay_seeds(config, header, options.dca_seed);
  const bool sensors =
      !options.partial &&
      (options.source == ReplaySource::sensors ||
       (options.source == ReplaySource::automatic && !header.sensors_hash.empty()));
  check_override_levels(options.overrides, sensors ? ReplayLevel::sensors : ReplayLevel::stream);
  const RunModel model(
      config, {.vision = sensors, .localisation = sensors});  // before any output folder exists
  check_out_folder(out, config::to_yaml(model.config()), options.force,
                   options.log ? *options.log : std::cerr, "replay");
  fs::create_directories(out);
  const FolderLock lock(out, "replay");
  return sensors ? replay_sensors(model, model.config(), run_dir, seeds, out)
                 : replay_stream(model, model.config(), stream_file, seeds, out, options.partial);
}

}  // namespace dcabot::experiment
