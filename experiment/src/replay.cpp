// Replays of a recorded run: the stream through a bare Classifier, or the raw
// sensors through a Controller; both feed the Recorder a run uses.
#include "dcabot/experiment/replay.hpp"

#include <fmt/format.h>

#include <cmath>
#include <opencv2/core/utility.hpp>

#include "dcabot/common/error.hpp"
#include "dcabot/common/files.hpp"
#include "dcabot/config/load.hpp"
#include "dcabot/robot/classifier.hpp"
#include "dcabot/robot/controller.hpp"
#include "dcabot/robot/vision.hpp"
#include "dcabot/robot_io/antigen.hpp"
#include "recorder.hpp"
#include "run_loop.hpp"
#include "stream_sensors.hpp"

namespace dcabot::experiment {
namespace fs = std::filesystem;

namespace {

void check_hash(const std::string& recorded, const config::Config& config, ReplayLevel level,
                const char* what) {
  if (stream_config_hash(config, level) == recorded) return;
  throw InputError(fmt::format(
      "the replay's configuration differs from the recording's in keys a {} replay cannot vary "
      "(only dca.*, analysis.*, robot.antigen.*, robot.vision.pamp_scale{} may change)",
      what, level == ReplayLevel::sensors ? ", robot.vision.*, robot.signals.*" : ""));
}

void check_length(const Stream& stream, const config::Config& config) {
  if (stream.records.size() != run_cycles(config))
    throw InputError(fmt::format("the stream holds {} cycles, a run of {} s has {}",
                                 stream.records.size(), config.experiment.duration_s,
                                 run_cycles(config)));
}

RunKey replay_key(const config::Config& config, const StreamHeader& header) {
  return {static_cast<int>(std::lround(config.dca.migration_median)), header.key.run};
}

/// The cycle a Controller would have recorded, rebuilt from the stream with
/// this configuration's antigen grid and PAMP scale (the same functions, so
/// unchanged keys give the very same numbers).
robot::CycleRecord cycle_record(const StreamRecord& s, std::uint64_t cycle,
                                const config::Config& c) {
  robot::CycleRecord r;
  r.cycle = cycle;
  r.t_s = s.t_s;
  r.area_px = s.area_px;
  r.pamp = robot::pamp_from_area(s.area_px, c.robot.vision.pamp_scale);
  r.danger = s.danger;
  r.safe = s.safe;
  r.v_mps = s.v_mps;
  r.omega_radps = s.omega_radps;
  r.copies = s.copies;
  r.x_m = s.dr_x_m;
  r.y_m = s.dr_y_m;
  r.heading_deg = s.dr_heading_deg;
  r.antigen = robot::antigen_id(c.robot.antigen, r.x_m, r.y_m, r.heading_deg);
  r.behaviour = static_cast<robot::BehaviourId>(s.behaviour);
  return r;
}

/// The simulator's pose recorded with cycle k (none from a real robot).
std::optional<config::Pose2> recorded_true_pose(const Stream& stream, std::uint64_t k) {
  if (!stream.header.ground_truth) return std::nullopt;
  const StreamRecord& s = stream.records.at(k);
  return config::Pose2{s.true_x_m, s.true_y_m, s.true_heading_deg};
}

StreamHeader output_header(const config::Config& config, const Stream& stream,
                           const RunSeeds& seeds) {
  StreamHeader h =
      stream_header(config, replay_key(config, stream.header), seeds, stream.header.ground_truth);
  h.collisions = stream.header.collisions;
  return h;
}

}  // namespace

RunSeeds replay_seeds(const config::Config& config, const StreamHeader& header,
                      std::optional<std::uint64_t> dca_seed) {
  RunSeeds seeds = header.seeds;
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

RunSummary replay_stream(const Stream& stream, const config::Config& config, const RunSeeds& seeds,
                         const fs::path& out, const analysis::TruthTable& truth) {
  check_hash(stream.header.config_hash, config, ReplayLevel::stream, "stream");
  check_length(stream, config);
  fs::create_directories(out);
  fs::remove(out / kRunDoneFile);
  robot::Classifier classifier(config.dca, seeds.dca);
  Recorder recorder(config, stream.header.ground_truth);
  for (std::uint64_t k = 0; k < stream.records.size(); ++k) {
    const StreamRecord& s = stream.records[k];
    robot::CycleRecord r = cycle_record(s, k, config);
    // As Controller::step: this cycle's signals and antigen, tagged with the cycle index.
    r.presentations =
        classifier.cycle(r.t_s, {r.pamp, r.danger, r.safe}, r.antigen, r.copies, r.cycle);
    recorder.cycle(r, recorded_true_pose(stream, k));
  }
  return finish_run(recorder, classifier.finish(config.experiment.duration_s), out, truth,
                    config::to_yaml(config), output_header(config, stream, seeds),
                    stream.records.size());
}

RunSummary replay_sensors(const fs::path& run_dir, const Stream& stream,
                          const config::Config& config, const RunSeeds& seeds, const fs::path& out,
                          const analysis::TruthTable& truth) {
  if (stream.header.sensors_hash.empty())
    throw InputError(run_dir.string() +
                     ": the run kept no raw sensors (dcabot run --record-sensors)");
  check_hash(stream.header.sensors_hash, config, ReplayLevel::sensors, "sensors");
  check_length(stream, config);
  cv::setNumThreads(1);
  RecordedDevice device(run_dir, stream.header.sensors_hash);
  fs::create_directories(out);
  fs::remove(out / kRunDoneFile);
  robot::Controller controller(config, seeds.behaviour, seeds.dca);
  Recorder recorder(config, stream.header.ground_truth);
  run_loop(device, controller, stream.records.size(),
           [&](const robot::SensorFrame&, const robot::CycleRecord& record) {
             recorder.cycle(record, recorded_true_pose(stream, record.cycle));
           });
  return finish_run(recorder, controller.finish(config.experiment.duration_s), out, truth,
                    config::to_yaml(config), output_header(config, stream, seeds),
                    stream.records.size());
}

RunSummary replay(const fs::path& run_dir, const fs::path& out, const ReplayOptions& options) {
  std::error_code ec;
  if (fs::equivalent(run_dir, out, ec))
    throw InputError(out.string() + ": a replay must not overwrite the run it replays");
  if (!fs::is_regular_file(run_dir / kRunDoneFile))
    throw InputError(run_dir.string() + ": not a complete run folder (no run.done)");
  const config::Config config = config::load_config(run_dir / "config.yaml", options.overrides);
  const Stream stream = read_stream(run_dir / kStreamFile);
  const RunSeeds seeds = replay_seeds(config, stream.header, options.dca_seed);
  const auto truth =
      analysis::compute_truth(config.scenario, config.robot.antigen, config.analysis);
  const bool sensors =
      options.source == ReplaySource::sensors ||
      (options.source == ReplaySource::automatic && !stream.header.sensors_hash.empty());
  return sensors ? replay_sensors(run_dir, stream, config, seeds, out, truth)
                 : replay_stream(stream, config, seeds, out, truth);
}

}  // namespace dcabot::experiment
