// The sweep: the run list, its shards, a pool of workers, resume and refusal
// to mix configurations; the sweep-level results come from merge().
#include "dcabot/study/sweep.hpp"

#include <fmt/format.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <charconv>
#include <chrono>
#include <iostream>
#include <mutex>
#include <thread>

#include "dcabot/analysis/fpfn.hpp"
#include "dcabot/common/error.hpp"
#include "dcabot/common/files.hpp"
#include "dcabot/config/load.hpp"
#include "dcabot/record/own_files.hpp"
#include "dcabot/run/model.hpp"
#include "dcabot/study/top_files.hpp"
#include "dcabot/tools/run_identity.hpp"
#include "plan.hpp"

namespace dcabot::experiment {
namespace fs = std::filesystem;

Shard parse_shard(const std::string& text) {
  const auto slash = text.find('/');
  Shard s;
  auto number = [&](std::string_view part, int& out) {
    const auto [ptr, ec] = std::from_chars(part.data(), part.data() + part.size(), out);
    return ec == std::errc() && ptr == part.data() + part.size();
  };
  if (slash == std::string::npos || !number(std::string_view(text).substr(0, slash), s.index) ||
      !number(std::string_view(text).substr(slash + 1), s.count) || s.count < 1 || s.index < 0 ||
      s.index >= s.count)
    throw InputError(fmt::format("--shard {}: expected I/N with 0 <= I < N", text));
  return s;
}

std::vector<RunKey> run_list(const config::Config& config) {
  std::vector<int> medians;
  for (double m : config.experiment.medians) medians.push_back(static_cast<int>(m));
  std::sort(medians.begin(), medians.end());
  std::vector<RunKey> runs;
  for (int m : medians)
    for (int r = 0; r < config.experiment.runs_per_median; ++r) runs.push_back({m, r});
  return runs;
}

std::vector<RunKey> shard_runs(const std::vector<RunKey>& runs, const Shard& shard) {
  std::vector<RunKey> out;
  for (std::size_t k = 0; k < runs.size(); ++k)
    if (static_cast<int>(k % static_cast<std::size_t>(shard.count)) == shard.index)
      out.push_back(runs[k]);
  return out;
}

std::vector<Job> shard_jobs(const std::vector<Job>& jobs, const Shard& shard) {
  std::vector<Job> out;
  for (std::size_t k = 0; k < jobs.size(); ++k)
    if (static_cast<int>(k % static_cast<std::size_t>(shard.count)) == shard.index)
      out.push_back(jobs[k]);
  return out;
}

namespace {

/// Runs whose folder is complete are skipped; one whose files are not those
/// its run.done lists is redone (and said so); a folder holding another
/// configuration's complete run, or anything that is not a run's file, is
/// refused unless forced (own_files.hpp); a symbolic link on the way always is.
std::vector<Job> jobs_to_do(const Design& design, const std::vector<Job>& jobs, const fs::path& dir,
                            bool force, int& skipped, std::ostream& log) {
  std::vector<Job> todo;
  for (const Job& job : jobs) {
    const fs::path folder = job_folder(design, job);
    const fs::path run_dir = dir / folder;
    refuse_links(dir, folder);
    std::error_code ec;
    if (fs::is_directory(run_dir, ec) && fs::exists(run_dir / kRunDoneFile)) {
      if (const RunCheck check = verify_run(run_dir); !check) {
        log << fmt::format("sweep: {}: {}: redoing the run\n", folder.generic_string(),
                           check.problem);
      } else if (read_file(run_dir / "config.yaml") ==
                 config::to_yaml(design.cells[job.cell].config)) {
        const std::string copied =
            run_identity_problem(run_dir, design.cells[job.cell].config, job_key(design, job));
        if (copied.empty()) {
          ++skipped;
          continue;
        }
        if (!force) throw InputError(copied + "; move the folder away, or --force to redo the run");
        log << fmt::format("sweep: {}: {}: redoing the run (--force)\n", folder.generic_string(),
                           copied);
      } else if (!force) {
        throw InputError(fmt::format(
            "{}: holds a complete run made with a different configuration; use another --out, "
            "or --force to replace it",
            (run_dir / "config.yaml").string()));
      }
    }
    check_run_folder(dir, folder, force, log, "sweep");
    todo.push_back(job);
  }
  return todo;
}

void check_sweep_config(const fs::path& dir, const std::string& yaml, bool force) {
  const fs::path file = dir / "config.yaml";
  if (!force && fs::is_regular_file(file) && read_file(file) != yaml)
    throw InputError(fmt::format(
        "{}: this folder holds results of a different configuration; use another --out, or "
        "--force to mix them",
        file.string()));
}

}  // namespace

/// The configuration a sweep folder records: the base with the first median
/// (so merge() can rebuild a sweep of medians from any run folder's
/// config.yaml) and the study, if any.
config::Config sweep_base(const config::Config& config) {
  const auto runs = run_list(config);
  return run_config(config, runs.empty() ? 0 : runs.front().median);
}

SweepResult sweep(const config::Config& input, const SweepOptions& options) {
  const config::Config base = sweep_base(input);
  if (const double runs = config::study_runs(base); runs > options.max_runs)
    throw InputError(fmt::format(
        "{}: the design has {} runs (cells x runs per cell), more than the bound of {}: "
        "fewer levels or runs, or raise the bound (sweep --max-runs N)",
        base.source_file.empty() ? std::string("the study") : base.source_file, format_double(runs),
        format_double(options.max_runs)));
  const Design design = make_design(base);  // models first: a bad input leaves no folder
  SweepResult result;
  result.dir = options.out.empty() ? fs::path(base.experiment.output) : options.out;
  std::ostream& log = options.log ? *options.log : std::cerr;
  const std::string base_yaml = config::to_yaml(base);
  check_out_dir(result.dir);
  fs::create_directories(result.dir);
  const FolderLock lock(result.dir, "sweep",
                        options.shard ? FolderLock::Share::shared : FolderLock::Share::exclusive);
  check_sweep_config(result.dir, base_yaml, options.force);
  if (!options.shard && !options.force)  // before any run: merge would refuse after them
    check_top_files(result.dir, foreign_top_files(result.dir, design), false, log);
  write_file_atomic(result.dir / "config.yaml", base_yaml);  // the design, for shards' merge

  std::vector<Job> jobs = job_list(design);
  if (options.shard) jobs = shard_jobs(jobs, *options.shard);
  const std::vector<Job> todo =
      jobs_to_do(design, jobs, result.dir, options.force, result.skipped, log);
  const int workers = std::max(
      1, options.jobs > 0 ? options.jobs : static_cast<int>(std::thread::hardware_concurrency()));
  const bool bar =
      options.progress == ProgressStyle::bar || (options.progress == ProgressStyle::automatic &&
                                                 options.log == nullptr && isatty(STDERR_FILENO));
  log << fmt::format("sweep: {} runs ({} complete already, {} to do), {} at a time, into {}\n",
                     jobs.size(), result.skipped, todo.size(), workers, result.dir.string());
  const PlanResult plan =
      run_plan(design, todo, result.dir, workers, options.workers,
               {options.progress == ProgressStyle::quiet ? nullptr : &log, bar});
  result.failures = plan.failures;
  result.simulated = plan.simulated;
  result.ran = static_cast<int>(todo.size() - result.failures.size());
  if (!options.shard) merge(result.dir, options.figures, log, &design, options.force);
  return result;
}

}  // namespace dcabot::experiment
