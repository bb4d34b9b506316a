#pragma once
// Record once, classify many times: the DCA and the analysis again on a run's
// recorded stream (stream.bin), or vision, signals and the DCA on its raw
// sensors (--record-sensors), with another configuration; and the part of an
// interrupted run that was recorded (--partial).
#include <cstdint>
#include <filesystem>
#include <optional>
#include <ostream>
#include <string>
#include <vector>

#include "dcabot/config/spec.hpp"
#include "dcabot/run/model.hpp"
#include "dcabot/run/run.hpp"
#include "dcabot/stream/cycle_stream.hpp"

namespace dcabot::experiment {

enum class ReplaySource {
  automatic,  ///< the raw sensors when the run kept them, else the stream
  stream,     ///< stream.bin only: DCA, antigen, PAMP scale and analysis
  sensors,    ///< sensors.bin + camera.avi through the Controller, then the DCA
};

struct ReplayOptions {
  std::vector<std::string> overrides;  ///< --set key=value on top of RUN_DIR/config.yaml
  /// The DCA's seed; default: the one a run of the replay's median and the
  /// recorded run index has (run_seeds), so a replay at median M equals a
  /// paired run at M.
  std::optional<std::uint64_t> dca_seed;
  ReplaySource source{ReplaySource::automatic};
  /// An interrupted run (no run.done): replay the cycles its stream holds (up
  /// to its last whole block) and mark the output run.partial, `partial: true`.
  bool partial{false};
  /// Replace what --out holds that is not a run's file, or a complete run of
  /// another configuration (own_files.hpp); said in `log`.
  bool force{false};
  std::ostream* log{nullptr};  ///< nullptr: std::cerr
};

/// The seeds of a replay of `header`'s recording under `config`: world and
/// behaviour as recorded, the DCA's from (config's median, recorded run)
/// unless given. InputError for a non-integer median without a seed.
RunSeeds replay_seeds(const config::Config& config, const StreamHeader& header,
                      std::optional<std::uint64_t> dca_seed);

/// The stream replay: the recorded cycles of `stream_file` through the run
/// loop with a bare classify::Classifier of config.classifier.kind (the same
/// order, inputs and origin tags as the Controller's) and the run's Recorder,
/// writing the same files as run_one into `out`. `models`: the classifier's
/// loaded files (null: the model's when they are config's, else loaded here). `config` is the
/// replay's (the model's, or run_config of it) and must outlive the call. InputError if it differs
/// from the recording's in anything a stream replay cannot vary (see ReplayLevel), or if the stream
/// is damaged or (unless `partial`) not whole.
RunSummary replay_stream(const RunModel& model, const config::Config& config,
                         const std::filesystem::path& stream_file, const RunSeeds& seeds,
                         const std::filesystem::path& out, bool partial = false,
                         const classify::ClassifierModels* models = nullptr);

/// The stream replay of a fleet run folder (run/fleet_run.hpp): each robot's
/// recorded stream (run_dir/robotN/stream.bin) through its own classifier,
/// then the radio, the merged and fleet scores again, writing the same files
/// as the run into `out`. `config` is the fleet's (robots: list); `seeds` the
/// run's: robot i's DCA seed is robot_seeds(seeds, i)'s, its world and path
/// the recording's. InputError for a stream another configuration or run
/// recorded, and for other sharing keys when the routes followed them
/// (patrol.route coverage).
RunSummary replay_fleet_stream(const RunModel& model, const config::Config& config,
                               const std::filesystem::path& run_dir, const RunSeeds& seeds,
                               const std::filesystem::path& out);

/// The sensors replay: the recorded frames of `run_dir` through a Controller
/// (vision, signals, dead reckoning, DCA), writing the same files into `out`.
RunSummary replay_sensors(const RunModel& model, const config::Config& config,
                          const std::filesystem::path& run_dir, const RunSeeds& seeds,
                          const std::filesystem::path& out);

/// `dcabot replay`: checks run_dir (verify_run, or with `partial` a recording
/// cut short), loads run_dir/config.yaml with the overrides, builds the model,
/// picks the source and replays into `out` (not run_dir).
RunSummary replay_run(const std::filesystem::path& run_dir, const std::filesystem::path& out,
                      const ReplayOptions& options);

/// The recorded stream of a run folder: stream.bin, or stream.bin.part when
/// the run was killed before it could rename it.
std::filesystem::path recorded_stream(const std::filesystem::path& run_dir);

}  // namespace dcabot::experiment
