#pragma once
// Paired sweeps (sweep.pairing: paired): each run index is simulated once and
// every median is classified on that same recorded stream with its own DCA
// seed; the folders equal those of separate run_one calls with those seeds.
#include <cstdint>
#include <filesystem>
#include <vector>

#include "dcabot/config/spec.hpp"
#include "dcabot/experiment/model.hpp"
#include "dcabot/experiment/run.hpp"
#include "dcabot/experiment/sweep.hpp"
#include "progress.hpp"

namespace dcabot::experiment {

struct PairedResult {
  std::vector<RunFailure> failures;
  int simulated{0};  ///< run indices simulated (the others replayed a complete folder's stream)
  int replayed{0};   ///< runs made by replaying a stream
};

/// Makes every run of `todo` in `dir` (folders as run_one writes them) from the
/// sweep's model (its configuration is the sweep's base), `jobs`
/// at a time: first one simulation per run index that has no complete folder
/// to take the stream from, then a stream replay for every other median.
/// One failure is reported and spoils nothing else (a failed simulation fails
/// its run index's medians).
PairedResult run_paired(const RunModel& model, const std::vector<RunKey>& todo,
                        const std::filesystem::path& dir, int jobs, Progress& progress);

}  // namespace dcabot::experiment
