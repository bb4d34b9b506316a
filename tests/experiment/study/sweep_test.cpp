// The sweep: shards, -j independence, resume after an interruption, refusal
// to mix configurations, a failed run that spoils nothing, and merge.
#include <fmt/format.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <map>
#include <sstream>

#include "../folders.hpp"
#include "dcabot/analysis/plot.hpp"
#include "dcabot/common/files.hpp"
#include "dcabot/config/load.hpp"
#include "dcabot/record/run_coverage.hpp"
#include "dcabot/study/sweep.hpp"
#include "dcabot/study/top_files.hpp"

namespace dcabot::experiment {
namespace {

namespace fs = std::filesystem;
const fs::path kRoot = DCABOT_SOURCE_DIR;

fs::path temp_dir(const std::string& name) { return testing::temp_dir("sweep", name); }

using testing::tree;

config::Config short_sweep() {
  return config::load_config(
      kRoot / "experiments.yaml",
      {"experiment.medians=[60, 15]", "experiment.runs_per_median=2", "experiment.duration_s=8"});
}

SweepResult run_sweep(const config::Config& c, const fs::path& out, int jobs,
                      std::optional<Shard> shard = std::nullopt, bool force = false,
                      Workers workers = Workers::processes) {
  std::ostringstream log;
  SweepOptions o;
  o.workers = workers;
  o.out = out, o.jobs = jobs, o.shard = shard, o.force = force, o.figures = false, o.log = &log;
  o.progress = ProgressStyle::lines;
  return sweep(c, o);
}

TEST(RunList, SortedByMedianThenRunAndShardedRoundRobin) {
  const auto runs = run_list(short_sweep());
  ASSERT_EQ(runs.size(), 4u);
  EXPECT_EQ(runs[0], (RunKey{15, 0}));
  EXPECT_EQ(runs[1], (RunKey{15, 1}));
  EXPECT_EQ(runs[2], (RunKey{60, 0}));
  const auto shard1 = shard_runs(runs, {1, 3});
  ASSERT_EQ(shard1.size(), 1u);
  EXPECT_EQ(shard1[0], (RunKey{15, 1}));
  EXPECT_EQ(shard_runs(runs, {0, 3}).size(), 2u);
  EXPECT_EQ(parse_shard("2/5").index, 2);
  EXPECT_THROW(parse_shard("5/5"), InputError);
  EXPECT_THROW(parse_shard("1-2"), InputError);
}

class SweepFolders : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    reference_ = new std::map<std::string, std::string>();
    const fs::path dir = temp_dir("j1");
    const auto result = run_sweep(short_sweep(), dir, 1);
    EXPECT_EQ(result.ran, 4);
    *reference_ = tree(dir);
    fs::remove_all(dir);
  }
  static void TearDownTestSuite() { delete reference_; }
  static std::map<std::string, std::string>* reference_;
};
std::map<std::string, std::string>* SweepFolders::reference_ = nullptr;

TEST_F(SweepFolders, HoldsRunsAndAggregates) {
  for (const char* f : {"config.yaml", "truth.csv", "fpfn_by_median.csv", "summary.csv",
                        "fpfn_by_median_truepose.csv", "summary_truepose.csv", "M015/run0/run.done",
                        "M060/run1/fpfn.csv"})
    EXPECT_TRUE(reference_->count(f)) << f;
  EXPECT_EQ(reference_->count("M015/run0/error.txt"), 0u);
}

TEST_F(SweepFolders, TwoWorkerProcessesGiveTheSameBytes) {
  const fs::path dir = temp_dir("j2");
  const auto result = run_sweep(short_sweep(), dir, 2);
  EXPECT_EQ(result.ran, 4);
  EXPECT_EQ(tree(dir), *reference_);
  fs::remove_all(dir);
}

TEST_F(SweepFolders, TwoThreadsGiveTheSameBytes) {
  const fs::path dir = temp_dir("j2threads");
  run_sweep(short_sweep(), dir, 2, std::nullopt, false, Workers::threads);
  EXPECT_EQ(tree(dir), *reference_);
  fs::remove_all(dir);
}

TEST_F(SweepFolders, ShardsPlusMergeGiveTheSameBytes) {
  const fs::path dir = temp_dir("shards");
  for (int i = 0; i < 3; ++i) {
    const auto r = run_sweep(short_sweep(), dir, 1, Shard{i, 3});
    EXPECT_TRUE(r.failures.empty());
  }
  EXPECT_FALSE(fs::exists(dir / "summary.csv"));  // shards write run folders only
  std::ostringstream log;
  const auto merged = merge(dir, false, log);
  EXPECT_TRUE(merged.missing.empty()) << log.str();
  EXPECT_EQ(tree(dir), *reference_);
  fs::remove_all(dir);
}

TEST_F(SweepFolders, ResumeAfterAnInterruptionEndsTheSame) {
  const fs::path dir = temp_dir("resume");
  run_sweep(short_sweep(), dir, 2);
  // As if killed mid-run: one run lost its marker and has a torn file, another
  // left a temporary file behind, and the aggregates were never written.
  fs::remove(dir / "M060/run0/run.done");
  write_file_atomic(dir / "M060/run0/presentations.csv", "t_s,cell,antigen,con");
  write_file_atomic(dir / "M015/run1/mcav.csv.tmp", "partial");
  fs::remove(dir / "M015/run1/run.done");
  fs::remove(dir / "summary.csv");
  const auto resumed = run_sweep(short_sweep(), dir, 1);
  EXPECT_EQ(resumed.skipped, 2);
  EXPECT_EQ(resumed.ran, 2);
  EXPECT_EQ(tree(dir), *reference_);
  std::ostringstream log;
  EXPECT_TRUE(merge(dir, false, log).missing.empty());
  fs::remove(dir / "M015/run0/run.done");
  EXPECT_EQ(merge(dir, false, log).missing.size(), 1u);  // merge names what is incomplete
  fs::remove_all(dir);
}

// issue 12: a run.done is trusted only with the files it lists.
TEST_F(SweepFolders, ResumeRedoesRunsWhoseFilesDifferFromTheirRunDone) {
  const fs::path dir = temp_dir("damaged");
  run_sweep(short_sweep(), dir, 2);
  write_file_atomic(dir / "M015/run0/run.done", "");    // 0 bytes
  fs::remove(dir / "M015/run1/fpfn.csv");               // deleted
  fs::resize_file(dir / "M060/run0/stream.bin", 1000);  // truncated
  std::ostringstream merge_log;
  const auto refused = merge(dir, false, merge_log);
  EXPECT_EQ(refused.missing.size(), 3u);
  for (const char* named : {"M015/run0: run.done: no manifest", "M015/run1: fpfn.csv: missing",
                            "M060/run0: stream.bin: 1000 bytes, run.done says"})
    EXPECT_NE(merge_log.str().find(named), std::string::npos) << named << "\n" << merge_log.str();
  auto resumed = run_sweep(short_sweep(), dir, 2);
  EXPECT_EQ(resumed.skipped, 1);
  EXPECT_EQ(resumed.ran, 3);
  EXPECT_EQ(tree(dir), *reference_);
  // A deleted config.yaml is a damaged run (redone), not "a different configuration".
  fs::remove(dir / "M060/run1/config.yaml");
  resumed = run_sweep(short_sweep(), dir, 2);
  EXPECT_EQ(resumed.ran, 1);
  EXPECT_TRUE(resumed.failures.empty());
  EXPECT_EQ(tree(dir), *reference_);
  fs::remove_all(dir);
}

TEST(SweepModel, ABadTrainingImageLeavesNoFolder) {
  config::Config c = short_sweep();
  c.robot.vision.training_image = "/nonexistent/training.png";
  const fs::path dir = temp_dir("bad_image");
  EXPECT_THROW(run_sweep(c, dir, 1), InputError);
  EXPECT_FALSE(fs::exists(dir));
}

TEST_F(SweepFolders, RefusesToMixConfigurationsUnlessForced) {
  const fs::path dir = temp_dir("mix");
  run_sweep(short_sweep(), dir, 2);
  config::Config other = short_sweep();
  other.dca.cells = 50;
  EXPECT_THROW(run_sweep(other, dir, 2), InputError);
  const auto forced = run_sweep(other, dir, 2, std::nullopt, true);
  EXPECT_EQ(forced.ran, 4);
  EXPECT_NE(read_file(dir / "M015/run0/presentations.csv"),
            reference_->at("M015/run0/presentations.csv"));
  fs::remove_all(dir);
}

TEST_F(SweepFolders, AFailedRunIsReportedAndSpoilsNothingElse) {
  const fs::path dir = temp_dir("fail");
  fs::create_directories(dir);
  write_file_atomic(dir / "M015", "a file where the median's folder should be");
  const auto result = run_sweep(short_sweep(), dir, 2);
  EXPECT_EQ(result.failures.size(), 2u);
  EXPECT_EQ(result.ran, 2);
  EXPECT_EQ(read_file(dir / "M060/run1/presentations.csv"),
            reference_->at("M060/run1/presentations.csv"));
  fs::remove(dir / "M015");
  const auto again = run_sweep(short_sweep(), dir, 2);
  EXPECT_TRUE(again.failures.empty());
  EXPECT_EQ(again.skipped, 2);
  EXPECT_EQ(tree(dir), *reference_);
  fs::remove_all(dir);
}

}  // namespace
}  // namespace dcabot::experiment

namespace dcabot::experiment {
namespace {

// A study (issue 15): two medians x two dca.cells levels, auto planner.
config::Config short_study() {
  return config::load_config(
      kRoot / "experiments.yaml",
      {"experiment.medians=[60, 15]", "experiment.duration_s=8", "sweep.pairing=auto",
       "study.factors.dca.cells=[40, 100]", "study.runs=2"});
}

TEST(StudySweep, ShardsMergeAndResumeGiveTheSameBytesAsOneSweep) {
  const fs::path one = temp_dir("study_one"), sharded = temp_dir("study_shards");
  const auto whole = run_sweep(short_study(), one, 2);
  EXPECT_EQ(whole.ran, 8);
  EXPECT_EQ(whole.simulated, 2);  // one world for all four cells: one simulation per run
  const auto reference = tree(one);
  for (const char* f : {"M015/dca.cells=40/run1/run.done", "M060/dca.cells=100/run0/fpfn.csv",
                        "summary.csv", "comparisons.csv", "coverage.csv", "report.md"})
    EXPECT_TRUE(reference.count(f)) << f;
  for (int i = 0; i < 3; ++i)
    run_sweep(short_study(), sharded, 1, Shard{i, 3}, false, Workers::threads);
  std::ostringstream log;
  EXPECT_TRUE(merge(sharded, false, log).missing.empty()) << log.str();
  EXPECT_EQ(tree(sharded), reference);
  // Killed mid-study: a replayed run lost its marker, a simulated one its stream.
  fs::remove(one / "M015/dca.cells=100/run0/run.done");
  fs::remove(one / "M060/dca.cells=40/run1/stream.bin");
  const auto resumed = run_sweep(short_study(), one, 2);
  EXPECT_EQ(resumed.skipped, 6);
  EXPECT_EQ(resumed.ran, 2);
  EXPECT_EQ(tree(one), reference);
  fs::remove_all(one), fs::remove_all(sharded);
}

TEST(StudySweep, EachLevelOfAFactorGetsItsOwnFigure4InTheReport) {
  // classifier.kind as a factor (issue 17): one Figure 4 per kind, its lines the medians.
  const fs::path dir = temp_dir("study_kinds");
  std::ostringstream log;
  SweepOptions o;
  o.out = dir, o.jobs = 2, o.log = &log, o.progress = ProgressStyle::lines;
  const SweepResult result =
      sweep(config::load_config(kRoot / "experiments.yaml",
                                {"experiment.medians=[60, 15]", "experiment.duration_s=8",
                                 "study.factors.classifier.kind=[dca, "
                                 "threshold]",
                                 "study.runs=1"}),
            o);
  EXPECT_TRUE(result.failures.empty()) << log.str();
  const std::string report = read_file(dir / "report.md");
  for (const char* kind : {"dca", "threshold"}) {
    const std::string name = std::string("figure4_classifier.kind_") + kind;
    EXPECT_NE(report.find("(" + name + ".png)"), std::string::npos) << name;
    EXPECT_NE(report.find("(" + name + "_truepose.png)"), std::string::npos) << name;
    const std::string gp = read_file(dir / (name + ".gp"));
    EXPECT_NE(gp.find("classifier.kind=" + std::string(kind)), std::string::npos) << gp;
    EXPECT_NE(gp.find("title \"M15\""), std::string::npos) << gp;  // the lines are the medians
    EXPECT_NE(gp.find("title \"M60\""), std::string::npos) << gp;
    EXPECT_EQ(gp.find("title \"M15 classifier"), std::string::npos) << gp;
  }
  EXPECT_FALSE(fs::exists(dir / "figure4_dca.migration.median_15.gp"));  // the median has Figure 4
  fs::remove_all(dir);
}

TEST(StudySweep, AChangingWorldGetsItsTruthAndRatesPerEpoch) {
  // A's mark taken away at 4 s of 8: two epochs, in truth_epochs.csv and
  // epochs.csv (one row per epoch and rate), both listed in sweep.files.
  const fs::path dir = temp_dir("study_epochs");
  fs::create_directories(dir);
  std::string scenario = read_file(kRoot / "scenarios/oates2007.yaml");
  scenario += "events: [{t_s: 4, object: A, action: anomalous, anomalous: false}]\n";
  write_file_atomic(dir / "unmarked.yaml", scenario);
  std::ostringstream log;
  SweepOptions o;
  o.out = dir / "sweep", o.jobs = 2, o.log = &log, o.progress = ProgressStyle::lines;
  o.figures = analysis::gnuplot_available();
  const SweepResult result =
      sweep(config::load_config(kRoot / "experiments.yaml",
                                {"experiment.medians=[30]", "experiment.duration_s=8",
                                 "study.runs=2", "scenario=" + (dir / "unmarked.yaml").string()}),
            o);
  EXPECT_TRUE(result.failures.empty()) << log.str();
  const std::string epochs = read_file(dir / "sweep/truth_epochs.csv");
  EXPECT_EQ(epochs.substr(0, epochs.find('\n', epochs.find('\n') + 1)),
            "epoch,start_s,end_s,sample_s,types,anomalous\n0,0.000,4.000,2.000,1200,84");
  EXPECT_NE(epochs.find("\n1,4.000,8.000,6.000,1200,0\n"), std::string::npos) << epochs;
  const std::string rates = read_file(dir / "sweep/epochs.csv");
  EXPECT_EQ(std::count(rates.begin(), rates.end(), '\n'), 5);  // header + 2 epochs x fp, fn
  EXPECT_NE(rates.find("\n30,1,4.000,8.000,fp,"), std::string::npos) << rates;
  const std::string own = read_file(dir / "sweep" / kSweepFilesFile);
  for (const char* name : {"truth_epochs.csv", "epochs.csv", "epochs_truepose.csv"})
    EXPECT_NE(own.find(std::string("\n") + name + "\n"), std::string::npos) << name;
  if (o.figures) {
    EXPECT_TRUE(fs::is_regular_file(dir / "sweep/truth_epochs.png"));
  }
  fs::remove_all(dir);
}

TEST_F(SweepFolders, AFileWhereARunFolderBelongsIsRefusedAndKept) {
  const fs::path dir = temp_dir("file_at_run");
  fs::create_directories(dir / "M060");
  write_file_atomic(dir / "M060/run1", "someone's notes");
  EXPECT_THROW(run_sweep(short_sweep(), dir, 1), InputError);
  EXPECT_EQ(read_file(dir / "M060/run1"), "someone's notes");
  EXPECT_FALSE(fs::exists(dir / "M015/run0"));  // refused before any run
  fs::remove_all(dir);
}

TEST_F(SweepFolders, MergeNamesWhatTheDesignDoesNotAndLeavesItAlone) {
  const fs::path dir = temp_dir("foreign");
  run_sweep(short_sweep(), dir, 1);
  fs::create_directories(dir / "M120");
  fs::copy(dir / "M015/run0", dir / "M120/run0");  // a complete run of another sweep
  write_file_atomic(dir / "M015/notes.txt", "x");
  std::ostringstream log;
  merge(dir, false, log);
  EXPECT_NE(log.str().find("merge: M120/: not part of this sweep's design"), std::string::npos)
      << log.str();
  EXPECT_NE(log.str().find("merge: M015/notes.txt: not part of"), std::string::npos) << log.str();
  EXPECT_TRUE(fs::exists(dir / "M120/run0/run.done"));
  EXPECT_EQ(read_file(dir / "summary.csv"), reference_->at("summary.csv"));
  fs::remove_all(dir);
}

// coverage.csv's row of a run: "M015,0,0.631240,309,1200,27,84".
std::string coverage_row(const std::string& cell, int run, const RunDoneCoverage& c) {
  return fmt::format("{},{},{},{},{},{},{}", cell, run, format_fixed(*c.area->fraction(), 6),
                     c.types.presented_types, c.types.model_types, c.types.presented_anomalous,
                     c.types.anomalous_types);
}

TEST_F(SweepFolders, MergeTakesCoverageFromRunDoneElseFromTheRunsFiles) {
  const fs::path dir = temp_dir("coverage");
  run_sweep(short_sweep(), dir, 1);
  // Every row of coverage.csv is what its run's run.done says.
  std::istringstream rows(read_file(dir / "coverage.csv"));
  std::string row;
  std::getline(rows, row);
  int n = 0;
  for (; std::getline(rows, row); ++n) {
    const std::string cell = row.substr(0, row.find(','));
    const int run = std::stoi(row.substr(cell.size() + 1));
    const auto c = read_run_coverage(dir / cell / fmt::format("run{}", run));
    ASSERT_TRUE(c && c->area) << row;
    EXPECT_EQ(row, coverage_row(cell, run, *c));
    EXPECT_GT(c->types.presented_types, 0U);
  }
  EXPECT_EQ(n, 4);
  // Run.done files without coverage (an older dcabot): merge computes it from
  // trajectory.csv and presentations.csv, and the same bytes come out.
  for (const char* run : {"M015/run0", "M015/run1", "M060/run0", "M060/run1"}) {
    std::string text = read_file(dir / run / kRunDoneFile);
    const auto from = text.find("coverage_area: "), to = text.find("files:\n");
    ASSERT_NE(from, std::string::npos);
    write_file_atomic(dir / run / kRunDoneFile, text.erase(from, to - from));
    ASSERT_FALSE(read_run_coverage(dir / run));
  }
  std::ostringstream log;
  EXPECT_TRUE(merge(dir, false, log).missing.empty()) << log.str();
  EXPECT_NE(log.str().find("merge: 4 of the runs (M015/run0 first) have a run.done without "
                           "coverage (an older dcabot)"),
            std::string::npos)
      << log.str();
  for (const char* f : {"coverage.csv", "summary.csv", "report.md"})
    EXPECT_EQ(read_file(dir / f), reference_->at(f)) << f;
  // A damaged coverage line is refused, naming it.
  std::string text = read_file(dir / "M060/run1" / kRunDoneFile);
  write_file_atomic(
      dir / "M060/run1" / kRunDoneFile,
      text.insert(text.find("files:\n"), "coverage_area: lots\ncoverage_types: {}\n"));
  EXPECT_THROW(merge(dir, false, log), InputError);
  fs::remove_all(dir);
}

}  // namespace
}  // namespace dcabot::experiment
