// A whole simulated run of the default scenario through the experiment library.
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <filesystem>

#include "dcabot/analysis/run_files.hpp"
#include "dcabot/analysis/truth.hpp"
#include "dcabot/common/files.hpp"
#include "dcabot/config/load.hpp"
#include "dcabot/experiment/run.hpp"
#include "folders.hpp"

namespace dcabot::experiment {
namespace {

namespace fs = std::filesystem;
const fs::path kRoot = DCABOT_SOURCE_DIR;

fs::path temp_dir(const std::string& name) { return testing::temp_dir("test", name); }

struct SignalRow {
  double pamp{0}, danger{0}, safe{0};
};

std::vector<SignalRow> read_signals(const fs::path& file) {
  std::vector<SignalRow> rows;
  std::istringstream in(read_file(file));
  std::string line;
  std::getline(in, line);
  EXPECT_EQ(line, "t_s,pamp,danger,safe,v_mps,omega_radps,copies,antigen,true_antigen,behaviour");
  while (std::getline(in, line)) {
    SignalRow r;
    std::sscanf(line.c_str(), "%*[^,],%lf,%lf,%lf", &r.pamp, &r.danger, &r.safe);
    rows.push_back(r);
  }
  return rows;
}

class SixtySecondRun : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    config_ = new config::Config(
        config::load_config(kRoot / "experiments.yaml", {"experiment.duration_s=60"}));
    truth_ = new analysis::TruthTable(
        analysis::compute_truth(config_->scenario, config_->robot.antigen, config_->analysis));
    dir_ = new fs::path(temp_dir("run60"));
    summary_ = run_one(*config_, {30, 0}, *dir_, *truth_);
  }
  static void TearDownTestSuite() {
    fs::remove_all(*dir_);
    delete config_, delete truth_, delete dir_;
  }
  static config::Config* config_;
  static analysis::TruthTable* truth_;
  static fs::path* dir_;
  static RunSummary summary_;
};
config::Config* SixtySecondRun::config_ = nullptr;
analysis::TruthTable* SixtySecondRun::truth_ = nullptr;
fs::path* SixtySecondRun::dir_ = nullptr;
RunSummary SixtySecondRun::summary_;

TEST_F(SixtySecondRun, WritesEveryFileAndMarksItselfComplete) {
  for (const char* f : {"config.yaml", "signals.csv", "trajectory.csv", "presentations.csv",
                        "mcav.csv", "fpfn.csv", "fpfn_truepose.csv", "run.done"})
    EXPECT_TRUE(fs::is_regular_file(*dir_ / f)) << f;
  EXPECT_EQ(summary_.cycles, 600u);
  EXPECT_TRUE(run_complete(*dir_, config::to_yaml(run_config(*config_, 30))));
  EXPECT_FALSE(run_complete(*dir_, config::to_yaml(run_config(*config_, 60))));
  // The saved configuration reproduces the run's: median 30 recorded.
  const auto saved = config::load_config(*dir_ / "config.yaml");
  EXPECT_EQ(saved.dca.migration_median, 30);
  EXPECT_EQ(saved.experiment.duration_s, 60);
}

TEST_F(SixtySecondRun, RobotMovesStaysInsideThePenAndNeverTouchesAnObstacle) {
  const auto path = analysis::read_trajectory(*dir_ / "trajectory.csv");
  ASSERT_EQ(path.size(), 600u);
  double travelled_m = 0;
  for (std::size_t i = 1; i < path.size(); ++i)
    travelled_m += std::hypot(path[i].true_x_m - path[i - 1].true_x_m,
                              path[i].true_y_m - path[i - 1].true_y_m);
  EXPECT_GT(travelled_m, 5.0);
  const auto& s = config_->scenario;
  const double front_m = config_->robot.body.front_m;
  for (const auto& p : path) {
    EXPECT_GT(p.true_x_m, s.min_x_m + front_m * 0.9);
    EXPECT_LT(p.true_x_m, s.max_x_m - front_m * 0.9);
    EXPECT_GT(p.true_y_m, s.min_y_m + front_m * 0.9);
    EXPECT_LT(p.true_y_m, s.max_y_m - front_m * 0.9);
    for (const auto& c : s.cylinders)  // the body's half-width is the least it can clear
      EXPECT_GT(std::hypot(p.true_x_m - c.x_m, p.true_y_m - c.y_m),
                c.radius_m + config_->robot.body.width_m / 2);
  }
  EXPECT_EQ(summary_.collisions, 0);
}

TEST_F(SixtySecondRun, PresentsAntigenAndEverySignalRises) {
  EXPECT_GT(summary_.presentations, 100u);
  EXPECT_GT(summary_.antigen_types, 5u);
  const auto rows = read_signals(*dir_ / "signals.csv");
  ASSERT_EQ(rows.size(), 600u);
  EXPECT_GT(
      std::max_element(rows.begin(), rows.end(), [](auto& a, auto& b) { return a.pamp < b.pamp; })
          ->pamp,
      0);
  EXPECT_GT(std::max_element(rows.begin(), rows.end(),
                             [](auto& a, auto& b) { return a.danger < b.danger; })
                ->danger,
            0);
  EXPECT_GT(
      std::max_element(rows.begin(), rows.end(), [](auto& a, auto& b) { return a.safe < b.safe; })
          ->safe,
      0);
  const auto presented = analysis::read_presentations(*dir_ / "presentations.csv");
  EXPECT_EQ(presented.size(), summary_.presentations);
}

TEST_F(SixtySecondRun, SameSeedSameBytes) {
  const fs::path again = temp_dir("run60_again");
  run_one(*config_, {30, 0}, again, *truth_);
  for (const char* f : {"config.yaml", "signals.csv", "trajectory.csv", "presentations.csv",
                        "mcav.csv", "fpfn.csv", "fpfn_truepose.csv", "run.done"})
    EXPECT_EQ(read_file(again / f), read_file(*dir_ / f)) << f;
  fs::remove_all(again);
}

TEST(RunSeeds, DependOnMedianAndRunUnlessPaired) {
  config::Config c;
  const auto a = run_seeds(c, {30, 0}), b = run_seeds(c, {60, 0}), d = run_seeds(c, {30, 1});
  EXPECT_NE(a.world, b.world);
  EXPECT_NE(a.world, d.world);
  EXPECT_NE(a.dca, b.dca);
  EXPECT_NE(a.world, a.dca);
  c.sweep.pairing = config::Pairing::paired;
  const auto pa = run_seeds(c, {30, 0}), pb = run_seeds(c, {60, 0});
  EXPECT_EQ(pa.world, pb.world);
  EXPECT_EQ(pa.behaviour, pb.behaviour);
  EXPECT_NE(pa.dca, pb.dca);
  EXPECT_EQ(run_folder({30, 2}).generic_string(), "M030/run2");
  EXPECT_EQ(run_folder({240, 0}).generic_string(), "M240/run0");
}

}  // namespace
}  // namespace dcabot::experiment
