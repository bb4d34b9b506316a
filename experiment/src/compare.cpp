// dcabot compare: one simulation per run index, every classifier kind replayed on it.
#include "dcabot/experiment/compare.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <exception>
#include <functional>
#include <iostream>
#include <map>
#include <mutex>
#include <thread>

#include "dcabot/analysis/aggregate.hpp"
#include "dcabot/analysis/plot.hpp"
#include "dcabot/analysis/plot_stats.hpp"
#include "dcabot/common/error.hpp"
#include "dcabot/common/files.hpp"
#include "dcabot/common/rng.hpp"
#include "dcabot/config/load.hpp"
#include "dcabot/experiment/cycle_stream.hpp"
#include "dcabot/experiment/model.hpp"
#include "dcabot/experiment/replay.hpp"
#include "process_pool.hpp"

namespace dcabot::experiment {
namespace fs = std::filesystem;
using config::ClassifierKind;

namespace {

std::string kind_text(ClassifierKind kind) {
  for (const auto& c : config::kClassifierKinds)
    if (c.value == kind) return c.name;
  return "unknown";
}

/// Calls task(i) for i in 0..n-1 on up to `jobs` threads; the first
/// exception stops the handing out of tasks and is rethrown after the join.
void parallel_for(std::size_t n, int jobs, const std::function<void(std::size_t)>& task) {
  std::atomic<std::size_t> next{0};
  std::exception_ptr error;
  std::mutex mutex;
  auto worker = [&] {
    for (std::size_t i = next++; i < n; i = next++) {
      try {
        task(i);
      } catch (...) {
        std::lock_guard lock(mutex);
        if (!error) error = std::current_exception();
        next = n;
      }
    }
  };
  std::vector<std::thread> pool;
  for (int j = 1; j < std::min<int>(jobs, static_cast<int>(n)); ++j) pool.emplace_back(worker);
  worker();
  for (auto& t : pool) t.join();
  if (error) std::rethrow_exception(error);
}

std::vector<ClassifierKind> default_kinds(const config::Config& c) {
  std::vector<ClassifierKind> kinds{ClassifierKind::dca, ClassifierKind::ddca,
                                    ClassifierKind::threshold, ClassifierKind::fuzzy};
  if (!c.classifier.mlp.model.empty()) kinds.push_back(ClassifierKind::mlp);
  return kinds;
}

/// Each run's final rate of one fpfn file, by run index.
std::vector<std::optional<double>> final_rates(const fs::path& kind_dir, const char* file, int runs,
                                               std::optional<double> analysis::FpfnRow::*rate) {
  std::vector<std::optional<double>> out(static_cast<std::size_t>(runs));
  for (const auto& median : analysis::load_sweep_series(kind_dir, file))
    for (const auto& run : median.runs)
      if (run.run < runs && !run.rows.empty())
        out[static_cast<std::size_t>(run.run)] = run.rows.back().*rate;
  return out;
}

struct Measure {
  const char* name;
  std::vector<std::optional<double>> KindRates::*values;
};
constexpr Measure kMeasures[] = {{"final_fp_rate", &KindRates::fp},
                                 {"final_fn_rate", &KindRates::fn},
                                 {"final_fp_rate_truepose", &KindRates::fp_truepose},
                                 {"final_fn_rate_truepose", &KindRates::fn_truepose}};

std::string number(const std::optional<double>& v) { return v ? fmt::format("{:.6f}", *v) : ""; }

void plot_kinds(const fs::path& dir, const std::vector<ClassifierKind>& kinds, bool truepose) {
  std::vector<analysis::BandSeries> series;
  for (ClassifierKind k : kinds) {
    const auto medians = analysis::load_sweep_series(dir / kind_text(k),
                                                     truepose ? "fpfn_truepose.csv" : "fpfn.csv");
    if (medians.empty()) continue;
    series.push_back({kind_text(k),
                      {analysis::band_over_runs(medians[0].runs, &analysis::FpfnRow::fp_rate),
                       analysis::band_over_runs(medians[0].runs, &analysis::FpfnRow::fn_rate)}});
  }
  analysis::BandFigure figure;
  figure.name = truepose ? "figure4_by_kind_truepose" : "figure4_by_kind";
  figure.title = std::string("FP and FN rate up to t per classifier, mean and 95% CI over runs") +
                 (truepose ? " (true pose's antigen)" : "");
  analysis::plot_bands(dir, figure, series);
}

/// The simulations of `todo` into dir/M030/runR, `jobs` worker processes at a
/// time (llvmpipe renders one frame at a time per process). Before any thread.
void simulate(const RunModel& model, const fs::path& dir, const std::vector<RunKey>& todo, int jobs,
              std::ostream& log) {
  if (todo.empty()) return;
  ProcessPool pool(
      std::min<int>(jobs, static_cast<int>(todo.size())), [&](std::size_t i, TaskReport& report) {
        const fs::path run_dir = dir / run_folder(todo[i]);
        fs::remove_all(run_dir);
        const RunSummary s = run_one(model, todo[i], run_dir);
        report.run_finished(fmt::format(
            "sim/{} simulated: final FP {} FN {}", run_folder(todo[i]).generic_string(),
            analysis::rate_text(s.final_fp_rate, 3), analysis::rate_text(s.final_fn_rate, 3)));
      });
  LineReport report(log);
  const std::vector<TaskFailure> failures = pool.run(todo.size(), report);
  if (!failures.empty())
    throw std::runtime_error(fmt::format("the simulation of {} failed: {}",
                                         run_folder(todo[failures[0].index]).generic_string(),
                                         failures[0].what));
}

}  // namespace

std::vector<ClassifierKind> parse_kinds(const std::string& text) {
  std::vector<ClassifierKind> kinds;
  std::size_t start = 0;
  while (start <= text.size()) {
    const std::size_t end = std::min(text.find(',', start), text.size());
    const std::string name = text.substr(start, end - start);
    bool found = false;
    for (const auto& c : config::kClassifierKinds)
      if (name == c.name) {
        if (std::find(kinds.begin(), kinds.end(), c.value) != kinds.end())
          throw InputError("--kinds: " + name + " is listed twice");
        kinds.push_back(c.value);
        found = true;
      }
    if (!found)
      throw InputError("--kinds: unknown classifier kind '" + name +
                       "' (expected dca, ddca, threshold, fuzzy or mlp, comma-separated)");
    start = end + 1;
  }
  return kinds;
}

std::string summary_by_kind_csv(const std::vector<KindRates>& rates) {
  std::string out = "kind,measure,n,undefined,mean,sd,ci_lower,ci_upper\n";
  for (const KindRates& r : rates)
    for (const Measure& m : kMeasures) {
      const analysis::Summary s = analysis::summarise(r.*m.values);
      out += fmt::format("{},{},{},{},{},{},{},{}\n", kind_text(r.kind), m.name, s.n, s.undefined,
                         number(s.mean), number(s.sd),
                         number(s.ci ? std::optional(s.ci->lower) : std::nullopt),
                         number(s.ci ? std::optional(s.ci->upper) : std::nullopt));
    }
  return out;
}

std::string comparisons_csv(const std::vector<KindRates>& rates, std::uint64_t seed) {
  std::string out = "kind,baseline,measure,pairs,mean_difference,ci_lower,ci_upper,p_value,test\n";
  if (rates.empty()) return out;
  const KindRates& base = rates.front();
  for (std::size_t k = 1; k < rates.size(); ++k)
    for (std::size_t m = 0; m < std::size(kMeasures); ++m) {
      analysis::PairedOptions options;
      options.sign_flip.seed = derive_seed(
          seed, "comparison",
          {static_cast<std::uint64_t>(rates[k].kind), static_cast<std::uint64_t>(base.kind), m});
      const auto c = analysis::compare_paired(rates[k].*kMeasures[m].values,
                                              base.*kMeasures[m].values, options);
      const auto& d = c.difference;
      out += fmt::format(
          "{},{},{},{},{},{},{},{},sign_flip_{}\n", kind_text(rates[k].kind), kind_text(base.kind),
          kMeasures[m].name, c.pairs, number(d.mean),
          number(d.ci ? std::optional(d.ci->lower) : std::nullopt),
          number(d.ci ? std::optional(d.ci->upper) : std::nullopt), number(c.result.p_value),
          c.result.method == analysis::PValueMethod::exact ? "exact" : "monte_carlo");
    }
  return out;
}

CompareResult compare_classifiers(const config::Config& config, const CompareOptions& options) {
  std::ostream& log = options.log ? *options.log : std::cerr;
  const double median_value = config.dca.migration_median;
  if (median_value != std::round(median_value))
    throw InputError(
        fmt::format("dca.migration.median {} is not an integer: runs are keyed by "
                    "integer medians",
                    median_value));
  const int median = static_cast<int>(median_value);
  const std::vector<ClassifierKind> kinds =
      options.kinds.empty() ? default_kinds(config) : options.kinds;
  const int runs = options.runs > 0 ? options.runs : config.experiment.runs_per_median;
  const int jobs = std::max(
      1, options.jobs > 0 ? options.jobs : static_cast<int>(std::thread::hardware_concurrency()));
  config::Config sim_config = run_config(config, median);
  sim_config.classifier.kind =
      ClassifierKind::dca;  // the recording's; its stream does not depend on it
  const RunModel model(sim_config);
  // Every kind's configuration and files, before any folder: a bad rule base leaves nothing.
  std::vector<config::Config> kind_configs;
  std::vector<robot::ClassifierModels> kind_models;
  for (ClassifierKind k : kinds) {
    kind_configs.push_back(model.config());
    kind_configs.back().classifier.kind = k;
    kind_models.push_back(robot::ClassifierModels::load(kind_configs.back()));
  }
  CompareResult result;
  result.dir = options.out.empty() ? fs::path(config.experiment.output) / "compare" : options.out;
  std::mutex mutex;
  const std::string sim_yaml = config::to_yaml(model.config());
  std::vector<RunKey> todo;  // run indices without a complete simulation folder
  for (int i = 0; i < runs; ++i)
    if (!run_complete(result.dir / "sim" / run_folder({median, i}), sim_yaml))
      todo.push_back({median, i});
  simulate(model, result.dir / "sim", todo, jobs, log);
  result.simulated = static_cast<int>(todo.size());
  parallel_for(kinds.size() * static_cast<std::size_t>(runs), jobs, [&](std::size_t task) {
    const std::size_t k = task / static_cast<std::size_t>(runs);
    const RunKey key{median, static_cast<int>(task % static_cast<std::size_t>(runs))};
    const fs::path stream = result.dir / "sim" / run_folder(key) / kStreamFile;
    const config::Config& c = kind_configs[k];
    const RunSeeds seeds = replay_seeds(c, CycleStreamReader(stream).header(), std::nullopt);
    const fs::path dir = result.dir / kind_text(kinds[k]) / run_folder(key);
    const RunSummary s = replay_stream(model, c, stream, seeds, dir, false, &kind_models[k]);
    std::lock_guard lock(mutex);
    log << fmt::format("{}/{} replayed: final FP {} FN {}\n", kind_text(kinds[k]),
                       run_folder(key).generic_string(), analysis::rate_text(s.final_fp_rate, 3),
                       analysis::rate_text(s.final_fn_rate, 3))
        << std::flush;
  });
  for (ClassifierKind k : kinds) {
    const fs::path dir = result.dir / kind_text(k);
    analysis::write_aggregates(dir);
    if (options.figures) analysis::plot_sweep(dir);
    using analysis::FpfnRow;
    result.rates.push_back({k, final_rates(dir, "fpfn.csv", runs, &FpfnRow::fp_rate),
                            final_rates(dir, "fpfn.csv", runs, &FpfnRow::fn_rate),
                            final_rates(dir, "fpfn_truepose.csv", runs, &FpfnRow::fp_rate),
                            final_rates(dir, "fpfn_truepose.csv", runs, &FpfnRow::fn_rate)});
  }
  write_file_atomic(result.dir / "summary_by_kind.csv", summary_by_kind_csv(result.rates));
  write_file_atomic(result.dir / "comparisons.csv",
                    comparisons_csv(result.rates, config.experiment.seed));
  if (options.figures) {
    plot_kinds(result.dir, kinds, false);
    plot_kinds(result.dir, kinds, true);
  }
  return result;
}

}  // namespace dcabot::experiment
