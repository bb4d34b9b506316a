// A design's folder names are checked before anything runs (levels sharing a
// folder, a level too long for one), its size is bounded before it is
// expanded, and cells that differ only in analysis or classifier keys share
// one RunModel whose theory is each cell's own.
#include "dcabot/study/design.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <sstream>

#include "../folders.hpp"
#include "dcabot/analysis/theory.hpp"
#include "dcabot/config/load.hpp"
#include "dcabot/study/sweep.hpp"

namespace dcabot::experiment {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;
const fs::path kRoot = DCABOT_SOURCE_DIR;

config::Config base(std::vector<std::string> extra) {
  std::vector<std::string> sets{"experiment.medians=[30]", "experiment.runs_per_median=1",
                                "experiment.duration_s=1"};
  sets.insert(sets.end(), extra.begin(), extra.end());
  return config::load_config(kRoot / "experiments.yaml", sets);
}

std::string refusal(const config::Config& c) {
  try {
    make_design(c, false);
  } catch (const InputError& e) {
    return e.what();
  }
  return "accepted";
}

TEST(DesignFolders, LevelsThatShareAFolderAreRefusedBeforeAnyModel) {
  EXPECT_EQ(refusal(base({"study.factors.experiment.name=[a/b, a_b]"})),
            "--set: study.factors.experiment.name[1]: levels a/b and a_b would share the folder "
            "experiment.name=a_b (characters other than letters, digits and . - + become _): "
            "make them differ in those");
  // Of our own: a space and a colon both become '_'; so do two different non-ASCII letters.
  EXPECT_THAT(refusal(base({"study.factors.experiment.name=[\"x y\", \"x:y\"]"})),
              HasSubstr("levels x y and x:y would share the folder experiment.name=x_y"));
  EXPECT_THAT(refusal(base({"study.factors.experiment.name=[\"\xc3\xa9\", \"\xc3\xa8\"]"})),
              HasSubstr("would share the folder"));
  // Distinct folder names pass; '.', '-' and '+' are kept.
  EXPECT_EQ(refusal(base({"study.factors.experiment.name=[a.b, a-b, a+b, a_b]"})), "accepted");
}

TEST(DesignFolders, ALevelTooLongForItsFolderOrFigureNamesIsRefusedBeforeAnyRun) {
  // The level's Figure 4 files are the longest names it makes: figure4_KEY_LEVEL
  // and, while gnuplot draws, figure4_KEY_LEVEL_truepose.gp.run.tmp.
  const std::size_t frame =
      std::string("figure4_p3dx.port_").size() + std::string("_truepose.gp.run.tmp").size();
  const std::string longest(255 - frame, 'x');
  EXPECT_EQ(refusal(base({"study.factors.p3dx.port=[a, " + longest + "]"})), "accepted");
  EXPECT_THAT(refusal(base({"study.factors.p3dx.port=[a, " + longest + "y]"})),
              HasSubstr("study.factors.p3dx.port[1]: the level's figure files would be named "
                        "with 256 bytes (at most 255)"));
  // Its folder is checked first: p3dx.port=LEVEL over 255 bytes names the folder.
  const std::string too_long(256 - std::string("p3dx.port=").size(), 'x');
  EXPECT_THAT(refusal(base({"study.factors.p3dx.port=[a, " + too_long + "]"})),
              HasSubstr("study.factors.p3dx.port[1]: the level's folder name would be 256 bytes "
                        "(at most 255)"));
}

TEST(DesignSize, ASweepOverTheBoundIsRefusedBeforeTheDesignIsExpanded) {
  // 100 x 100 x 100 levels: counting them is instant; expanding them was not.
  std::string levels = "[";
  for (int i = 1; i <= 100; ++i) levels += (i > 1 ? "," : "") + std::to_string(i);
  levels += "]";
  const config::Config c = base({"study.factors.dca.cells=" + levels,
                                 "study.factors.sensors.laser.noise_sigma_m=[0.001,0.002]",
                                 "study.factors.dca.migration.spread=" + std::string("[0.1,0.2]")});
  EXPECT_EQ(config::study_runs(c), 100.0 * 2 * 2);
  const fs::path out = testing::temp_dir("design", "bound");
  SweepOptions o;
  o.out = out;
  o.max_runs = 399;
  std::ostringstream log;
  o.log = &log;
  try {
    sweep(c, o);
    ADD_FAILURE() << "accepted";
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr("the design has 400 runs (cells x runs per cell), more than "
                                    "the bound of 399"));
    EXPECT_THAT(e.what(), HasSubstr("sweep --max-runs N"));
  }
  EXPECT_FALSE(fs::exists(out));
  EXPECT_EQ(SweepOptions{}.max_runs, 10000);
}

TEST(DesignModels, CellsDifferingOnlyInAnalysisAndClassifierKeysShareOneModel) {
  const Design d = make_design(base({"study.factors.analysis.mcav_threshold=[0.2, 0.6, 0.9]",
                                     "study.factors.analysis.truth_range_mm=[600, 1200]",
                                     "study.factors.classifier.kind=[dca, threshold]",
                                     "study.factors.analysis.report_period_s=[1, 2]"}),
                               false);
  ASSERT_EQ(d.cells.size(), 3u * 2 * 2 * 2);
  ASSERT_EQ(d.models.size(), 1u);
  for (const Cell& cell : d.cells) {
    EXPECT_EQ(cell.model, 0u);
    // Each cell's theory is the one computed for its own analysis settings alone.
    const analysis::TheoreticalModel own = analysis::compute_theory(
        cell.config.scenario, cell.config.robot.antigen, cell.config.analysis);
    const analysis::TheoreticalModel& shared = d.models[0]->theory(cell.config);
    ASSERT_EQ(shared.entries.size(), own.entries.size());
    for (std::size_t i = 0; i < own.entries.size(); ++i) {
      EXPECT_EQ(shared.entries[i].mcav, own.entries[i].mcav);
      EXPECT_EQ(shared.entries[i].anomalous, own.entries[i].anomalous);
    }
  }
  // The threshold matters: more anomalous types at 0.2 than at 0.9.
  auto anomalous = [&](const Cell& cell) {
    int n = 0;
    for (const auto& e : d.models[0]->theory(cell.config).entries) n += e.anomalous;
    return n;
  };
  EXPECT_GT(anomalous(d.cells.front()), anomalous(d.cells.back()));
  // A world key still separates models.
  const Design two = make_design(base({"study.factors.sensors.laser.height_m=[0.3, 0.33]",
                                       "study.factors.analysis.mcav_threshold=[0.2, 0.6]"}),
                                 false);
  EXPECT_EQ(two.models.size(), 2u);
}

}  // namespace
}  // namespace dcabot::experiment
