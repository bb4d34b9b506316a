// dcabot compare is a study of classifier.kind at one median: one simulation
// per run index, each other kind replayed on it; a deciding kind's MCAV is
// the copy-weighted fraction of its anomalous cycles.
#include "dcabot/experiment/compare.hpp"

#include <gtest/gtest.h>

#include <map>
#include <sstream>
#include <utility>

#include "dcabot/analysis/run_files.hpp"
#include "dcabot/common/error.hpp"
#include "dcabot/common/files.hpp"
#include "dcabot/config/load.hpp"
#include "dcabot/experiment/cycle_stream.hpp"
#include "folders.hpp"

namespace dcabot::experiment {
namespace {

namespace fs = std::filesystem;
const fs::path kRoot = DCABOT_SOURCE_DIR;
using config::ClassifierKind;

TEST(Compare, IsAStudyOfTheKindAtTheConfiguredMedian) {
  const config::Config base = config::load_config(kRoot / "experiments.yaml");
  CompareOptions o;
  o.kinds = {ClassifierKind::threshold, ClassifierKind::dca};
  o.runs = 7;
  const config::Config c = compare_study(base, o);
  ASSERT_TRUE(c.study);
  ASSERT_EQ(c.study->factors.size(), 1u);
  EXPECT_EQ(c.study->factors[0].key, "classifier.kind");
  EXPECT_EQ(c.study->factors[0].levels, (std::vector<std::string>{"threshold", "dca"}));
  EXPECT_EQ(c.study->runs, 7);
  EXPECT_EQ(c.experiment.medians, std::vector<int>{30});  // dca.migration.median
  EXPECT_EQ(c.sweep.pairing, config::Pairing::automatic);
  EXPECT_EQ(fs::path(c.experiment.output), fs::path(base.experiment.output) / "compare");
  EXPECT_EQ(compare_study(base, {}).study->factors[0].levels,
            (std::vector<std::string>{"dca", "ddca", "threshold", "fuzzy"}));  // no MLP model
  const config::Config study =
      config::load_config(kRoot / "experiments.yaml", {"study.factors.dca.cells=[50, 100]"});
  EXPECT_THROW(compare_study(study, o), InputError);  // a study of its own: run the sweep
}

TEST(Compare, StudyRunsOfTheFileOrSetIsTheRunsPerKind) {
  // --set study.runs=2 made 3 runs per kind (experiment.runs_per_median).
  const config::Config two = config::load_config(kRoot / "experiments.yaml", {"study.runs=2"});
  EXPECT_EQ(compare_study(two, {}).study->runs, 2);
  EXPECT_EQ(config::study_run_count(compare_study(two, {})), 4 * 2);
  CompareOptions o;
  o.runs = 5;  // --runs wins where no study.runs was set (the CLI refuses both)
  EXPECT_EQ(compare_study(two, o).study->runs, 5);
  const config::Config none = config::load_config(kRoot / "experiments.yaml");
  EXPECT_EQ(config::study_run_count(compare_study(none, {})), 4 * 3);  // runs_per_median
}

TEST(Compare, EveryKindOnTheSameSimulation) {
  const config::Config c =
      config::load_config(kRoot / "experiments.yaml", {"experiment.duration_s=8"});
  const fs::path dir = testing::temp_dir("compare", "two");
  CompareOptions o;
  o.kinds = {ClassifierKind::dca, ClassifierKind::threshold};
  o.out = dir;
  o.runs = 2;
  o.jobs = 2;
  o.figures = false;
  std::ostringstream log;
  o.log = &log;
  const SweepResult r = compare_classifiers(c, o);
  EXPECT_TRUE(r.failures.empty()) << log.str();
  EXPECT_EQ(r.ran, 4);
  EXPECT_EQ(r.simulated, 2);  // one per run index; threshold replayed on it
  const fs::path dca = dir / "M030/classifier.kind=dca",
                 threshold = dir / "M030/classifier.kind=threshold";
  for (const char* f : {"signals.csv", "trajectory.csv"})
    EXPECT_EQ(read_file(dca / "run1" / f), read_file(threshold / "run1" / f)) << f;

  // The threshold kind by hand from the recorded stream: PAMP >= 20 and safe < 20.
  const CycleStream stream = read_cycle_stream(dca / "run0" / kStreamFile);
  std::map<std::uint64_t, std::pair<double, double>> copies;  // anomalous, all
  for (const StreamRecord& s : stream.records) {
    auto& [anomalous, all] = copies[s.antigen];
    anomalous += s.pamp >= 20 && s.safe < 20 ? s.copies : 0;
    all += s.copies;
  }
  // The score's input: presentations.csv, whose context fraction per type is its MCAV.
  std::map<std::uint64_t, std::pair<double, double>> presented;  // mature, all
  for (const auto& p : analysis::read_presentations(threshold / "run0/presentations.csv")) {
    ASSERT_EQ(p.cell, -1);
    presented[p.antigen].first += p.context;
    presented[p.antigen].second += 1;
  }
  ASSERT_EQ(presented.size(), copies.size());
  for (const auto& [antigen, counts] : copies) EXPECT_EQ(presented.at(antigen), counts) << antigen;
  const std::string summary = read_file(dir / "summary.csv");
  EXPECT_NE(summary.find("\n30,threshold,2,2,"), std::string::npos) << summary;
  EXPECT_NE(read_file(dir / "comparisons.csv")
                .find("classifier.kind,dca,threshold,dca.migration.median=30,final_fp,2,"),
            std::string::npos);
  // Again: nothing is run, the tables are the same.
  const SweepResult again = compare_classifiers(c, o);
  EXPECT_EQ(again.ran, 0);
  EXPECT_EQ(again.skipped, 4);
  EXPECT_EQ(read_file(dir / "summary.csv"), summary);
  fs::remove_all(dir);
}

TEST(Compare, KindsAreParsedAndBadOnesNamed) {
  EXPECT_EQ(parse_kinds("fuzzy,dca"),
            (std::vector<ClassifierKind>{ClassifierKind::fuzzy, ClassifierKind::dca}));
  EXPECT_THROW(parse_kinds("dca,neural"), InputError);
  EXPECT_THROW(parse_kinds("dca,dca"), InputError);
  EXPECT_THROW(parse_kinds(""), InputError);
}

}  // namespace
}  // namespace dcabot::experiment
