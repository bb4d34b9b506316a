#pragma once
// Whose run a folder holds: the stream header's fields against the
// configuration that recorded it, and the header and run.done against the
// run (cell and run index) the folder stands for. A copied or edited folder
// passes verify_run (its manifest is whole) but not these.
#include <filesystem>
#include <string>

#include "dcabot/config/spec.hpp"
#include "dcabot/experiment/cycle_stream.hpp"
#include "dcabot/experiment/run.hpp"

namespace dcabot::experiment {

/// Every header field that follows from `recorded` (the run folder's own
/// config.yaml): source, scenario, hashes, experiment_seed, median, period_s,
/// ground_truth, estimate, and seeds that are those of its run index (an
/// evaluation run's or a training run's). InputError naming `file` and the
/// field otherwise.
void check_stream_header(const StreamHeader& header, const config::Config& recorded,
                         const std::string& file);

/// Why `dir` (a folder verify_run accepts) does not hold run `key` of
/// `config`, naming the file and the field; "" when it does.
std::string run_identity_problem(const std::filesystem::path& dir, const config::Config& config,
                                 const RunKey& key);

}  // namespace dcabot::experiment
