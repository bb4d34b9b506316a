// A whole simulated run of the default scenario through the experiment library.
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <map>
#include <sstream>

#include "../folders.hpp"
#include "dcabot/analysis/fpfn.hpp"
#include "dcabot/analysis/run_files.hpp"
#include "dcabot/common/files.hpp"
#include "dcabot/config/load.hpp"
#include "dcabot/run/model.hpp"
#include "dcabot/run/run.hpp"
#include "dcabot/stream/cycle_stream.hpp"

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
    model_ =
        new RunModel(config::load_config(kRoot / "experiments.yaml", {"experiment.duration_s=60"}));
    config_ = &model_->config();
    dir_ = new fs::path(temp_dir("run60"));
    summary_ = run_one(*model_, {30, 0}, *dir_);
  }
  static void TearDownTestSuite() {
    fs::remove_all(*dir_);
    delete model_, delete dir_;
  }
  static RunModel* model_;
  static const config::Config* config_;
  static fs::path* dir_;
  static RunSummary summary_;
};
RunModel* SixtySecondRun::model_ = nullptr;
const config::Config* SixtySecondRun::config_ = nullptr;
fs::path* SixtySecondRun::dir_ = nullptr;
RunSummary SixtySecondRun::summary_;

TEST_F(SixtySecondRun, WritesEveryFileAndMarksItselfComplete) {
  for (const char* f : {"config.yaml", "signals.csv", "trajectory.csv", "presentations.csv",
                        "mcav.csv", "fpfn.csv", "fpfn_truepose.csv", "stream.bin", "run.done"})
    EXPECT_TRUE(fs::is_regular_file(*dir_ / f)) << f;
  for (const auto& e : fs::directory_iterator(*dir_))  // every NAME.part was renamed
    EXPECT_EQ(e.path().string().find(".part"), std::string::npos) << e.path();
  EXPECT_EQ(summary_.cycles, 600u);
  EXPECT_TRUE(verify_run(*dir_)) << verify_run(*dir_).problem;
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
  run_one(*model_, {30, 0}, again);
  for (const char* f : {"config.yaml", "signals.csv", "trajectory.csv", "presentations.csv",
                        "mcav.csv", "fpfn.csv", "fpfn_truepose.csv", "stream.bin", "run.done"})
    EXPECT_EQ(read_file(again / f), read_file(*dir_ / f)) << f;
  fs::remove_all(again);
}

// mcav.csv holds, at each report, the rows of the types presented since the
// previous one; carried forward they must give the MCAV table of every
// presentation up to that report, recounted here from presentations.csv.
TEST_F(SixtySecondRun, McavChangesCarriedForwardAreTheTableOfThePresentations) {
  const auto presented = analysis::read_presentations(*dir_ / "presentations.csv");
  std::istringstream mcav(read_file(*dir_ / "mcav.csv"));
  std::string line;
  std::getline(mcav, line);
  EXPECT_EQ(line, "t_s,antigen,mcav,presentations");
  std::map<std::uint64_t, std::pair<std::uint64_t, std::uint64_t>> counted;  // mature, all
  std::map<std::uint64_t, std::pair<std::string, std::uint64_t>> carried;    // mcav text, all
  std::size_t next = 0;
  int reports = 0;
  double report_s = -1;
  auto check_report = [&] {
    ++reports;
    for (; next < presented.size() && presented[next].t_s <= report_s + 1e-9; ++next) {
      auto& c = counted[presented[next].antigen];
      c.first += presented[next].context == 1 ? 1 : 0;
      ++c.second;
    }
    ASSERT_EQ(carried.size(), counted.size()) << report_s;
    for (const auto& [antigen, c] : counted) {
      EXPECT_EQ(carried[antigen].second, c.second) << antigen << " at " << report_s;
      EXPECT_EQ(carried[antigen].first, format_fixed(double(c.first) / double(c.second), 6));
    }
  };
  while (std::getline(mcav, line)) {
    double t_s = 0;
    unsigned long long antigen = 0, n = 0;
    char text[32] = {};
    ASSERT_EQ(std::sscanf(line.c_str(), "%lf,%llu,%31[0-9.],%llu", &t_s, &antigen, text, &n), 4)
        << line;
    if (t_s != report_s && report_s >= 0) check_report();
    report_s = t_s;
    carried[antigen] = {text, n};
  }
  check_report();
  EXPECT_GE(reports, 50);  // about one a second, each with at least one change
}

TEST_F(SixtySecondRun, VerifyRunNamesEveryDamagedOrMissingFile) {
  const fs::path copy = temp_dir("verify");
  auto fresh = [&] {
    fs::remove_all(copy);
    fs::copy(*dir_, copy);
    EXPECT_TRUE(verify_run(copy));
  };
  auto problem = [&] { return verify_run(copy).problem; };
  fresh();
  write_file_atomic(copy / "run.done", "");
  EXPECT_NE(problem().find("run.done"), std::string::npos);
  fresh();
  fs::remove(copy / "fpfn.csv");
  EXPECT_EQ(problem(), "fpfn.csv: missing");
  fresh();
  std::string fpfn = read_file(copy / "fpfn.csv");
  fpfn[fpfn.size() / 2] = fpfn[fpfn.size() / 2] == '1' ? '2' : '1';  // same size, other bytes
  write_file_atomic(copy / "fpfn.csv", fpfn);
  EXPECT_NE(problem().find("fpfn.csv: its contents differ"), std::string::npos);
  fresh();
  fs::remove(copy / "signals.csv");
  EXPECT_EQ(problem(), "signals.csv: missing");
  fresh();
  fs::resize_file(copy / "stream.bin", fs::file_size(copy / "stream.bin") - 100);
  EXPECT_NE(problem().find("stream.bin: "), std::string::npos);
  EXPECT_NE(problem().find("bytes, run.done says"), std::string::npos);
  fresh();
  fs::remove(copy / "config.yaml");
  EXPECT_EQ(problem(), "config.yaml: missing");
  EXPECT_FALSE(run_complete(copy, read_file(*dir_ / "config.yaml")));
  fs::remove_all(copy);
}

// A run stopped mid-way (as by SIGTERM) keeps what it recorded under the final
// names, says why in error.txt, and has no run.done.
TEST_F(SixtySecondRun, AStoppedRunKeepsItsRecordingAndNoRunDone) {
  const fs::path dir = temp_dir("stopped");
  RunHooks hooks;
  int polls = 0;
  hooks.stop_requested = [&] { return ++polls > 250; };  // stops before cycle 250
  EXPECT_THROW(run_one(*model_, {30, 0}, dir, {}, hooks), RunStopped);
  EXPECT_FALSE(fs::exists(dir / "run.done"));
  EXPECT_FALSE(verify_run(dir));
  const std::string error = read_file(dir / "error.txt");
  EXPECT_NE(error.find("stopped by a signal at 25.0 s, after 250 of 600 cycles"), std::string::npos)
      << error;
  EXPECT_NE(error.find("--partial"), std::string::npos);
  for (const auto& e : fs::directory_iterator(dir))
    EXPECT_EQ(e.path().string().find(".part"), std::string::npos) << e.path();
  // The same 250 cycles as the whole run's first 250, row for row.
  auto first_lines = [](const fs::path& file, std::size_t n) {
    std::istringstream in(read_file(file));
    std::string out, line;
    for (std::size_t k = 0; k < n && std::getline(in, line); ++k) out += line + "\n";
    return out;
  };
  EXPECT_EQ(read_file(dir / "signals.csv"), first_lines(*dir_ / "signals.csv", 251));
  EXPECT_EQ(read_file(dir / "trajectory.csv"), first_lines(*dir_ / "trajectory.csv", 251));
  EXPECT_THROW(read_cycle_stream(dir / kStreamFile), InputError);  // cut short
  const CycleStream partial = read_cycle_stream(dir / kStreamFile, true);
  EXPECT_FALSE(partial.complete);
  ASSERT_EQ(partial.records.size(), 250u);
  const auto whole = read_cycle_stream(*dir_ / kStreamFile).records;
  ASSERT_GE(whole.size(), 250u);
  EXPECT_TRUE(std::equal(partial.records.begin(), partial.records.end(), whole.begin()));
  fs::remove_all(dir);
}

TEST(RunSeeds, DependOnMedianAndRunUnlessPaired) {
  config::Config c;
  c.sweep.pairing = config::Pairing::independent;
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

namespace dcabot::experiment {
namespace {

// A run of a scenario with an event, scored by segments: events.csv is
// written, listed and checked in run.done, and fpfn.csv has one row per segment.
TEST(RunWithEvents, WritesEventsCsvAndScoresBySegments) {
  const fs::path dir = temp_dir("events");
  fs::create_directories(dir);
  const fs::path scenario = dir / "appear.yaml";
  write_file_atomic(scenario,
                    "name: appear\npen: {width_m: 3, depth_m: 3}\n"
                    "start: {x_m: 1.5, y_m: 0.4, heading_deg: 90}\n"
                    "cylinders: [{name: I, x_m: 1.5, y_m: 1.6, radius_m: 0.1, height_m: 0.25, "
                    "colour: [255, 105, 180], anomalous: true, present: false}]\n"
                    "events: [{t_s: 8, object: I, action: appear}]\n");
  const RunModel model(config::load_config(
      kRoot / "experiments.yaml", {"scenario=" + scenario.string(), "experiment.duration_s=20",
                                   "analysis.window=segment", "analysis.segment_s=5"}));
  ASSERT_NE(model.truth_epochs(model.config()), nullptr);
  EXPECT_EQ(model.truth_epochs(model.config())->start_s, (std::vector<double>{0, 8}));
  const fs::path run = dir / "run";
  run_one(model, {30, 0}, run);
  const std::string events = read_file(run / "events.csv");
  EXPECT_EQ(events.rfind("event,t_s,action,object,types_affected,latency_s,types_detected\n"
                         "0,8.000,appear,I,",
                         0),
            0u)
      << events;
  EXPECT_NE(read_file(run / "run.done").find("events.csv: {"), std::string::npos);
  EXPECT_TRUE(verify_run(run)) << verify_run(run).problem;
  const auto rows = analysis::read_fpfn(run / "fpfn.csv");
  ASSERT_EQ(rows.size(), 4u);
  EXPECT_DOUBLE_EQ(rows[0].t_s, 5.0);
  EXPECT_DOUBLE_EQ(rows[3].t_s, 20.0);
  fs::remove_all(dir);
}

}  // namespace
}  // namespace dcabot::experiment
