// A study's detection latency against hand computation, from hand-made
// events.csv files: the mean over the runs that detected an event with its
// Student-t 95% interval, the runs that did not counted apart; latency.csv,
// report.md's table and latency.png's data.
#include "study_latency.hpp"

#include <gtest/gtest.h>

#include <filesystem>

#include "../folders.hpp"
#include "dcabot/analysis/fpfn.hpp"
#include "dcabot/analysis/plot.hpp"
#include "dcabot/common/files.hpp"
#include "dcabot/config/load.hpp"

namespace dcabot::experiment {
namespace {

namespace fs = std::filesystem;
const fs::path kRoot = DCABOT_SOURCE_DIR;

std::string line(const std::string& text, int n) {
  std::size_t start = 0;
  for (int i = 0; i < n; ++i) start = text.find('\n', start) + 1;
  return text.substr(start, text.find('\n', start) - start);
}

/// A run folder of the intruder's three events (appear, follow at 300 s, disappear at
/// 354 s), the first two detected after `latency` (none: not), with `types` types.
void write_run(const fs::path& dir, std::optional<double> latency, int types) {
  fs::create_directories(dir);
  std::vector<analysis::FpfnRow> rows(1);
  rows[0].t_s = 30;
  write_file_atomic(dir / "fpfn.csv", analysis::fpfn_csv(rows));
  const std::string l = latency ? format_fixed(*latency, 3) : "";
  const std::string t = latency ? std::to_string(types) : "0";
  write_file_atomic(dir / "events.csv", std::string(analysis::kEventsHeader) +
                                            "\n0,300.000,appear,I,275," + l + "," + t +
                                            "\n1,300.000,follow,I,275," + l + "," + t +
                                            "\n2,354.000,disappear,I,45,,0\n");
}

TEST(StudyLatency, MeanAndIntervalOverTheRunsThatDetectedTheEvent) {
  const Design design =
      make_design(config::load_config(kRoot / "experiments.yaml",
                                      {"scenario=" + (kRoot / "scenarios/intruder.yaml").string(),
                                       "experiment.medians=[15, 60]", "experiment.duration_s=420",
                                       "study.factors.analysis.window=[cumulative, segment]",
                                       "analysis.segment_s=30", "study.runs=3"}),
                  false);
  ASSERT_EQ(design.cells.size(), 4U);  // M15 cumulative, M15 segment, M60 ...
  const fs::path dir = testing::temp_dir("study", "latency");
  // M15 cumulative: 10 s and 20 s, and a run that never detected it; M15 segment: 30, 30, 60 s.
  const std::vector<std::vector<std::optional<double>>> latency{
      {10.0, 20.0, std::nullopt}, {30.0, 30.0, 60.0}, {}, {}};
  for (const Job& job : job_list(design)) {
    const auto& l = latency[job.cell];
    write_run(dir / job_folder(design, job),
              l.empty() ? std::nullopt : l[static_cast<std::size_t>(job.run)], 1 + 2 * job.run);
  }
  const StudyResults results = collect_results(dir, design, job_list(design));
  write_study_tables(dir, design, results);
  const std::string table = read_file(dir / "latency.csv");
  EXPECT_EQ(line(table, 0),
            "dca.migration.median,analysis.window,event,t_s,action,object,types_affected,runs,"
            "detected,latency_mean_s,latency_sd_s,latency_ci_low_s,latency_ci_high_s,"
            "types_detected_mean");
  // n = 2: 15 +- t(0.975, 1) 12.706205 x sd 7.071068 / sqrt(2) = 15 +- 63.531; types (1 + 3) / 2.
  EXPECT_EQ(line(table, 1),
            "15,cumulative,0,300.000,appear,I,275,3,2,15.000,7.071,-48.531,78.531,2.000");
  EXPECT_EQ(line(table, 3), "15,cumulative,2,354.000,disappear,I,45,3,0,,,,,");
  // 30, 30, 60: 40 +- t(0.975, 2) 4.302653 x 17.320508 / sqrt(3) = 40 +- 43.027.
  EXPECT_EQ(line(table, 4),
            "15,segment,0,300.000,appear,I,275,3,3,40.000,17.321,-3.027,83.027,3.000");
  EXPECT_EQ(line(table, 7), "60,cumulative,0,300.000,appear,I,275,3,0,,,,,");
  write_report(dir, design, results, false);
  const std::string report = read_file(dir / "report.md");
  EXPECT_NE(report.find("| M15 analysis.window=cumulative | 0 appear I at 300 s | 275 | 2 of 3 "
                        "runs | 15.0 [-48.5, 78.5] | 2.0 |"),
            std::string::npos);
  EXPECT_NE(report.find("| M60 analysis.window=segment | 2 disappear I at 354 s | 45 | 0 of 3 "
                        "runs | - | - |"),
            std::string::npos);
  // The latency figure's panels: the events that change some type (all three here).
  EXPECT_EQ(latency_panels(design, results), (std::vector<std::size_t>{0, 1, 2}));
  if (analysis::gnuplot_available()) {
    plot_latency_figures(dir, design, results);
    // Series window=cumulative, panel event 0, M15 dodged left by 0.05.
    EXPECT_EQ(line(read_file(dir / "latency.dat"), 1).substr(0, 9), "-0.05,15,");
    EXPECT_TRUE(fs::is_regular_file(dir / "latency.png"));
    EXPECT_TRUE(fs::is_regular_file(dir / "figure4_segments.png"));
    EXPECT_NE(read_file(dir / "figure4_segments.gp").find("set arrow from 354, graph 0"),
              std::string::npos);
  }
  fs::remove_all(dir);
}

}  // namespace
}  // namespace dcabot::experiment
