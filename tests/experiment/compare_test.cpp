// dcabot compare: one simulation per run index, each kind replayed on it;
// kind dca is the simulation's own run, a deciding kind's MCAV is the
// copy-weighted fraction of its anomalous cycles, and the CSVs' statistics
// are the hand-computed ones.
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
  const CompareResult r = compare_classifiers(c, o);
  EXPECT_EQ(r.simulated, 2);
  ASSERT_EQ(r.rates.size(), 2U);
  for (const char* f : {"presentations.csv", "mcav.csv", "fpfn.csv", "fpfn_truepose.csv",
                        "signals.csv", "config.yaml"})
    EXPECT_EQ(read_file(dir / "dca/M030/run1" / f), read_file(dir / "sim/M030/run1" / f)) << f;

  // The threshold kind by hand from the recorded stream: PAMP >= 20 and safe < 20.
  const CycleStream stream = read_cycle_stream(dir / "sim/M030/run0" / kStreamFile);
  std::map<std::uint64_t, std::pair<double, double>> copies;  // anomalous, all
  for (const StreamRecord& s : stream.records) {
    auto& [anomalous, all] = copies[s.antigen];
    anomalous += s.pamp >= 20 && s.safe < 20 ? s.copies : 0;
    all += s.copies;
  }
  // The score's input: presentations.csv, whose context fraction per type is its MCAV.
  std::map<std::uint64_t, std::pair<double, double>> presented;  // mature, all
  for (const auto& p :
       analysis::read_presentations(dir / "threshold/M030/run0/presentations.csv")) {
    ASSERT_EQ(p.cell, -1);
    presented[p.antigen].first += p.context;
    presented[p.antigen].second += 1;
  }
  ASSERT_EQ(presented.size(), copies.size());
  for (const auto& [antigen, counts] : copies) EXPECT_EQ(presented.at(antigen), counts) << antigen;
  EXPECT_NE(read_file(dir / "summary_by_kind.csv").find("threshold,final_fn_rate,2,"),
            std::string::npos);
  EXPECT_NE(read_file(dir / "comparisons.csv").find("threshold,dca,final_fp_rate,"),
            std::string::npos);
  // Again: the simulations are reused, the replays give the same numbers.
  const std::string summary = read_file(dir / "summary_by_kind.csv");
  EXPECT_EQ(compare_classifiers(c, o).simulated, 0);
  EXPECT_EQ(read_file(dir / "summary_by_kind.csv"), summary);
  fs::remove_all(dir);
}

TEST(Compare, CsvStatisticsAreTheHandComputedOnes) {
  KindRates dca{ClassifierKind::dca, {0.1, 0.1}, {0.5, std::nullopt}, {0.1, 0.1}, {0.5, 0.5}};
  KindRates fuzzy{ClassifierKind::fuzzy, {0.2, 0.4}, {0.5, 0.5}, {0.1, 0.1}, {0.5, 0.5}};
  const std::string summary = summary_by_kind_csv({dca, fuzzy});
  // Mean 0.3, sd 0.141421, half-width t(0.975, 1) = 12.7062 x 0.141421 / sqrt 2 = 1.270620.
  EXPECT_NE(summary.find("fuzzy,final_fp_rate,2,0,0.300000,0.141421,-0.970620,1.570620\n"),
            std::string::npos)
      << summary;
  EXPECT_NE(summary.find("dca,final_fn_rate,1,1,0.500000,,,\n"), std::string::npos) << summary;
  const std::string comparisons = comparisons_csv({dca, fuzzy}, 7);
  // Differences 0.1 and 0.3: mean 0.2, the same half-width; sign flips: |sums| 0.4, 0.2, 0.2,
  // 0.4, so p = 2 / 4.
  EXPECT_NE(comparisons.find(
                "fuzzy,dca,final_fp_rate,2,0.200000,-1.070620,1.470620,0.500000,sign_flip_exact\n"),
            std::string::npos)
      << comparisons;
  EXPECT_NE(comparisons.find("fuzzy,dca,final_fn_rate,1,0.000000,,,1.000000,sign_flip_exact\n"),
            std::string::npos)
      << comparisons;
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
