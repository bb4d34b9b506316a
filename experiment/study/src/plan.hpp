#pragma once
// The planner: which runs of a study are simulated and which are replayed on
// a simulated run's stream, run by one pool of workers (processes, or
// threads) with one failure path whatever the pairing.
// pairing independent: every run is simulated. auto (and paired): cells
// whose simulation is the same (Cell::world: they differ only in keys a
// stream replay varies) form a group; each group is simulated once per run
// index (or not at all when a complete folder of the group already holds that
// run's stream) and its other cells replay the stream with their own DCA
// seed. A replayed folder equals the folder a separate run_one would write.
// The simulations go first; the replays follow once every stream is made.
#include <filesystem>
#include <ostream>
#include <vector>

#include "dcabot/study/design.hpp"
#include "dcabot/study/sweep.hpp"

namespace dcabot::experiment {

struct PlanResult {
  std::vector<RunFailure> failures;  ///< in job order
  int simulated{0};                  ///< runs made by simulation (or tried)
  int replayed{0};                   ///< runs made by replaying a stream (or tried)
};

/// Where the progress goes; the Progress is made after the worker processes are forked.
struct ProgressSpec {
  std::ostream* out{nullptr};  ///< nullptr: nowhere
  bool bar{false};
};

/// Makes every job of `todo` into `dir`, `jobs` at a time. A failed
/// simulation fails the replays that needed its stream; nothing else.
PlanResult run_plan(const Design& design, const std::vector<Job>& todo,
                    const std::filesystem::path& dir, int jobs, Workers workers,
                    const ProgressSpec& progress = {});

}  // namespace dcabot::experiment
