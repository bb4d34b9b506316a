#pragma once
// run.done (and run.partial): a run's counts and seeds, then the manifest of
// every file of the run, each with its size and FNV-1a 64, written last; and
// verify_run, which trusts a folder only when its files are the ones listed.
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "dcabot/analysis/theory.hpp"
#include "dcabot/config/spec.hpp"
#include "dcabot/record/recorder.hpp"
#include "dcabot/record/run_done_file.hpp"
#include "dcabot/stream/run_key.hpp"

namespace dcabot::experiment {

/// Written last: a run folder holding it (with a matching config.yaml) is
/// complete. It lists every other file of the run with its size and hash.
inline constexpr const char* kRunDoneFile = "run.done";
/// What `dcabot replay --partial` writes instead of run.done: the same
/// manifest, with `partial: true`; a sweep never takes such a folder for a run.
inline constexpr const char* kRunPartialFile = "run.partial";
/// A run that failed or was stopped leaves its error here (and no run.done).
inline constexpr const char* kErrorFile = "error.txt";

/// Whether a folder's files are the ones its run.done lists.
struct RunCheck {
  std::string problem;  ///< empty: whole and finished; else what is wrong, naming the file
  /// run.done is not one dcabot writes (read_run_done refused a line; the
  /// problem names its line and column): merge stops there (exit 2).
  bool malformed{false};
  explicit operator bool() const { return problem.empty(); }
};
/// Reads dir/run.done and checks that every file it lists is there with the
/// recorded size and FNV-1a 64, and that the files a run always writes are
/// listed. A missing, empty or unreadable run.done is a problem too.
RunCheck verify_run(const std::filesystem::path& dir);

/// True when dir holds a finished run (verify_run) whose config.yaml equals `config_yaml`.
bool run_complete(const std::filesystem::path& dir, const std::string& config_yaml);

struct RunSummary {
  std::uint64_t cycles{0};
  std::uint64_t presentations{0};
  std::uint64_t antigen_types{0};
  int collisions{0};
  std::optional<double> final_fp_rate;  ///< none when undefined (FP + TN = 0)
  std::optional<double> final_fn_rate;  ///< none when undefined (FN + TP = 0)
};

/// Reads the file in chunks (std::runtime_error if it cannot).
FileDigest digest_file(const std::filesystem::path& file);

/// Writes dir/`marker` (run.done or run.partial) atomically: `comment`, then
/// `done` (run_done_file.hpp) with its manifest: each of `files`, in that
/// order, with its digest.
void write_run_marker(const std::filesystem::path& dir, const char* marker,
                      const std::string& comment, RunDone done,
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

/// The end a run and a replay share, after the recorder finished (and scored):
/// writes run.done (a partial run: run.partial, `partial: true`) with the
/// recording's coverage (run_coverage.hpp; its area only with ground truth)
/// and the manifest of every file. Returns the run's summary.
RunSummary mark_run(const std::filesystem::path& dir, const analysis::TheoreticalModel& theory,
                    const config::Config& config, const Recording& recording, int collisions,
                    const RunSeeds& seeds, bool ground_truth, bool sensors,
                    const std::optional<PartialRun>& partial = std::nullopt);

}  // namespace dcabot::experiment
