// dcabot sweep: every median x run of the experiment file, then the CSVs and
// figures; dcabot merge: the same sweep-level results from shards' folders.
#include <fmt/format.h>

#include <iostream>
#include <memory>

#include "command.hpp"
#include "dcabot/experiment/sweep.hpp"
#include "options.hpp"

namespace dcabot::cli {
namespace {

struct SweepCli {
  ExperimentOptions experiment;
  std::string out;
  int jobs{0};
  bool force{false};
  std::string workers;  ///< threads or processes (--workers; --threads is its old spelling)
  double max_runs{experiment::kDefaultMaxRuns};
  bool no_figures{false};
  std::string shard;
  std::string progress{"auto"};
};

void sweep_command(const SweepCli& o) {
  const config::Config config = load(o.experiment);
  experiment::SweepOptions options;
  options.out = o.out;
  options.jobs = o.jobs;
  options.force = o.force;
  options.max_runs = o.max_runs;
  if (!o.workers.empty())
    options.workers =
        o.workers == "threads" ? experiment::Workers::threads : experiment::Workers::processes;
  options.figures = !o.no_figures;
  if (!o.shard.empty()) options.shard = experiment::parse_shard(o.shard);
  options.progress = o.progress == "bar"     ? experiment::ProgressStyle::bar
                     : o.progress == "lines" ? experiment::ProgressStyle::lines
                     : o.progress == "quiet" ? experiment::ProgressStyle::quiet
                                             : experiment::ProgressStyle::automatic;
  const auto result = experiment::sweep(config, options);
  for (const auto& f : result.failures)
    std::cerr << fmt::format("dcabot: run {} failed: {}\n", f.folder.generic_string(), f.error);
  std::cerr << fmt::format("sweep: {} ran, {} already complete, {} failed; results in {}\n",
                           result.ran, result.skipped, result.failures.size(), result.dir.string());
  if (!result.failures.empty()) set_exit_status(1);
}

const Registrar sweep_reg{
    30, [](CLI::App& app) {
      auto o = std::make_shared<SweepCli>();
      auto* sub = app.add_subcommand("sweep", "every median x run, then the CSVs and Figure 4");
      sub->footer(
          "Run every migration median x run of the experiment file (the paper's section\n"
          "4), N at a time, then write fpfn_by_median.csv, summary.csv (and _truepose\n"
          "variants), truth.csv, figure4.png and map_MXXX.png. Resumable: complete runs\n"
          "are skipped, incomplete ones redone. The same file gives the same bytes\n"
          "whatever -j is.");
      add_experiment_options(sub, o->experiment);
      sub->add_option("--out", o->out, "sweep folder (default: experiment.output)")
          ->check(kOutFolder);
      add_jobs_option(sub, o->jobs);
      o->workers = experiment::SweepOptions{}.workers == experiment::Workers::threads ? "threads"
                                                                                      : "processes";
      auto* workers =
          sub->add_option("--workers", o->workers,
                          "processes, or threads of one process (slower: llvmpipe renders one "
                          "process's cameras one at a time)")
              ->check(CLI::IsMember({"processes", "threads"}))
              ->capture_default_str();
      sub->add_flag_callback(
             "--threads",
             [o] {
               warn_deprecated("sweep --threads", "use --workers threads");
               o->workers = "threads";
             },
             "deprecated: --workers threads")
          ->excludes(workers)
          ->group("Deprecated");
      sub->add_flag(
          "--force", o->force,
          "use a folder that holds results of a different configuration (replacing them), and "
          "remove what is not dcabot's in its run folders (each removal is named)");
      sub->add_option(
          "--shard", o->shard,
          "I/N: run only shard I (0-based) of N: run k of the sorted list when k mod N = I; "
          "writes run folders only (see `dcabot merge`)");
      sub->add_flag("--no-figures", o->no_figures, "skip the gnuplot figures");
      sub->add_option("--max-runs", o->max_runs,
                      "refuse a design of more runs (cells x runs per cell) than this, before "
                      "it is expanded (default 10000)")
          ->check(CLI::Range(1.0, 1e9));
      sub->add_option("--progress", o->progress,
                      "auto (a bar on a terminal, lines otherwise), bar, lines or quiet")
          ->check(CLI::IsMember({"auto", "bar", "lines", "quiet"}));
      sub->callback([o] { sweep_command(*o); });
    }};

struct MergeCli {
  std::string dir;
  bool no_figures{false};
  bool force{false};
};

const Registrar merge_reg{
    31, [](CLI::App& app) {
      auto o = std::make_shared<MergeCli>();
      auto* sub =
          app.add_subcommand("merge", "a sweep folder's CSVs and figures from its run folders");
      sub->footer(
          "Build a sweep folder's CSVs and figures from its complete run folders (e.g.\n"
          "after `sweep --shard`); lists missing or incomplete runs and exits 1 if there\n"
          "are any.");
      sub->add_option("dir", o->dir, "sweep folder")->required()->check(CLI::ExistingDirectory);
      sub->add_flag("--no-figures", o->no_figures, "skip the gnuplot figures");
      sub->add_flag("--force", o->force,
                    "replace top-level files dcabot did not write (not in sweep.files)");
      sub->callback([o] {
        const auto result = experiment::merge(o->dir, !o->no_figures, std::cerr, nullptr, o->force);
        if (!result.missing.empty()) set_exit_status(1);
      });
    }};

}  // namespace
}  // namespace dcabot::cli
