#pragma once
// The sweep as a Slurm job array: array task I runs `dcabot sweep --shard I/N`
// into one shared output folder, and a merge job that depends on the whole
// array (afterany, so it runs even when a task failed; merge checks its inputs
// and fails loudly) builds the sweep-level results. Pure functions: the script
// text depends only on the spec, so it is unit-tested without Slurm.
#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "dcabot/config/spec.hpp"

namespace dcabot::cluster {

struct SlurmJobSpec {
  std::filesystem::path config_file;   ///< the sweep's experiments.yaml (absolute)
  std::filesystem::path out_dir;       ///< shared sweep folder (absolute)
  std::filesystem::path dcabot_exe;    ///< the dcabot executable, as the nodes see it (absolute)
  std::vector<std::string> overrides;  ///< `key=value` passed on as `--set` to every shard
  int tasks{1};                        ///< array tasks = shards
  int cpus_per_task{1};                ///< CPUs per array task, also the sweep's -j
  std::string partition;               ///< "" = the cluster's default partition
  std::string time_limit{"01:00:00"};  ///< per array task and for the merge, Slurm format
  std::string job_name{"dcabot"};      ///< jobs are named <job_name>-sweep / <job_name>-merge
};

/// Folder of the scripts and Slurm's logs inside the sweep folder.
std::filesystem::path slurm_dir(const SlurmJobSpec& spec);
std::filesystem::path sweep_script_path(const SlurmJobSpec& spec);
std::filesystem::path merge_script_path(const SlurmJobSpec& spec);

/// POSIX shell single-quoting: the text comes back as one word, unchanged.
std::string shell_quote(std::string_view text);

/// True for Slurm's time formats: M, M:S, H:M:S, D-H, D-H:M, D-H:M:S (minutes
/// and seconds below 60 after the first field, hours below 24 after a day),
/// and UNLIMITED / INFINITE.
bool is_valid_time_limit(std::string_view limit);

/// Throws InputError naming the field when the spec cannot make a valid script
/// (tasks or cpus below 1, bad time limit, relative paths, characters that
/// #SBATCH lines cannot carry).
void validate(const SlurmJobSpec& spec);

/// `--array=0-(N-1)`.
std::string array_option(int tasks);

/// `--dependency=afterany:<id>`: waits for every task of the array, whatever its end.
std::string dependency_option(std::uint64_t array_job_id);

/// The job array script (see the file comment); assumes validate(spec) passed.
std::string sweep_script(const SlurmJobSpec& spec);

/// The merge script, to be submitted with dependency_option(array job id).
std::string merge_script(const SlurmJobSpec& spec);

/// The job id from `sbatch --parsable` output: `12345` or `12345;cluster`,
/// surrounding white space allowed. Throws std::runtime_error otherwise.
std::uint64_t parse_job_id(std::string_view parsable_output);

/// Runs in the whole sweep: medians x runs per median.
int sweep_run_count(const config::Config& config);

}  // namespace dcabot::cluster
