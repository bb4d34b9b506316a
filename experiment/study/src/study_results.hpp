#pragma once
// A study's results across runs: per cell the final and time-averaged FP and
// FN rates of every complete run (summary.csv: n, mean, sd, Student-t 95%
// interval, undefined count), paired comparisons between the levels of each
// factor at every combination of the others (comparisons.csv: mean
// difference, its t interval, sign-flip p-value with a seed derived from the
// comparison), Figure 4 with 95% bands, a main-effect plot per factor, and
// report.md. Memory: each complete run's fpfn rows (one per report time).
#include <array>
#include <cstddef>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "dcabot/analysis/aggregate.hpp"
#include "dcabot/analysis/fpfn.hpp"
#include "dcabot/study/design.hpp"

namespace dcabot::experiment {

/// The rates summarised per run: final (last report) and time-averaged, FP and FN.
enum Metric { final_fp, final_fn, avg_fp, avg_fn };
inline constexpr std::array<const char*, 4> kMetricNames{"final_fp", "final_fn", "avg_fp",
                                                         "avg_fn"};

/// What a run covered (analysis/coverage.hpp), as its run.done records it
/// (run_coverage.hpp): the true body over the free floor (none without a
/// true pose) and the robot's antigen against the theoretical model.
struct RunCoverage {
  std::optional<double> area;  ///< visited / free floor cells
  std::size_t presented_types{0}, model_types{0};
  std::size_t presented_anomalous{0}, anomalous_types{0};
};

/// The coverage summaries of summary.csv, in column order.
enum CoverageMetric { area_visited, types_presented, anomalous_presented };
inline constexpr std::array<const char*, 3> kCoverageNames{"area_visited", "types_presented",
                                                           "anomalous_presented"};

struct CellResults {
  /// [metric][run index]: fractions (none when the run is missing or has no such file).
  std::array<std::vector<std::optional<double>>, 3> coverage;
  /// [run index]: the counts behind them.
  std::vector<std::optional<RunCoverage>> run_coverage;
  /// [0] against the robot's antigen (fpfn.csv), [1] the true pose's (fpfn_truepose.csv).
  std::array<std::vector<analysis::RunSeries>, 2> runs;
  /// [source][metric][run index]: none when the run is missing or the rate undefined.
  std::array<std::array<std::vector<std::optional<double>>, 4>, 2> values;
  std::vector<bool> complete;  ///< per run index
  /// [run index]: its events.csv (none: the run is missing, or its scenario has no events).
  std::vector<std::optional<std::vector<analysis::EventRow>>> events;
};

struct StudyResults {
  std::vector<CellResults> cells;  ///< as Design::cells
  /// Complete runs whose run.done records no coverage (an older dcabot):
  /// theirs was computed from trajectory.csv and presentations.csv.
  std::vector<Job> coverage_from_files;
};

/// Reads every complete run's fpfn files, and its coverage from run.done (or,
/// for an older run.done without it, from its trajectory and presentations).
StudyResults collect_results(const std::filesystem::path& dir, const Design& design,
                             const std::vector<Job>& complete);

/// Fills each complete run's coverage (collect_results calls it). InputError
/// when a run.done's coverage lines are malformed.
void collect_coverage(const std::filesystem::path& dir, const Design& design,
                      const std::vector<Job>& complete, StudyResults& results);
/// coverage.csv: one row per complete run.
std::string coverage_table(const Design& design, const StudyResults& results);

/// A rate or a mean with 6 decimals, or empty when there is none.
std::string number(const std::optional<double>& v);

/// A CSV field: quoted when it holds a comma, a quote or a newline.
std::string csv_field(const std::string& text);

/// Whether some cell's scenario has events (a world that changes).
bool has_events(const Design& design);
/// epochs.csv (source 0) and epochs_truepose.csv (1): per cell, truth epoch
/// and rate (fp, fn), each complete run's mean rate over its reports in the
/// epoch (start_s, end_s], summarised as summary.csv's rates are.
std::string epoch_rates_table(const Design& design, const StudyResults& results, int source);

/// summary.csv, summary_truepose.csv, comparisons.csv, coverage.csv, claims.csv (and,
/// when the scenario has events, epochs.csv, epochs_truepose.csv and latency.csv).
void write_study_tables(const std::filesystem::path& dir, const Design& design,
                        const StudyResults& results);

/// figure4.png and figure4_truepose.png with bands (and one pair per level of each factor
/// other than the median: figure4_<key>_<level>.png), effect_<factor>.png per factor.
void plot_study(const std::filesystem::path& dir, const Design& design,
                const StudyResults& results);

/// report.md (figures linked when `figures`).
void write_report(const std::filesystem::path& dir, const Design& design,
                  const StudyResults& results, bool figures);

}  // namespace dcabot::experiment
