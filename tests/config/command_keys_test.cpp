// Settings a command would accept and then ignore are refused: the keys each
// command does not use, an option and a --set of one key, a --set of a key
// a study factor varies; and study levels equal by value are one level.
#include "dcabot/config/command_keys.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "dcabot/config/load.hpp"

namespace dcabot::config {
namespace {

using ::testing::HasSubstr;

const std::filesystem::path kRoot = DCABOT_SOURCE_DIR;

std::string refusal(std::string_view command, const std::vector<GivenSetting>& given) {
  try {
    check_settings(command, given);
  } catch (const InputError& e) {
    return e.what();
  }
  return "accepted";
}

TEST(CommandKeys, EachCommandRefusesTheKeysItIgnores) {
  // The campaign's cases: each was accepted, written into config.yaml and ignored.
  EXPECT_EQ(refusal("run", settings_of({"study.runs=2"})),
            "--set study.runs=2: `dcabot run` does not use study.runs (a study is run by "
            "`dcabot sweep`)");
  EXPECT_THAT(refusal("replay", settings_of({"study.factors.dca.cells=[5,6]"})),
              HasSubstr("`dcabot replay` does not use study.factors.dca.cells"));
  EXPECT_THAT(refusal("sweep", settings_of({"dca.migration.median=60"})),
              HasSubstr("`dcabot sweep` does not use dca.migration.median (a sweep's medians are "
                        "experiment.medians"));
  EXPECT_THAT(refusal("calibrate", {{"--duration 5", "experiment.duration_s"}}),
              HasSubstr("--duration 5: `dcabot calibrate` does not use experiment.duration_s "
                        "(the walk's length is --walk)"));
  EXPECT_THAT(refusal("dca", settings_of({"classifier.kind=fuzzy"})),
              HasSubstr("`dcabot dca` does not use classifier.kind"));
  EXPECT_THAT(refusal("compare", settings_of({"classifier.kind=fuzzy"})),
              HasSubstr("compare varies it (--kinds)"));
  // Cases of our own: a whole section, and keys under a refused section.
  EXPECT_THAT(refusal("calibrate", settings_of({"dca={cells: 5}"})),
              HasSubstr("`dcabot calibrate` does not use dca"));
  EXPECT_THAT(refusal("run", settings_of({"sweep.pairing=paired"})),
              HasSubstr("`dcabot run` does not use sweep.pairing"));
  EXPECT_THAT(refusal("dca", settings_of({"analysis.report_period_s=2"})),
              HasSubstr("reads only dca.*, experiment.seed and analysis.mcav_threshold"));
  EXPECT_THAT(refusal("train", settings_of({"experiment.runs_per_median=9"})),
              HasSubstr("training runs are --runs"));
}

TEST(CommandKeys, KeysACommandUsesPass) {
  EXPECT_EQ(refusal("run", settings_of({"dca.migration.median=60", "experiment.duration_s=5"})),
            "accepted");
  EXPECT_EQ(refusal("sweep", settings_of({"study.runs=2", "experiment.medians=[30]"})), "accepted");
  EXPECT_EQ(refusal("dca", settings_of({"dca.cells=50", "experiment.seed=3",
                                        "analysis.mcav_threshold=0.5"})),
            "accepted");
  EXPECT_EQ(refusal("compare", settings_of({"study.runs=2", "dca.migration.median=60"})),
            "accepted");
  // A prefix of a key's name is not the key: experiment.mediansx is not under experiment.medians.
  EXPECT_FALSE(unused_by("run", "experiment.mediansx"));
  EXPECT_TRUE(unused_by("run", "experiment.medians"));
  EXPECT_FALSE(unused_by("plot", "dca.cells"));  // a command without a table uses every key
}

TEST(CommandKeys, AnOptionAndASetOfOneKeyConflictWhateverTheValues) {
  EXPECT_EQ(refusal("run", {{"--median 60", "dca.migration.median"},
                            {"--set dca.migration.median=60", "dca.migration.median"}}),
            "--median 60 and --set dca.migration.median=60 both set dca.migration.median: give "
            "one");
  // A --set of the section holding the option's key conflicts too.
  EXPECT_THAT(refusal("run", {{"--duration 5", "experiment.duration_s"},
                              {"--set experiment={duration_s: 6}", "experiment"}}),
              HasSubstr("both set experiment.duration_s: give one"));
  EXPECT_THAT(
      refusal("compare", {{"--runs 2", "study.runs"}, {"--set study.runs=3", "study.runs"}}),
      HasSubstr("--runs 2 and --set study.runs=3 both set study.runs"));
  // Two --set of one key keep their rule (the last wins); different keys never conflict.
  EXPECT_EQ(refusal("run", settings_of({"dca.cells=5", "dca.cells=6"})), "accepted");
  EXPECT_EQ(refusal("run", {{"--median 60", "dca.migration.median"},
                            {"--set dca.migration.spread=0.3", "dca.migration.spread"}}),
            "accepted");
}

TEST(CommandKeys, ASettingOfAKeyAFactorVariesIsRefused) {
  const Config c = parse_config("study:\n  factors:\n    experiment.duration_s: [10, 20]\n",
                                "study.yaml", kRoot);
  try {
    check_not_varied(c, {{"--duration 5", "experiment.duration_s"}});
    ADD_FAILURE() << "accepted";
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(),
                 "--duration 5: study.factors.experiment.duration_s varies experiment.duration_s, "
                 "so its levels would win: drop one");
  }
  EXPECT_THROW(check_not_varied(c, settings_of({"experiment={duration_s: 3}"})), InputError);
  EXPECT_NO_THROW(check_not_varied(c, settings_of({"experiment.seed=3"})));
}

std::string rejection(const std::string& yaml) {
  try {
    parse_config(yaml, "study.yaml", kRoot);
  } catch (const InputError& e) {
    return e.what();
  }
  return "accepted";
}

TEST(StudyLevels, LevelsEqualByValueAreOneLevel) {
  EXPECT_EQ(rejection("study:\n  factors:\n    analysis.mcav_threshold: [0.5, 0.50]\n"),
            "study.yaml:3:36: study.factors.analysis.mcav_threshold[1]: 0.50 is the same value "
            "as 0.5 (level 0): a level is listed twice");
  EXPECT_THAT(rejection("study:\n  factors:\n    analysis.mcav_threshold: [0.3, 0.4, 3e-1]\n"),
              HasSubstr("[2]: 3e-1 is the same value as 0.3 (level 0)"));
  EXPECT_THAT(rejection("study:\n  factors:\n    dca.migration.median: [30, 30.0]\n"),
              HasSubstr("[1]: 30.0 is the same value as 30 (level 0)"));
  // Of our own: a list level, and a path written two ways.
  EXPECT_THAT(rejection("study:\n  factors:\n    dca.weights.csm: [[2, 1, 2], [2.0, 1, 2e0]]\n"),
              HasSubstr("is the same value as [2, 1, 2]"));
  EXPECT_THAT(
      rejection("study:\n  factors:\n    robot.vision.training_image: "
                "[scenarios/pink_training.png, scenarios/../scenarios/pink_training.png]\n"),
      HasSubstr("[1]: scenarios/../scenarios/pink_training.png is the same value as "
                "scenarios/pink_training.png (level 0)"));
  // Levels that differ by value pass, texts that differ only in case too.
  EXPECT_EQ(rejection("study:\n  factors:\n    analysis.mcav_threshold: [0.5, 0.55]\n"
                      "    experiment.name: [a, A]\n"),
            "accepted");
}

}  // namespace
}  // namespace dcabot::config
