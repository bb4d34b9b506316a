#pragma once
// One run of the experiment: a device (simulated or real), the controller, and
// the recorder that writes and scores the run folder as the run goes
// (DESIGN.md section 6).
#include <cstdint>
#include <filesystem>
#include <functional>
#include <optional>
#include <stdexcept>
#include <string>

#include "dcabot/config/spec.hpp"
#include "dcabot/record/run_done.hpp"
#include "dcabot/stream/run_key.hpp"

namespace dcabot::classify {
class MlpModel;
struct ClassifierModels;
}  // namespace dcabot::classify

namespace dcabot::experiment {

class RunModel;

/// Independent pairing: each seed depends on (median, run). Paired: the
/// world's and behaviour's on the run index only.
RunSeeds run_seeds(const config::Config& config, const RunKey& key);

/// InputError when kind mlp's network was trained on `seeds`' world: its
/// score would not be an evaluation (a run and a replay check it first).
void check_not_trained_on(const config::Config& config, const classify::MlpModel* model,
                          const RunSeeds& seeds);

/// The same for the MLP and the model of normal (robot.pamp.model) of `models`.
void check_not_trained_on(const config::Config& config, const classify::ClassifierModels& models,
                          const RunSeeds& seeds);

/// The base configuration with dca.migration.median set to the run's median.
config::Config run_config(const config::Config& base, int median);

/// "M030/run0": a run's folder inside the sweep folder.
std::filesystem::path run_folder(const RunKey& key);

struct RunOptions {
  /// `dcabot run --record-sensors`: also keep the raw sensors (sensors.bin,
  /// camera.avi) so vision and signals can be replayed (experiment/stream/STREAM-FORMAT.md).
  bool record_sensors{false};
  /// `dcabot run --record-camera`: also keep every camera image as a JPEG
  /// (camera.mjpeg and its index camera_frames.csv; experiment/stream camera_jpeg.hpp).
  bool record_camera{false};
  /// The run's seeds instead of run_seeds(config, key) (training runs: train.hpp).
  std::optional<RunSeeds> seeds;
};

struct RunHooks {
  /// Called after every simulated (or wall) second with the run's time.
  std::function<void(double t_s)> on_second;
  /// Polled once a cycle; true stops the run (RunStopped), keeping what it recorded.
  std::function<bool()> stop_requested;
  /// Called once the control loop has ended, however it ended, after the
  /// device was deactivated (the robot is stopped): the run's analysis follows.
  std::function<void()> on_loop_end;
};

/// The run was stopped before its end (a signal); its folder keeps the recording.
class RunStopped : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Performs the run of `key` with the model's configuration (its median
/// replaced) into `dir`: config.yaml first, then signals.csv,
/// trajectory.csv, presentations.csv, mcav.csv and stream.bin written as the
/// run goes (NAME.part until the end, flushed at least once a second of run
/// time), fpfn.csv and fpfn_truepose.csv scored from the presentations as
/// they come, then run.done. On an error or a stop the recording so far keeps its final
/// names, error.txt says what happened, there is no run.done, and the
/// exception goes on.
RunSummary run_one(const RunModel& model, const RunKey& key, const std::filesystem::path& dir,
                   const RunOptions& options = {}, const RunHooks& hooks = {});
/// The same with the run's whole configuration given (a study's cell): the
/// model must have been built from a configuration with the same scenario,
/// antigen grid, vision and analysis.
RunSummary run_one(const RunModel& model, const config::Config& config, const RunKey& key,
                   const std::filesystem::path& dir, const RunOptions& options = {},
                   const RunHooks& hooks = {});

}  // namespace dcabot::experiment
