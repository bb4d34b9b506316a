#include "dcabot/analysis/aggregate.hpp"

#include <gtest/gtest.h>

#include <filesystem>

#include "dcabot/common/files.hpp"
#include "temp_dir.hpp"

namespace dcabot::analysis {
namespace {

FpfnRow row(double t, std::optional<double> fp, std::optional<double> fn) {
  FpfnRow r;
  r.t_s = t;
  r.fp_rate = fp;
  r.fn_rate = fn;
  return r;
}

// M30: run0 and run1 (run1's rates undefined at t = 1); M60: run2 only, so the
// per-run columns go up to run2 and M60's run0/run1 columns stay empty.
std::vector<MedianSeries> hand_made() {
  return {{30,
           {{0, {row(1, 0.2, std::nullopt), row(2, 0.4, 0.5)}},
            {1, {row(1, std::nullopt, std::nullopt), row(2, 0.2, 0.0)}}}},
          {60, {{2, {row(1, 0.1, 1.0), row(2, 0.3, 0.5)}}}}};
}

TEST(AnalysisAggregate, MeansOverTheRunsWhereDefined) {
  EXPECT_EQ(fpfn_by_median_csv(hand_made()),
            "t_s,median,mean_fp_rate,mean_fn_rate,run0_fp_rate,run0_fn_rate,run1_fp_rate,"
            "run1_fn_rate,run2_fp_rate,run2_fn_rate\n"
            "1.000,30,0.200000,,0.200000,,,,,\n"
            "2.000,30,0.300000,0.250000,0.400000,0.500000,0.200000,0.000000,,\n"
            "1.000,60,0.100000,1.000000,,,,,0.100000,1.000000\n"
            "2.000,60,0.300000,0.500000,,,,,0.300000,0.500000\n");
}

// Final FP: 0.4, 0.2 -> mean 0.3, sd sqrt(0.02) = 0.141421; final FN 0.5, 0 ->
// 0.25, 0.353553. Time-averaged FP: run0 (0.2 + 0.4) / 2 = 0.3, run1 0.2 ->
// 0.25, sd 0.070711; FN: run0 0.5, run1 0 -> 0.25, 0.353553. One run: no sd.
TEST(AnalysisAggregate, SummaryFinalAndTimeAveraged) {
  EXPECT_EQ(summary_csv(hand_made()),
            "median,runs,final_fp_mean,final_fp_sd,final_fp_min,final_fp_max,final_fn_mean,"
            "final_fn_sd,final_fn_min,final_fn_max,avg_fp_mean,avg_fp_sd,avg_fp_min,avg_fp_max,"
            "avg_fn_mean,avg_fn_sd,avg_fn_min,avg_fn_max\n"
            "30,2,0.300000,0.141421,0.200000,0.400000,0.250000,0.353553,0.000000,0.500000,"
            "0.250000,0.070711,0.200000,0.300000,0.250000,0.353553,0.000000,0.500000\n"
            "60,1,0.300000,,0.300000,0.300000,0.500000,,0.500000,0.500000,"
            "0.200000,,0.200000,0.200000,0.750000,,0.750000,0.750000\n");
}

TEST(AnalysisAggregate, SweepFolderRoundTrip) {
  const auto dir = testing::fresh_dir("aggregate_sweep");
  for (const auto& m : hand_made()) {
    for (const auto& run : m.runs) {
      const auto run_dir = dir / median_folder(m.median) / ("run" + std::to_string(run.run));
      write_file_atomic(run_dir / "fpfn.csv", fpfn_csv(run.rows));
      write_file_atomic(run_dir / "fpfn_truepose.csv", fpfn_csv(run.rows));
    }
  }
  std::filesystem::create_directories(dir / "M030" / "run7");  // incomplete run: left out
  std::filesystem::create_directories(dir / "Mx" / "run0");    // not a median folder
  EXPECT_EQ(median_folder(30), "M030");
  EXPECT_EQ(median_folder(240), "M240");
  EXPECT_EQ(find_run_folders(dir).size(), 4u);
  write_aggregates(dir);
  EXPECT_EQ(read_file(dir / "fpfn_by_median.csv"), fpfn_by_median_csv(hand_made()));
  EXPECT_EQ(read_file(dir / "summary.csv"), summary_csv(hand_made()));
  EXPECT_EQ(read_file(dir / "fpfn_by_median_truepose.csv"), fpfn_by_median_csv(hand_made()));
  EXPECT_EQ(read_file(dir / "summary_truepose.csv"), summary_csv(hand_made()));
}

}  // namespace
}  // namespace dcabot::analysis
