// `dcabot slurm`: the sweep as a Slurm job array (one task per shard) plus a
// merge job that runs after the whole array (issue 7). Parses, validates and
// calls the cluster library.
#include <fmt/format.h>

#include <filesystem>
#include <string>
#include <vector>

#include "command.hpp"
#include "dcabot/cluster/sbatch.hpp"
#include "dcabot/cluster/submit.hpp"
#include "dcabot/common/error.hpp"
#include "dcabot/common/files.hpp"
#include "dcabot/config/load.hpp"
#include "dcabot/experiment/sweep.hpp"
#include "options.hpp"

namespace dcabot::cli {
namespace {
namespace fs = std::filesystem;

struct SlurmOptions {
  std::string config_file;
  std::string out_dir;  // "" = the config's experiment.output
  std::string partition;
  int tasks{1};
  bool tasks_given{false};  // else one task per run
  std::string time_limit{"01:00:00"};
  int cpus_per_task{1};
  double duration_s{0};
  bool duration_given{false};  // else as configured
  std::vector<std::string> overrides;
  std::string exe;  // "" = this executable
  std::string sbatch{"sbatch"};
  bool submit{false};
};

cluster::SlurmJobSpec make_spec(const SlurmOptions& options) {
  cluster::SlurmJobSpec spec;
  spec.overrides = options.overrides;
  if (options.duration_given)
    spec.overrides.push_back(
        "experiment.duration_s=" +
        format_double(checked(options.duration_s, "--duration", "experiment.duration_s")));
  // The array runs `sweep`: its rules for settings hold before any job is queued.
  std::vector<config::GivenSetting> given = config::settings_of(options.overrides);
  if (options.duration_given) given.push_back({"--duration", "experiment.duration_s"});
  config::check_settings("sweep", given);
  // Loading checks the file, its scenario and the overrides before any job is queued.
  const config::Config config = config::load_config(options.config_file, spec.overrides);
  config::check_not_varied(config, given);
  if (const double runs = config::study_runs(config); runs > experiment::kDefaultMaxRuns)
    throw InputError(fmt::format(
        "{}: the design has {} runs, more than the sweep's bound of {} (its array tasks would "
        "refuse it): fewer levels or runs",
        options.config_file, format_double(runs), format_double(experiment::kDefaultMaxRuns)));
  spec.config_file = fs::absolute(options.config_file).lexically_normal();
  spec.out_dir = fs::absolute(options.out_dir.empty() ? config.experiment.output : options.out_dir)
                     .lexically_normal();
  spec.dcabot_exe = options.exe.empty() ? fs::read_symlink("/proc/self/exe")
                                        : fs::absolute(options.exe).lexically_normal();
  const int runs = cluster::sweep_run_count(config);
  spec.tasks = options.tasks_given ? options.tasks : runs;
  spec.cpus_per_task = options.cpus_per_task;
  spec.partition = options.partition;
  spec.time_limit = options.time_limit;
  spec.job_name = "dcabot";
  cluster::validate(spec);
  if (spec.tasks > runs)
    fmt::print(stderr,
               "dcabot slurm: note: {} tasks for {} runs; {} tasks will have nothing to do\n",
               spec.tasks, runs, spec.tasks - runs);
  return spec;
}

void write_script(const fs::path& path, const std::string& text) {
  write_file_atomic(path, text);
  fs::permissions(path, fs::perms::owner_exec | fs::perms::group_exec | fs::perms::others_exec,
                  fs::perm_options::add);
  fmt::print("==> {} <==\n{}\n", path.string(), text);
}

void run_slurm(const SlurmOptions& options) {
  const cluster::SlurmJobSpec spec = make_spec(options);
  write_script(cluster::sweep_script_path(spec), cluster::sweep_script(spec));
  write_script(cluster::merge_script_path(spec), cluster::merge_script(spec));
  if (!options.submit) {
    fmt::print(
        "Not submitted (add --submit). By hand:\n  id=$(sbatch --parsable {})\n"
        "  sbatch --dependency=afterany:$id {}\n",
        cluster::shell_quote(cluster::sweep_script_path(spec).string()),
        cluster::shell_quote(cluster::merge_script_path(spec).string()));
    return;
  }
  const cluster::SubmittedJobs jobs = cluster::submit(spec, options.sbatch);
  fmt::print("array job {} ({} tasks), merge job {} (afterany:{})\n", jobs.array_job_id, spec.tasks,
             jobs.merge_job_id, jobs.array_job_id);
  fmt::print("logs: {}\n", cluster::slurm_dir(spec).string());
}

const Registrar reg{
    70, [](CLI::App& app) {
      auto options = std::make_shared<SlurmOptions>();
      auto* sub = app.add_subcommand("slurm", "the sweep as a Slurm job array and a merge job");
      sub->footer(
          "Write (and with --submit, submit) the sweep as a Slurm job array plus a merge\n"
          "job.");
      sub->add_option("config", options->config_file, "experiments YAML file")->required();
      sub->add_option("--out", options->out_dir,
                      "shared sweep folder, seen by every node (default: experiment.output)")
          ->check(kOutFolder);
      sub->add_option("--partition", options->partition,
                      "Slurm partition (default: the cluster's)");
      auto* tasks =
          sub->add_option("--tasks", options->tasks, "array tasks = shards (default: one per run)")
              ->check(CLI::Range(1, 100000));
      sub->add_option("--time", options->time_limit, "time limit per task, Slurm format")
          ->capture_default_str();
      sub->add_option("-j,--jobs,--cpus-per-task", options->cpus_per_task,
                      "CPUs per task (Slurm's --cpus-per-task), the sweep's -j")
          ->capture_default_str()
          ->check(CLI::Range(1, 1024));
      sub->add_option("--set", options->overrides,
                      "key.path=value override, passed to every shard");
      auto* duration = sub->add_option("--duration", options->duration_s,
                                       "seconds per run (sets experiment.duration_s)");
      sub->add_option("--exe", options->exe,
                      "dcabot executable as the nodes see it (default: this one)");
      sub->add_option("--sbatch", options->sbatch, "sbatch program")->capture_default_str();
      sub->add_flag("--submit", options->submit, "submit both jobs and print their ids");
      sub->callback([options, tasks, duration] {
        options->tasks_given = tasks->count() > 0;
        options->duration_given = duration->count() > 0;
        run_slurm(*options);
      });
    }};

}  // namespace
}  // namespace dcabot::cli
