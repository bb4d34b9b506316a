#pragma once
// One run of the experiment: a device (simulated or real), the controller, and
// the recorder that writes the run folder (DESIGN.md section 6).
#include <cstdint>
#include <filesystem>
#include <functional>
#include <string>

#include "dcabot/analysis/truth.hpp"
#include "dcabot/config/spec.hpp"

namespace dcabot::experiment {

struct RunKey {
  int median{30};  ///< migration median (integer CSM units: folder M030)
  int run{0};      ///< run index within the median
  bool operator==(const RunKey&) const = default;
};

/// The seeds of one run, one per purpose, all derived from experiment.seed.
/// Independent pairing: each depends on (median, run). Paired: the world's
/// and behaviour's on the run index only, so every median sees the same path.
struct RunSeeds {
  std::uint64_t world{0};      ///< sensor noise, encoder errors
  std::uint64_t behaviour{0};  ///< wander's random turns
  std::uint64_t dca{0};        ///< thresholds and antigen assignment
  bool operator==(const RunSeeds&) const = default;
};
RunSeeds run_seeds(const config::Config& config, const RunKey& key);

/// The base configuration with dca.migration.median set to the run's median.
config::Config run_config(const config::Config& base, int median);

/// "M030/run0": a run's folder inside the sweep folder.
std::filesystem::path run_folder(const RunKey& key);

/// Written last: a run folder holding it (with a matching config.yaml) is complete.
inline constexpr const char* kRunDoneFile = "run.done";

/// True when dir holds a finished run whose config.yaml equals `config_yaml`.
bool run_complete(const std::filesystem::path& dir, const std::string& config_yaml);

struct RunSummary {
  std::uint64_t cycles{0};
  std::uint64_t presentations{0};
  std::uint64_t antigen_types{0};
  int collisions{0};
  double final_fp_rate{-1};  ///< -1 when undefined
  double final_fn_rate{-1};
};

struct RunHooks {
  /// Called after every simulated (or wall) second with the run's time.
  std::function<void(double t_s)> on_second;
  /// `dcabot run --record-sensors`: also keep the raw sensors (sensors.bin,
  /// camera.avi) so vision and signals can be replayed (experiment/STREAM-FORMAT.md).
  bool record_sensors{false};
};

/// Performs the run and writes config.yaml, signals.csv, trajectory.csv,
/// presentations.csv, mcav.csv, fpfn.csv, fpfn_truepose.csv, stream.bin and run.done
/// into `dir` (each written whole, run.done last). `truth` is the scenario's
/// theoretical model (compute_truth), shared by the runs of a sweep.
RunSummary run_one(const config::Config& base, const RunKey& key, const std::filesystem::path& dir,
                   const analysis::TruthTable& truth, const RunHooks& hooks = {});

}  // namespace dcabot::experiment
