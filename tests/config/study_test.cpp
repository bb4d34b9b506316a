// The study section: factors over any key with the key's own typing, errors
// located where the factor or level is written, --set study.*, and the
// section written back so that reading it gives the same design.
#include "dcabot/config/study.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "dcabot/config/load.hpp"

namespace dcabot::config {
namespace {

const std::filesystem::path kRoot = DCABOT_SOURCE_DIR;

std::string rejection(const std::string& yaml, const std::vector<std::string>& overrides = {}) {
  try {
    parse_config(yaml, "study.yaml", kRoot, overrides);
  } catch (const InputError& e) {
    return e.what();
  }
  return "accepted";
}

using ::testing::HasSubstr;

TEST(Study, FactorsKeepTheirOrderAndLevels) {
  const Config c = parse_config(
      "study:\n  factors:\n    sensors.encoders.scale_error_sigma: [0.001, 0.01]\n"
      "    dca.migration.median: [15, 30]\n  runs: 30\n",
      "study.yaml", kRoot);
  ASSERT_TRUE(c.study);
  ASSERT_EQ(c.study->factors.size(), 2u);
  EXPECT_EQ(c.study->factors[0].key, "sensors.encoders.scale_error_sigma");
  EXPECT_EQ(c.study->factors[0].levels, (std::vector<std::string>{"0.001", "0.01"}));
  EXPECT_EQ(c.study->factors[1].key, kMedianKey);
  EXPECT_EQ(c.study->runs, 30);
  EXPECT_EQ(study_run_count(c), 2 * 2 * 30);
  // Written back and read again: the same design.
  const Config again = parse_config(to_yaml(c), "again.yaml", kRoot);
  ASSERT_TRUE(again.study);
  EXPECT_EQ(again.study->factors[1].levels, c.study->factors[1].levels);
  EXPECT_EQ(to_yaml(again), to_yaml(c));
}

TEST(Study, WithoutAStudyNothingIsWrittenAndTheMediansAreTheDesign) {
  const Config c = load_config(kRoot / "experiments.yaml");
  EXPECT_FALSE(c.study);
  EXPECT_EQ(to_yaml(c).find("study"), std::string::npos);
  EXPECT_EQ(study_run_count(c), 5 * 3);
}

TEST(Study, SetAddsFactorsAndRuns) {
  const Config c = load_config(kRoot / "experiments.yaml",
                               {"study.runs=100", "study.factors.dca.cells=[50,100,200]"});
  ASSERT_TRUE(c.study);
  EXPECT_EQ(c.study->runs, 100);
  ASSERT_EQ(c.study->factors.size(), 1u);
  EXPECT_EQ(c.study->factors[0].levels, (std::vector<std::string>{"50", "100", "200"}));
  EXPECT_EQ(study_run_count(c), 5 * 3 * 100);
}

TEST(Study, LevelsGetTheKeysOwnTypingWhereTheyAreWritten) {
  EXPECT_EQ(rejection("study:\n  factors:\n    dca.cells: [50, lots]\n"),
            "study.yaml:3:21: dca.cells: expected an integer in 1..100000, got lots");
  EXPECT_EQ(rejection("study:\n  factors:\n    dca.cells: [50, 0]\n"),
            "study.yaml:3:21: dca.cells: expected an integer in 1..100000, got 0");
  EXPECT_THAT(rejection("", {"study.factors.sensors.noise=[true, maybe]"}),
              HasSubstr("--set: sensors.noise: expected true or false, got maybe"));
}

TEST(Study, BadFactorsAreRefusedWithTheirPlace) {
  EXPECT_EQ(rejection("study:\n  factors:\n    dca.cels: [1]\n"),
            "study.yaml:3:5: study.factors.dca.cels: unknown key: a factor must be a "
            "configuration key");
  EXPECT_EQ(rejection("study:\n  factors:\n    dca.cells: []\n"),
            "study.yaml:3:16: study.factors.dca.cells: expected a list of at least one level, got "
            "an empty list");
  EXPECT_THAT(rejection("study:\n  factors:\n    dca.cells: [1]\n    dca.cells: [2]\n"),
              HasSubstr("study.yaml:4:5: dca.cells: duplicate key"));
  EXPECT_THAT(rejection("study:\n  factors:\n    dca.cells: [5, 5]\n"),
              HasSubstr("study.factors.dca.cells[1]: 5 is listed twice"));
  EXPECT_THAT(rejection("study:\n  factors:\n    dca.cells: 5\n"),
              HasSubstr("expected a list of at least one level, got 5"));
  EXPECT_THAT(rejection("study:\n  factors:\n    dca: [1]\n"), HasSubstr("a section, not a key"));
  EXPECT_THAT(rejection("study:\n  factors:\n    experiment.medians: [[1]]\n"),
              HasSubstr("vary dca.migration.median"));
  EXPECT_THAT(rejection("study:\n  factors:\n    sweep.pairing: [auto]\n"),
              HasSubstr("cannot be a factor"));
  EXPECT_THAT(rejection("study:\n  runs: 0\n"),
              HasSubstr("study.yaml:2:9: study.runs: expected an integer in 1..100000, got 0"));
  EXPECT_THAT(rejection("study:\n  replicates: 3\n"),
              HasSubstr("study.yaml:2:3: study.replicates: unknown key"));
  EXPECT_THAT(rejection("study: 3\n"), HasSubstr("study: expected a mapping of keys"));
  EXPECT_THAT(rejection("", {"study.factors.dca.cells=[]"}),
              HasSubstr("--set: study.factors.dca.cells: expected a list of at least one level"));
}

}  // namespace
}  // namespace dcabot::config
