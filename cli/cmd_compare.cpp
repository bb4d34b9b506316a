// dcabot compare: a study of classifier.kind at one median (compare.hpp).
#include <fmt/format.h>

#include <iostream>
#include <memory>

#include "command.hpp"
#include "dcabot/study/compare.hpp"
#include "options.hpp"

namespace dcabot::cli {
namespace {

struct CompareCliOptions {
  ExperimentOptions experiment;
  std::string kinds;
  std::string out;
  int runs{0};
  int jobs{0};
  bool no_figures{false};
};

void compare_command(const CompareCliOptions& o) {
  if (o.runs < 0 || o.runs > 1000) throw InputError("--runs: expected an integer in 1..1000");
  if (o.jobs < 0 || o.jobs > 1024) throw InputError("-j: expected an integer in 0..1024");
  experiment::CompareOptions options;
  if (!o.kinds.empty()) options.kinds = experiment::parse_kinds(o.kinds);
  options.out = o.out;
  options.runs = o.runs;
  options.jobs = o.jobs;
  options.figures = !o.no_figures;
  const auto r = experiment::compare_classifiers(load(o.experiment), options);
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
      auto* sub = app.add_subcommand(
          "compare",
          "Compare classifiers: a study of the factor classifier.kind at dca.migration.median, "
          "each run index simulated once and every other kind replayed on its recorded stream; "
          "report.md, summary.csv (final FP and FN, 95% CI), comparisons.csv (every pair of "
          "kinds, paired by run, 95% CI and sign-flip p), Figure 4 per kind");
      add_experiment_options(sub, opts->experiment);
      sub->add_option("--kinds", opts->kinds,
                      "comma-separated, the factor's levels in order (default: "
                      "dca,ddca,threshold,fuzzy and mlp when classifier.mlp.model is set)");
      sub->add_option("--out", opts->out, "folder (default: <experiment.output>/compare)")
          ->check(kNonEmpty);
      sub->add_option("--runs", opts->runs, "runs per kind (default: experiment.runs_per_median)");
      sub->add_option("-j,--jobs", opts->jobs, "at a time (default: the number of cores)");
      sub->add_flag("--no-figures", opts->no_figures, "CSVs only (no gnuplot)");
      sub->callback([opts] { compare_command(*opts); });
    }};

}  // namespace
}  // namespace dcabot::cli
