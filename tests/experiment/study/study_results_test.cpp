// A study's tables against hand computation: summary.csv's Student-t interval
// of a textbook sample, undefined rates counted apart, and comparisons.csv's
// paired difference with its exact sign-flip p-value.
#include "study_results.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <sstream>

#include "../folders.hpp"
#include "dcabot/analysis/fpfn.hpp"
#include "dcabot/common/files.hpp"
#include "dcabot/config/load.hpp"
#include "dcabot/tools/train_normal.hpp"
#include "study_claims.hpp"
#include "study_compare.hpp"

namespace dcabot::experiment {
namespace {

namespace fs = std::filesystem;
const fs::path kRoot = DCABOT_SOURCE_DIR;

/// A run folder's fpfn.csv with one report at 1 s and one at 2 s (final).
void write_run(const fs::path& dir, std::optional<double> fp_early, std::optional<double> fp,
               std::optional<double> fn) {
  std::vector<analysis::FpfnRow> rows(2);
  rows[0].t_s = 1, rows[0].fp_rate = fp_early, rows[0].fn_rate = fn;
  rows[1].t_s = 2, rows[1].fp_rate = fp, rows[1].fn_rate = fn;
  fs::create_directories(dir);
  write_file_atomic(dir / "fpfn.csv", analysis::fpfn_csv(rows));
  write_file_atomic(dir / "fpfn_truepose.csv", analysis::fpfn_csv(rows));
}

std::string line(const std::string& text, int n) {
  std::size_t start = 0;
  for (int i = 0; i < n; ++i) start = text.find('\n', start) + 1;
  return text.substr(start, text.find('\n', start) - start);
}

TEST(StudyResults, SummaryAndComparisonsMatchHandComputation) {
  const Design design = make_design(
      config::load_config(kRoot / "experiments.yaml",
                          {"experiment.medians=[15, 60]", "experiment.runs_per_median=5"}),
      false);
  const fs::path dir = testing::temp_dir("study", "results");
  // M15: final FP 0.1 .. 0.5 (mean 0.3, sd sqrt(0.025)); FN undefined in run 4.
  // M60: each 0.1 lower, so every paired difference M15 - M60 is +0.1.
  for (int r = 0; r < 5; ++r) {
    const double fp = 0.1 * (r + 1);
    write_run(dir / "M015" / ("run" + std::to_string(r)), 0.5, fp,
              r == 4 ? std::nullopt : std::optional(0.25));
    write_run(dir / "M060" / ("run" + std::to_string(r)), 0.5, fp - 0.1, 0.25);
  }
  const StudyResults results = collect_results(dir, design, job_list(design));
  write_study_tables(dir, design, results);
  const std::string summary = read_file(dir / "summary.csv");
  EXPECT_EQ(line(summary, 0).substr(0, 60),
            "dca.migration.median,runs,final_fp_n,final_fp_undefined,fina");
  // t(0.975, 4) = 2.776445; half width 2.776445 * sqrt(0.025) / sqrt(5) = 0.196324.
  EXPECT_EQ(line(summary, 1).substr(0, 78),
            "15,5,5,0,0.300000,0.158114,0.103676,0.496324,4,1,0.250000,0.000000,0.250000,0.");
  // The time average of run r is (0.5 + fp) / 2: mean 0.4, half the final's interval.
  EXPECT_NE(line(summary, 1).find(",5,0,0.400000,0.079057,0.301838,0.498162,"), std::string::npos)
      << line(summary, 1);
  const std::string comparisons = read_file(dir / "comparisons.csv");
  // Five differences of +0.1: only the all-plus and all-minus sign vectors are
  // as extreme, p = 2 / 2^5 exactly; sd 0, so the interval is the point.
  EXPECT_EQ(line(comparisons, 1),
            "dca.migration.median,15,60,,final_fp,5,0,0.100000,0.000000,0.100000,0.100000,"
            "0.062500,exact");
  EXPECT_FALSE(fs::exists(dir / "latency.csv"));  // no events in the scenario
  EXPECT_EQ(line(comparisons, 2).substr(0, 52),
            "dca.migration.median,15,60,,final_fn,4,1,0.000000,0.");
  fs::remove_all(dir);
}

TEST(StudyResults, EpochsCsvSummarisesEachEpochsRatesByHand) {
  Design design =
      make_design(config::load_config(kRoot / "experiments.yaml",
                                      {"experiment.medians=[15]", "experiment.runs_per_median=5"}),
                  false);
  const fs::path dir = testing::temp_dir("study", "epochs");
  for (int r = 0; r < 5; ++r)  // FP 0.5 at 1 s; 0.1 .. 0.5 at 2 s; FN 0.25, undefined in run 4
    write_run(dir / "M015" / ("run" + std::to_string(r)), 0.5, 0.1 * (r + 1),
              r == 4 ? std::nullopt : std::optional(0.25));
  const StudyResults results = collect_results(dir, design, job_list(design));
  EXPECT_FALSE(has_events(design));
  write_study_tables(dir, design, results);
  EXPECT_FALSE(fs::exists(dir / "epochs.csv"));  // an unchanging world: no new file
  // A change of A's mark at 1.5 s: epochs (0, 1.5] (the report at 1 s) and (1.5, 600].
  config::EventSpec unmark{};
  unmark.t_s = 1.5;
  unmark.object = "A";
  unmark.action = config::EventAction::anomalous;
  unmark.anomalous = false;
  design.cells[0].config.scenario.events.push_back(unmark);
  ASSERT_TRUE(has_events(design));
  write_study_tables(dir, design, results);
  const std::string epochs = read_file(dir / "epochs.csv");
  EXPECT_EQ(line(epochs, 0),
            "dca.migration.median,epoch,start_s,end_s,metric,n,undefined,mean,sd,ci_low,ci_high");
  EXPECT_EQ(line(epochs, 1), "15,0,0.000,1.500,fp,5,0,0.500000,0.000000,0.500000,0.500000");
  // Summary.csv's final FP: mean 0.3, t(0.975, 4) sqrt(0.025) / sqrt(5) = 0.196324.
  EXPECT_EQ(line(epochs, 3), "15,1,1.500,600.000,fp,5,0,0.300000,0.158114,0.103676,0.496324");
  EXPECT_EQ(line(epochs, 4), "15,1,1.500,600.000,fn,4,1,0.250000,0.000000,0.250000,0.250000");
  EXPECT_TRUE(fs::exists(dir / "epochs_truepose.csv"));
  fs::remove_all(dir);
}

TEST(StudyResults, ClaimsCsvAndReportCarryThePapersStatements) {
  // Three runs per median, every run of a median alike: FP 0.15 at M240 and
  // 0.05-0.09 below, so "highest FP at M240" holds with D = 0.15 - 0.09, in
  // the single combination of 3-run subsets (C(3, 3)^5 = 1).
  const Design design = make_design(
      config::load_config(kRoot / "experiments.yaml", {"experiment.runs_per_median=3"}), false);
  const fs::path dir = testing::temp_dir("study", "claims");
  const std::vector<std::pair<const char*, double>> fp{
      {"M015", 0.09}, {"M030", 0.07}, {"M060", 0.08}, {"M120", 0.05}, {"M240", 0.15}};
  for (const auto& [folder, rate] : fp)
    for (int r = 0; r < 3; ++r)
      write_run(dir / folder / ("run" + std::to_string(r)), rate, rate, 0.1);
  const StudyResults results = collect_results(dir, design, job_list(design));
  write_study_tables(dir, design, results);
  const std::string claims = read_file(dir / "claims.csv");
  EXPECT_EQ(line(claims, 0),
            "at,statement,claim,observed,ci_low,ci_high,verdict,chance_3_runs,draws,"
            "undefined_draws,draw_method");
  EXPECT_EQ(line(claims, 2),
            ",m240_highest_fp,the highest FP rate is M240's,0.060000,0.060000,0.060000,holds,"
            "1.000000,1,0,every_combination");
  // M120's FP (0.05) is the lowest by 0.02; FN is 0.1 everywhere, a tie for the top 2.
  EXPECT_EQ(line(claims, 8).substr(0, 52), ",m120_lowest_fp,M120 the lowest FP,0.020000,0.020000");
  write_report(dir, design, results, false);
  const std::string report = read_file(dir / "report.md");
  EXPECT_NE(report.find("## The paper's statements"), std::string::npos);
  EXPECT_NE(
      report.find("| the highest FP rate is M240's | 0.060 | [0.060, 0.060] | holds | 100.0% |"),
      std::string::npos);
  fs::remove_all(dir);
}

TEST(StudyResults, FidelityStudiesShareOneSimulationPerRunIndex) {
  // The shipped fidelity studies vary only keys a stream replay may vary
  // besides their world: every cell of a file drives one world, so the
  // planner simulates once per run index (README "Why our Figure 4 differs").
  const std::vector<std::pair<const char*, std::size_t>> files{{"studies/fidelity.yaml", 40},
                                                               {"studies/fidelity_pen4m.yaml", 20},
                                                               {"studies/fidelity_speed.yaml", 20},
                                                               {"studies/fidelity_dca.yaml", 20}};
  for (const auto& [file, cells] : files) {
    const Design design = make_design(config::load_config(kRoot / file), false);
    ASSERT_EQ(design.cells.size(), cells) << file;
    EXPECT_EQ(design.runs, 30) << file;
    for (const Cell& cell : design.cells) EXPECT_EQ(cell.world, design.cells[0].world) << file;
  }
}

TEST(StudyResults, SecurityStudiesSimulateOncePerPampSourceAndRunIndex) {
  // README "The security robot": the median and the window replay one
  // simulation; the PAMP source (sensors-level) is simulated for each.
  for (const char* file : {"studies/security_intruder.yaml", "studies/security_moved_box.yaml"}) {
    // The study's model of normal is scripts/run-security.sh's; a 2 s one serves here.
    const fs::path dir = testing::temp_dir("study", "security");
    config::Config training = config::load_config(kRoot / file);
    training.experiment.duration_s = 2;
    NormalTrainOptions options;
    options.runs = 1;
    options.jobs = 1;
    options.runs_dir = dir;
    options.out = dir / "normal.yml";
    std::ostringstream log;
    options.log = &log;
    train_normal(training, options);
    const Design design = make_design(
        config::load_config(kRoot / file, {"robot.pamp.model=" + options.out.string()}), false);
    ASSERT_EQ(design.cells.size(), 20u) << file;
    EXPECT_EQ(design.runs, 10) << file;
    EXPECT_TRUE(has_events(design)) << file;
    for (const Cell& cell : design.cells) {
      const bool vision = cell.config.robot.pamp.source == config::PampSource::vision;
      EXPECT_EQ(cell.world, design.cells[vision ? 0 : 1].world) << file << " " << cell.label;
    }
    EXPECT_NE(design.cells[0].world, design.cells[1].world) << file;
    fs::remove_all(dir);
  }
}

TEST(StudyResults, CellIndexIsTheCartesianPositionLastFactorFastest) {
  const Design design = make_design(
      config::load_config(kRoot / "experiments.yaml",
                          {"experiment.medians=[15, 60]", "study.factors.dca.cells=[10, 20, 30]"}),
      false);
  ASSERT_EQ(design.cells.size(), 6u);
  EXPECT_EQ(design.cells[4].folder.generic_string(), "M060/dca.cells=20");
  EXPECT_EQ(design.cells[4].config.dca.cells, 20);
  EXPECT_EQ(design.cells[4].config.dca.migration_median, 60);
  EXPECT_EQ(cell_of(design, {1, 1}), 4u);
  EXPECT_EQ(design.cells[4].label, "M60 dca.cells=20");
}

}  // namespace
}  // namespace dcabot::experiment
