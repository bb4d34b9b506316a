// dcabot compare: every classifier kind on one simulation per run index.
#include <fmt/format.h>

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
  fmt::print(
      "{}: {} classifiers on {} runs ({} simulated now); comparisons.csv, "
      "summary_by_kind.csv\n",
      r.dir.string(), r.rates.size(), r.rates.empty() ? 0 : r.rates[0].fp.size(), r.simulated);
}

const Registrar reg{
    47, [](CLI::App& app) {
      auto opts = std::make_shared<CompareCliOptions>();
      auto* sub = app.add_subcommand(
          "compare",
          "Compare classifiers: one simulation per run index (at dca.migration.median, seeds as "
          "dcabot run), every kind replayed on its recorded stream; Figure 4 per kind, "
          "summary_by_kind.csv (final FP and FN, 95% CI) and comparisons.csv (each kind minus "
          "the first, paired by run, 95% CI and sign-flip p)");
      add_experiment_options(sub, opts->experiment);
      sub->add_option("--kinds", opts->kinds,
                      "comma-separated, first is the baseline (default: dca,ddca,threshold,fuzzy "
                      "and mlp when classifier.mlp.model is set)");
      sub->add_option("--out", opts->out, "folder (default: <experiment.output>/compare)")
          ->check(kNonEmpty);
      sub->add_option("--runs", opts->runs, "run indices (default: experiment.runs_per_median)");
      sub->add_option("-j,--jobs", opts->jobs, "at a time (default: the number of cores)");
      sub->add_flag("--no-figures", opts->no_figures, "CSVs only (no gnuplot)");
      sub->callback([opts] { compare_command(*opts); });
    }};

}  // namespace
}  // namespace dcabot::cli
