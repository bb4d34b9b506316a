#pragma once
// The sweep of a study (design.hpp; the paper's section 4 is its one-factor
// case): every cell x run, N at a time, simulated or replayed as the planner
// says, resumable, and reproducible whatever N is; shards for clusters.
#include <filesystem>
#include <optional>
#include <ostream>
#include <string>
#include <vector>

#include "dcabot/config/spec.hpp"
#include "dcabot/experiment/design.hpp"
#include "dcabot/experiment/model.hpp"
#include "dcabot/experiment/run.hpp"

namespace dcabot::experiment {

/// Shard `index` of `count` (0-based) runs every run k of the list with k mod count == index.
struct Shard {
  int index{0};
  int count{1};
};
/// Parses "I/N"; InputError when malformed or I >= N.
Shard parse_shard(const std::string& text);

/// Medians ascending, then run indices ascending.
std::vector<RunKey> run_list(const config::Config& config);
std::vector<RunKey> shard_runs(const std::vector<RunKey>& runs, const Shard& shard);
/// Job k of the list (job_list order) belongs to shard k mod count.
std::vector<Job> shard_jobs(const std::vector<Job>& jobs, const Shard& shard);

enum class ProgressStyle { automatic, bar, lines, quiet };

/// What runs an independent sweep's runs side by side. Processes by default:
/// llvmpipe renders the GL contexts of one process one at a time.
enum class Workers { processes, threads };

/// The default bound on a study's cells x runs (SweepOptions::max_runs,
/// sweep --max-runs): beyond it a design is refused before it is expanded.
inline constexpr double kDefaultMaxRuns = 10000;

struct SweepOptions {
  std::filesystem::path out;         ///< sweep folder; empty: experiment.output
  double max_runs{kDefaultMaxRuns};  ///< cells x runs allowed
  int jobs{0};                       ///< runs at a time; 0: the number of cores
  Workers workers{Workers::processes};
  /// allow a folder made with a different configuration, and remove what is
  /// not dcabot's in its run folders (said in `log`)
  bool force{false};
  std::optional<Shard> shard;
  bool figures{true};  ///< draw figures at the end (needs gnuplot)
  ProgressStyle progress{ProgressStyle::automatic};
  std::ostream* log{nullptr};  ///< progress and messages; nullptr: std::cerr
};

struct RunFailure {
  RunKey key;
  std::filesystem::path folder;  ///< relative to the sweep folder: "M030/run2"
  std::string error;
};

struct SweepResult {
  std::filesystem::path dir;
  int ran{0};
  int skipped{0};    ///< complete already
  int simulated{0};  ///< of the runs made, how many were simulated (the others replayed)
  std::vector<RunFailure> failures;
};

/// Runs the sweep (or its shard) into the folder, then, unless sharded,
/// writes truth.csv, the aggregate CSVs and the figures. The model is built
/// once, before any folder is made. A complete run (verify_run, same
/// configuration) is skipped, one whose files differ from its run.done is
/// redone. One failed run is reported and does not stop the others.
SweepResult sweep(const config::Config& config, const SweepOptions& options);

struct MergeResult {
  std::vector<RunKey> missing;  ///< runs without a complete, verified folder
};

/// Builds the sweep-level CSVs, figures and report.md from the complete run
/// folders of `dir` (each checked by verify_run: one that fails is named in
/// `log` and left out); lists missing runs. The design is the sweep's, or else
/// rebuilt from the sweep's config.yaml, or from the first complete run
/// folder (a one-factor sweep of medians). A top-level file dcabot did not
/// write (not in sweep.files) is refused unless `force` (own_files.hpp); the
/// files written are listed in sweep.files. Without `design` (merge, plot) it
/// takes the folder's lock (FolderLock); sweep() holds it already.
MergeResult merge(const std::filesystem::path& dir, bool figures, std::ostream& log,
                  const Design* design = nullptr, bool force = false);

}  // namespace dcabot::experiment
