#pragma once
// Record once, classify many times: the DCA and the analysis again on a run's
// recorded stream (stream.bin), or vision, signals and the DCA on its raw
// sensors (--record-sensors), with another configuration.
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "dcabot/analysis/truth.hpp"
#include "dcabot/config/spec.hpp"
#include "dcabot/experiment/run.hpp"
#include "dcabot/experiment/stream.hpp"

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
};

/// The seeds of a replay of `header`'s recording under `config`: world and
/// behaviour as recorded, the DCA's from (config's median, recorded run)
/// unless given. InputError for a non-integer median without a seed.
RunSeeds replay_seeds(const config::Config& config, const StreamHeader& header,
                      std::optional<std::uint64_t> dca_seed);

/// The stream replay: a bare robot::Classifier fed the recorded cycles (the
/// same order, inputs and origin tags as the Controller's), writing the same
/// files as run_one into `out`. InputError if `config` differs from the
/// recording's in anything a stream replay cannot vary (see ReplayLevel).
RunSummary replay_stream(const Stream& stream, const config::Config& config, const RunSeeds& seeds,
                         const std::filesystem::path& out, const analysis::TruthTable& truth);

/// The sensors replay: the recorded frames of `run_dir` through a Controller
/// (vision, signals, dead reckoning, DCA), writing the same files into `out`.
RunSummary replay_sensors(const std::filesystem::path& run_dir, const Stream& stream,
                          const config::Config& config, const RunSeeds& seeds,
                          const std::filesystem::path& out, const analysis::TruthTable& truth);

/// `dcabot replay`: loads run_dir/config.yaml with the overrides, picks the
/// source, computes the scenario's truth and replays into `out` (not run_dir).
RunSummary replay(const std::filesystem::path& run_dir, const std::filesystem::path& out,
                  const ReplayOptions& options);

}  // namespace dcabot::experiment
