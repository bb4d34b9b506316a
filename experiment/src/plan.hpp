#pragma once
// The planner: which runs of a study are simulated and which are replayed on
// a simulated run's stream, run by one pool of workers with one failure path.
// pairing independent: every run is simulated. auto (and paired): cells
// whose simulation is the same (Cell::world: they differ only in keys a
// stream replay varies) form a group; each group is simulated once per run
// index (or not at all when a complete folder of the group already holds that
// run's stream) and its other cells replay the stream with their own DCA
// seed. A replayed folder equals the folder a separate run_one would write.
#include <filesystem>
#include <vector>

#include "dcabot/experiment/design.hpp"
#include "dcabot/experiment/sweep.hpp"
#include "progress.hpp"

namespace dcabot::experiment {

struct PlanResult {
  std::vector<RunFailure> failures;
  int simulated{0};  ///< runs made by simulation
  int replayed{0};   ///< runs made by replaying a stream
};

/// Makes every job of `todo` into `dir`, `jobs` at a time. A failed
/// simulation fails the replays that needed its stream; nothing else.
PlanResult run_plan(const Design& design, const std::vector<Job>& todo,
                    const std::filesystem::path& dir, int jobs, Progress& progress);

}  // namespace dcabot::experiment
