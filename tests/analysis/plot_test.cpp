#include "dcabot/analysis/plot.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <numbers>
#include <stdexcept>

#include "dcabot/analysis/aggregate.hpp"
#include "dcabot/analysis/epochs.hpp"
#include "dcabot/common/files.hpp"
#include "dcabot/common/rng.hpp"
#include "dcabot/config/load.hpp"
#include "dcabot/robot_io/antigen.hpp"
#include "scenarios.hpp"
#include "temp_dir.hpp"

namespace dcabot::analysis {
namespace {
namespace fs = std::filesystem;

bool is_png(const fs::path& file) {
  return fs::is_regular_file(file) && read_file(file).rfind("\x89PNG\r\n\x1a\n", 0) == 0;
}

config::AnalysisSpec coarse() {  // fewer samples: these tests are about files, not values
  config::AnalysisSpec a;
  a.truth_grid_mm = 100.0;
  a.truth_heading_step_deg = 10.0;
  return a;
}

// A run that circles the pen centre (dead reckoning drifting outwards) and
// presents the antigen of each pose, mature when near A.
void write_run(const fs::path& dir, const TheoreticalModel& theory, std::uint64_t seed) {
  const config::AntigenSpec antigen;
  Rng rng(seed);
  std::vector<TrajectoryRecord> path;
  std::vector<PresentationRecord> presented;
  for (int i = 0; i <= 600; ++i) {
    const double t = 0.1 * i, a = 0.3 * t, h = a * 180.0 / std::numbers::pi + 90.0;
    const double drift = 1.0 + 0.004 * t;
    TrajectoryRecord r{t, 1.5 + std::cos(a), 1.5 + std::sin(a), h, 0, 0, h + 0.1 * t};
    r.dr_x_m = 1.5 + drift * std::cos(a);
    r.dr_y_m = 1.5 + drift * std::sin(a);
    path.push_back(r);
    const auto true_id = robot::antigen_id(antigen, r.true_x_m, r.true_y_m, h);
    const auto dr_id = robot::antigen_id(antigen, r.dr_x_m, r.dr_y_m, r.dr_heading_deg);
    const bool near_a = std::hypot(r.true_x_m - 0.9, r.true_y_m - 2.1) < 0.8;
    presented.push_back({t, i % 100, dr_id, near_a || rng.uniform01() < 0.1 ? 1 : 0, true_id});
  }
  write_file_atomic(dir / "trajectory.csv", trajectory_csv(path));
  write_file_atomic(dir / "presentations.csv", presentation_records_csv(presented));
  for (const AntigenSource source : {AntigenSource::robot, AntigenSource::true_pose}) {
    const config::AnalysisSpec a;  // threshold 0.6, a report a second
    write_file_atomic(
        dir / (source == AntigenSource::robot ? "fpfn.csv" : "fpfn_truepose.csv"),
        fpfn_csv(compute_fpfn(presented, source, theory, a.mcav_threshold, a.report_period_s, 60)));
  }
}

TEST(AnalysisPlot, MapAndTruthFiguresAndScripts) {
  if (!gnuplot_available()) GTEST_SKIP() << "gnuplot is not installed";
  const auto dir = testing::fresh_dir("plot_sweep");
  config::Config cfg;
  cfg.scenario = testing::oates2007();
  cfg.analysis = coarse();
  const TheoreticalModel truth = compute_theory(cfg.scenario, cfg.robot.antigen, cfg.analysis);
  for (int median : {15, 30}) {
    for (int run : {0, 1}) {
      write_run(dir / median_folder(median) / ("run" + std::to_string(run)), truth,
                static_cast<std::uint64_t>(median * 10 + run));
    }
  }

  MapInput input;
  input.median = 30;
  input.scenario = &cfg.scenario;
  input.theory = &truth;
  input.trajectory_csv = fs::path("M030") / "run0" / "trajectory.csv";
  input.presentations = read_presentations(dir / "M030" / "run0" / "presentations.csv");
  plot_map(dir, input);
  EXPECT_TRUE(is_png(dir / "map_M030.png"));
  EXPECT_NE(read_file(dir / "map_M030.gp").find("\"M030/run0/trajectory.csv\""), std::string::npos);
  // One closed sector (centre, 7 arc points, centre) per truth entry.
  const std::string sectors = read_file(dir / "map_M030_sectors.dat");
  EXPECT_EQ(std::count(sectors.begin(), sectors.end(), '\n'),
            static_cast<long>(1 + truth.entries.size() * 10));

  plot_truth(dir, cfg.scenario, cfg.robot.antigen, truth);
  EXPECT_TRUE(is_png(dir / "truth.png"));
  EXPECT_TRUE(fs::is_regular_file(dir / "truth.gp"));
}

TEST(AnalysisPlot, SweepMapsRedrawFromRunFolders) {
  if (!gnuplot_available()) GTEST_SKIP() << "gnuplot is not installed";
  const auto dir = testing::fresh_dir("plot_redraw");
  config::Config cfg;
  cfg.scenario = testing::oates2007();
  cfg.analysis = coarse();
  const TheoreticalModel truth = compute_theory(cfg.scenario, cfg.robot.antigen, cfg.analysis);
  write_run(dir / "M060" / "run0", truth, 1);
  write_file_atomic(dir / "truth.csv", theory_csv(truth));
  write_file_atomic(dir / "M060" / "run0" / "config.yaml", config::to_yaml(cfg));
  plot_sweep_maps(dir, find_run_folders(dir));
  for (const char* file : {"fpfn_by_median.csv", "summary.csv", "fpfn_by_median_truepose.csv",
                           "summary_truepose.csv"}) {
    EXPECT_TRUE(fs::is_regular_file(dir / file)) << file;
  }
  EXPECT_TRUE(is_png(dir / "map_M060.png"));
  EXPECT_TRUE(is_png(dir / "truth.png"));
  EXPECT_FALSE(fs::exists(dir / "figure4.png"));  // the study's, with its bands
  const fs::path empty = testing::fresh_dir("plot_empty");
  EXPECT_THROW(plot_sweep_maps(empty, find_run_folders(empty)), InputError);
}

TEST(AnalysisPlot, LabelsAreEscapedForEnhancedText) {
  // In the .gp file: "P\\_tall" is the string P\_tall, which enhanced text draws as P_tall.
  EXPECT_EQ(gnuplot_label("P_tall"), R"("P\\_tall")");
  EXPECT_EQ(gnuplot_label("a^b {c} @d &e ~f"), R"("a\\^b \\{c\\} \\@d \\&e \\~f")");
  EXPECT_EQ(gnuplot_label(R"(back\slash "q")"), R"("back\\\\slash \"q\"")");
  EXPECT_EQ(gnuplot_label("M30, robot's (>0.6)"), R"x("M30, robot's (>0.6)")x");
}

TEST(AnalysisPlot, ObjectNamesInFiguresAreEscaped) {
  // Issue 11: a cylinder named P_tall was drawn as P with a subscript t.
  const auto dir = testing::fresh_dir("plot_escape");
  config::ScenarioSpec scenario = testing::oates2007();
  scenario.name = "pen_2";
  scenario.cylinders[1].name = "P_tall";
  config::AnalysisSpec coarse;
  coarse.truth_grid_mm = 150.0;
  coarse.truth_heading_step_deg = 15.0;
  const config::AntigenSpec antigen;
  const TheoreticalModel truth = compute_theory(scenario, antigen, coarse);
  plot_truth(dir, scenario, antigen, truth, Gnuplot{"true"});  // the script only
  const std::string gp = read_file(dir / "truth.gp");
  EXPECT_NE(gp.find(R"(set label "P\\_tall" at )"), std::string::npos) << gp;
  EXPECT_NE(gp.find(R"((pen\\_2); outlined)"), std::string::npos) << gp;
  EXPECT_EQ(gp.find("\"P_tall\""), std::string::npos);
  if (gnuplot_available()) {
    plot_truth(dir, scenario, antigen, truth);
    EXPECT_TRUE(is_png(dir / "truth.png"));
  }
}

// A box moved at 5 s of a 10 s run: two epochs, each panel drawing the box
// where it stands then (its corners by hand), and truth_epochs.csv's rows.
TEST(AnalysisPlot, TruthEpochsDrawEachEpochsObjectsWhereTheyStand) {
  const auto dir = testing::fresh_dir("plot_epochs");
  config::ScenarioSpec s = testing::pen(3, 3);
  config::BoxSpec k;
  k.name = "K";
  k.x_m = 2.0;
  k.y_m = 2.0;
  k.size_x_m = 0.4;
  k.size_y_m = 0.2;
  k.height_m = 0.5;
  s.boxes.push_back(k);
  config::EventSpec move{};
  move.t_s = 5;
  move.object = "K";
  move.action = config::EventAction::move;
  move.at = {1.0, 0.5};
  s.events.push_back(move);
  config::AnalysisSpec a = coarse();
  a.truth_epoch_s = 10;
  const config::AntigenSpec antigen;
  const TruthEpochs epochs = compute_truth_epochs(s, antigen, a, 10);
  ASSERT_EQ(epochs.start_s, (std::vector<double>{0, 5}));
  const std::string csv = truth_epochs_csv(epochs, 10);
  const std::string types = std::to_string(epochs.models[0].entries.size());
  EXPECT_EQ(csv, "epoch,start_s,end_s,sample_s,types,anomalous\n0,0.000,5.000,2.500," + types +
                     ",0\n1,5.000,10.000,7.500," + types + ",0\n");
  plot_truth_epochs(dir, s, antigen, epochs, 10, Gnuplot{"true"});
  const std::string gp = read_file(dir / "truth_epochs.gp");
  EXPECT_NE(gp.find("set multiplot layout 1,2 "), std::string::npos) << gp;
  EXPECT_NE(gp.find("epoch 1: 5.0-10.0 s (as at 7.5 s)"), std::string::npos) << gp;
  EXPECT_NE(gp.find("'truth_epochs_obstacles.dat' index 1 using 1:2:3"), std::string::npos);
  EXPECT_NE(gp.find("'truth_epochs_sectors.dat' index 3 using 1:2 "), std::string::npos);
  // Index k of the obstacles is epoch k: the box's corner (x + 0.2, y + 0.1).
  const std::string obstacles = read_file(dir / "truth_epochs_obstacles.dat");
  const auto split = obstacles.find("\n\n\n");
  ASSERT_NE(split, std::string::npos);
  EXPECT_EQ(obstacles.find("\n\n\n", split + 3), std::string::npos);  // two indices, no more
  const std::string before = obstacles.substr(0, split), after = obstacles.substr(split);
  EXPECT_NE(before.find("2.2000,2.1000,"), std::string::npos) << before;
  EXPECT_EQ(before.find("1.2000,0.6000,"), std::string::npos);
  EXPECT_NE(after.find("1.2000,0.6000,"), std::string::npos) << after;
  EXPECT_EQ(after.find("2.2000,2.1000,"), std::string::npos);
  if (gnuplot_available()) {
    plot_truth_epochs(dir, s, antigen, epochs, 10);
    EXPECT_TRUE(is_png(dir / "truth_epochs.png"));
  }
}

TEST(AnalysisPlot, MissingGnuplotIsAClearError) {
  const auto dir = testing::fresh_dir("plot_missing");
  const config::ScenarioSpec scenario = testing::oates2007();
  const config::AntigenSpec antigen;
  const TheoreticalModel truth = compute_theory(scenario, antigen, coarse());
  const Gnuplot missing{"dcabot-no-such-gnuplot"};
  EXPECT_FALSE(gnuplot_available(missing));
  try {
    plot_truth(dir, scenario, antigen, truth, missing);
    FAIL() << "no error without gnuplot";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("gnuplot not found"), std::string::npos) << e.what();
  }
  EXPECT_TRUE(fs::is_regular_file(dir / "truth.gp"));  // the script is still there to run later
}

}  // namespace
}  // namespace dcabot::analysis
