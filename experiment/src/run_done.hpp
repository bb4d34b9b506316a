#pragma once
// run.done (and run.partial): a run's counts and seeds, then the manifest of
// every file of the run, each with its size and FNV-1a 64, written last.
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "dcabot/analysis/theory.hpp"
#include "dcabot/config/spec.hpp"
#include "dcabot/experiment/run.hpp"
#include "recorder.hpp"

namespace dcabot::experiment {

struct FileDigest {
  std::uint64_t bytes{0};
  std::uint64_t fnv1a64{0};
};
/// Reads the file in chunks (std::runtime_error if it cannot).
FileDigest digest_file(const std::filesystem::path& file);

/// Writes dir/`marker` (run.done or run.partial) atomically: `head`, then
/// `files:` and one line per file of `files` (in that order) with its digest.
void write_run_marker(const std::filesystem::path& dir, const char* marker, const std::string& head,
                      const std::vector<std::string>& files);

/// Removes what an earlier run left in `dir`: each file a run writes (and its
/// NAME.part and NAME.tmp), run.done, run.partial and error.txt: the files
/// own_run_file names, and nothing else.
void clear_run_folder(const std::filesystem::path& dir);

/// dir/error.txt: `what`, and how much of the planned cycles was recorded.
void write_error(const std::filesystem::path& dir, const std::string& what,
                 const Recording& recorded, std::uint64_t planned_cycles);

/// A replay of a recording that was cut short (replay --partial).
struct PartialRun {
  std::uint64_t planned_cycles{0};  ///< cycles of the configured duration
};

/// The end a run and a replay share, after the recorder finished: scores
/// presentations.csv into fpfn.csv (and fpfn_truepose.csv with ground truth)
/// up to the configured duration (a partial run: up to its last cycle), then
/// writes run.done (a partial run: run.partial, `partial: true`) with the
/// recording's coverage (run_coverage.hpp; its area only with ground truth)
/// and the manifest of every file. Returns the run's summary.
RunSummary score_and_mark(const std::filesystem::path& dir,
                          const analysis::TheoreticalModel& theory, const config::Config& config,
                          const Recording& recording, int collisions, const RunSeeds& seeds,
                          bool ground_truth, bool sensors,
                          const std::optional<PartialRun>& partial = std::nullopt);

}  // namespace dcabot::experiment
