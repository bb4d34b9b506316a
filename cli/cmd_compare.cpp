// dcabot compare: a study of classifier.kind at one median (compare.hpp).
#include <fmt/format.h>

#include <iostream>
#include <memory>

#include "command.hpp"
#include "dcabot/experiment/compare.hpp"
#include "options.hpp"

namespace dcabot::cli {
namespace {

struct CompareCliOptions {
  ExperimentOptions experiment;
  std::string kinds;
  std::string out;
  int runs{0};
  CLI::Option* runs_option{nullptr};
  int jobs{0};
  bool no_figures{false};
  bool force{false};
};

void compare_command(const CompareCliOptions& o) {
  std::vector<KeyOption> keys;  // --runs is --set study.runs
  if (o.runs_option->count() > 0) {
    if (o.runs < 1 || o.runs > 1000)
      throw InputError("--runs: expected an integer in 1..1000, got " + std::to_string(o.runs));
    keys.push_back({"--runs", "study.runs", std::to_string(o.runs)});
  }
  experiment::CompareOptions options;
  if (!o.kinds.empty()) options.kinds = experiment::parse_kinds(o.kinds);
  options.out = o.out;
  options.jobs = o.jobs;
  options.figures = !o.no_figures;
  options.force = o.force;
  const auto r = experiment::compare_classifiers(load(o.experiment, keys), options);
  for (const auto& f : r.failures)
    std::cerr << fmt::format("dcabot: run {} failed: {}\n", f.folder.generic_string(), f.error);
  std::cerr << fmt::format(
      "compare: {} ran ({} simulated, the rest replayed), {} already complete, {} failed; "
      "report.md, summary.csv and comparisons.csv in {}\n",
      r.ran, r.simulated, r.skipped, r.failures.size(), r.dir.string());
  if (!r.failures.empty()) set_exit_status(1);
}

const Registrar reg{
    47, [](CLI::App& app) {
      auto opts = std::make_shared<CompareCliOptions>();
      auto* sub = app.add_subcommand("compare", "compare classifiers on the same runs (a study)");
      sub->footer(
          "Compare classifiers: a study of the factor classifier.kind at\n"
          "dca.migration.median, each run index simulated once and every other kind\n"
          "replayed on its recorded stream; report.md, summary.csv (final FP and FN, 95%\n"
          "CI), comparisons.csv (every pair of kinds, paired by run, 95% CI and sign-flip\n"
          "p), Figure 4 per kind.");
      add_experiment_options(sub, opts->experiment);
      sub->add_option("--kinds", opts->kinds,
                      "comma-separated, the factor's levels in order (default: "
                      "dca,ddca,threshold,fuzzy and mlp when classifier.mlp.model is set)");
      sub->add_option("--out", opts->out, "folder (default: <experiment.output>/compare)")
          ->check(kOutFolder);
      opts->runs_option =
          sub->add_option("--runs", opts->runs,
                          "runs per kind, 1..1000: --set study.runs under another name (default: "
                          "experiment.runs_per_median)");
      add_jobs_option(sub, opts->jobs);
      sub->add_flag("--no-figures", opts->no_figures, "CSVs only (no gnuplot)");
      sub->add_flag("--force", opts->force,
                    "replace a complete run of another configuration and remove what is not "
                    "dcabot's in a run folder (each removal is named)");
      sub->callback([opts] { compare_command(*opts); });
    }};

}  // namespace
}  // namespace dcabot::cli
