#pragma once
// Across-run aggregates of a sweep folder laid out as <sweep>/M030/run0/...:
//  fpfn_by_median.csv: one row per (median, t_s), sorted by median then t_s:
//    t_s,median,mean_fp_rate,mean_fn_rate,run0_fp_rate,run0_fn_rate,run1_...
//    with per-run columns for every run index up to the largest in the sweep;
//    a mean is over the runs whose rate is defined at t_s, empty if none.
//  summary.csv: per median, the final (last report time) and time-averaged
//    (mean over the report times where the rate is defined) FP and FN rates,
//    each as mean, sample standard deviation (n - 1; empty below 2 runs), min
//    and max over the runs where it is defined.
// The *_truepose.csv variants do the same from each run's fpfn_truepose.csv.
#include <filesystem>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "dcabot/analysis/fpfn.hpp"

namespace dcabot::analysis {

struct RunSeries {
  int run{0};                 ///< run index (folder runN)
  std::vector<FpfnRow> rows;  ///< that run's fpfn rows
};

struct MedianSeries {
  int median{0};                ///< migration median (folder M030 -> 30)
  std::vector<RunSeries> runs;  ///< sorted by run index
};

/// A run folder of a sweep.
struct RunFolder {
  int median{0};
  int run{0};
  std::filesystem::path dir;
};

/// "M030" for 30: the sweep's folder name of a median.
std::string median_folder(int median);

/// Every <sweep>/M<digits>/run<digits>/ folder, sorted by median then run.
std::vector<RunFolder> find_run_folders(const std::filesystem::path& sweep_dir);

/// Each run's `fpfn_file` ("fpfn.csv" or "fpfn_truepose.csv"; a fleet run's are its
/// merged_fpfn.csv and fleet_fpfn.csv); runs without it are left out.
std::vector<MedianSeries> load_sweep_series(const std::filesystem::path& sweep_dir,
                                            std::string_view fpfn_file);

/// Whether the sweep's runs are fleet runs (their second source is the fleet's: "_fleet").
bool fleet_sweep(const std::filesystem::path& sweep_dir);

std::string fpfn_by_median_csv(std::span<const MedianSeries> medians);
std::string summary_csv(std::span<const MedianSeries> medians);

/// Writes fpfn_by_median.csv, summary.csv and their _truepose variants into sweep_dir.
void write_aggregates(const std::filesystem::path& sweep_dir);

}  // namespace dcabot::analysis
