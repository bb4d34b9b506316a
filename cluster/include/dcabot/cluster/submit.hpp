#pragma once
// The thin layer that talks to Slurm: runs sbatch (found on PATH, or a given
// program) with posix_spawn, captures its standard output, passes its standard
// error through.
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "dcabot/cluster/sbatch.hpp"

namespace dcabot::cluster {

struct ProcessResult {
  int exit_code{0};    ///< the program's exit status, or 128 + signal number
  std::string output;  ///< everything it wrote to standard output
};

/// Runs argv[0] (searched on PATH) with the given arguments and waits for it.
/// Throws std::runtime_error if it cannot be started.
ProcessResult run_process(const std::vector<std::string>& argv);

/// argv of the two submissions.
std::vector<std::string> sweep_submit_command(const std::string& sbatch,
                                              const std::filesystem::path& script);
std::vector<std::string> merge_submit_command(const std::string& sbatch,
                                              const std::filesystem::path& script,
                                              std::uint64_t array_job_id);

struct SubmittedJobs {
  std::uint64_t array_job_id{0};  ///< the sweep's job array
  std::uint64_t merge_job_id{0};  ///< the merge job, afterany the array
};

/// Submits sweep_script_path(spec), then merge_script_path(spec) depending on
/// it. Both scripts must already be written. Throws std::runtime_error when an
/// sbatch fails; if only the merge failed, the message names the queued array.
SubmittedJobs submit(const SlurmJobSpec& spec, const std::string& sbatch = "sbatch");

}  // namespace dcabot::cluster
