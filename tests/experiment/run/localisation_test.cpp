// robot.localisation in whole simulated runs of the default pen (issue 16),
// scored against the simulator's true pose, which the controller never reads.
// The two 600 s runs share one test case: ctest runs each case in its own process.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <string>
#include <vector>

#include "../folders.hpp"
#include "dcabot/analysis/run_files.hpp"
#include "dcabot/common/files.hpp"
#include "dcabot/config/load.hpp"
#include "dcabot/replay/replay.hpp"
#include "dcabot/run/model.hpp"
#include "dcabot/run/run.hpp"
#include "dcabot/stream/cycle_stream.hpp"

namespace dcabot::experiment {
namespace {

namespace fs = std::filesystem;
const fs::path kRoot = DCABOT_SOURCE_DIR;

/// A run of the default experiment with `method` at `scale_error` (the default is 0.001).
fs::path run(const std::string& name, const std::string& method, double scale_error,
             double duration_s, bool record_sensors = false) {
  const RunModel model(
      config::load_config(kRoot / "experiments.yaml",
                          {"robot.localisation.method=" + method,
                           "sensors.encoders.scale_error_sigma=" + format_double(scale_error),
                           "experiment.duration_s=" + format_double(duration_s)}));
  const fs::path dir = testing::temp_dir("localisation", name);
  RunOptions options;
  options.record_sensors = record_sensors;
  run_one(model, {30, 0}, dir, options);
  return dir;
}

/// Position errors of the estimate (or the dead-reckoned pose) against the true
/// pose, every cycle, from trajectory.csv alone.
std::vector<double> errors_m(const fs::path& dir, bool dead_reckoning) {
  std::vector<double> out;
  for (const auto& r : analysis::read_trajectory(dir / "trajectory.csv")) {
    const double x = dead_reckoning ? r.dr_x_m : r.estimate.value().x_m;
    const double y = dead_reckoning ? r.dr_y_m : r.estimate.value().y_m;
    out.push_back(std::hypot(x - r.true_x_m, y - r.true_y_m));
  }
  return out;
}

double rmse(const std::vector<double>& e, std::size_t from = 0, std::size_t to = SIZE_MAX) {
  to = std::min(to, e.size());
  double sum = 0;
  for (std::size_t i = from; i < to; ++i) sum += e[i] * e[i];
  return std::sqrt(sum / static_cast<double>(to - from));
}

ReplayOptions from(ReplaySource source, std::vector<std::string> overrides = {}) {
  ReplayOptions o;
  o.source = source;
  o.overrides = std::move(overrides);
  return o;
}

/// The number after `key: ` in run.done's line starting with `line`.
double run_done_value(const fs::path& dir, const std::string& line, const std::string& key) {
  const std::string text = read_file(dir / "run.done");
  const auto at = text.find("\n" + line + ": ");
  EXPECT_NE(at, std::string::npos) << line;
  const auto k = text.find(key + ": ", at);
  return std::stod(text.substr(k + key.size() + 2));
}

TEST(Localisation, MclHoldsThePoseOver600sWhereDeadReckoningDrifts) {
#if defined(__SANITIZE_ADDRESS__)
  // The sanitizer build checks memory, and the 60 s cases below run the same code there.
  GTEST_SKIP() << "two 600 s runs: checked in the Release build";
#endif
  const fs::path normal = run("normal", "mcl", 0.001, 600);
  const fs::path drift10 = run("drift10", "mcl", 0.01, 600);
  const auto mcl = errors_m(normal, false), mcl10 = errors_m(drift10, false);
  const auto dr = errors_m(normal, true), dr10 = errors_m(drift10, true);
  ASSERT_EQ(mcl.size(), 6000u);
  // The targets, over every cycle of 600 s.
  EXPECT_LT(rmse(mcl), 0.05);
  EXPECT_LT(rmse(mcl10), 0.10);
  // run.done's figures are the same numbers (5 decimals).
  EXPECT_NEAR(run_done_value(normal, "localisation", "position_rmse_m"), rmse(mcl), 1e-5);
  EXPECT_NEAR(run_done_value(drift10, "dead_reckoning", "position_rmse_m"), rmse(dr10), 1e-5);
  // Dead reckoning on the same path (MCL never steers): 10x the scale error
  // drifts far more, and its error grows over the run; MCL's does not.
  EXPECT_GT(rmse(dr10), 3 * rmse(dr));
  EXPECT_GT(rmse(dr10, 5400), 3 * rmse(dr10, 0, 600));
  EXPECT_GT(rmse(dr10), 0.15);
  EXPECT_LT(rmse(mcl10, 5400), 0.10);
  EXPECT_GT(rmse(dr10), 5 * rmse(mcl10));
  fs::remove_all(normal);
  fs::remove_all(drift10);
}

TEST(Localisation, SameBytesTwiceAndTheWorldDoesNotMoveWithTheMethod) {
  const fs::path a = run("twice_a", "mcl", 0.01, 60), b = run("twice_b", "mcl", 0.01, 60);
  EXPECT_EQ(testing::tree(a), testing::tree(b));
  // Dead reckoning on the same seeds: the same true and dead-reckoned path.
  const fs::path dr = run("twice_dr", "dead_reckoning", 0.01, 60);
  const auto with_mcl = analysis::read_trajectory(a / "trajectory.csv");
  const auto without = analysis::read_trajectory(dr / "trajectory.csv");
  ASSERT_EQ(with_mcl.size(), without.size());
  for (std::size_t i = 0; i < without.size(); ++i) {
    EXPECT_EQ(with_mcl[i].true_x_m, without[i].true_x_m) << i;
    EXPECT_EQ(with_mcl[i].dr_heading_deg, without[i].dr_heading_deg) << i;
    EXPECT_FALSE(without[i].estimate.has_value());
  }
  EXPECT_FALSE(fs::exists(dr / "localisation.csv"));  // a dead-reckoning run's files are as before
  EXPECT_EQ(read_file(dr / "trajectory.csv").substr(0, analysis::kTrajectoryHeader.size() + 1),
            std::string(analysis::kTrajectoryHeader) + "\n");
  for (const auto& d : {a, b, dr}) fs::remove_all(d);
}

TEST(Localisation, ARecordingIsLocalisedAgainFromItsSensorsOrReplayedFromItsStream) {
  const fs::path recorded = run("recorded", "mcl", 0.01, 30, true);
  const std::string csv = read_file(recorded / "localisation.csv");
  EXPECT_EQ(csv.substr(0, csv.find('\n')),
            "t_s,error_m,heading_error_deg,rmse_m,dr_error_m,dr_heading_error_deg");
  const CycleStream stream = read_cycle_stream(recorded / kStreamFile);
  EXPECT_TRUE(stream.header.estimate);
  EXPECT_EQ(stream.header.seeds.localisation,
            run_seeds(config::load_config(recorded / "config.yaml"), {30, 0}).localisation);
  // The stream carries the estimate: a stream replay gives the very same files.
  const fs::path from_stream = testing::temp_dir("localisation", "from_stream");
  replay_run(recorded, from_stream, from(ReplaySource::stream));
  for (const char* f : {"trajectory.csv", "presentations.csv", "localisation.csv", "fpfn.csv"})
    EXPECT_EQ(read_file(from_stream / f), read_file(recorded / f)) << f;
  // The raw sensors localise again: the same filter gives the same estimate ...
  const fs::path again = testing::temp_dir("localisation", "again");
  replay_run(recorded, again, from(ReplaySource::sensors));
  EXPECT_EQ(read_file(again / "localisation.csv"), csv);
  // ... and other parameters another one, still on the pose.
  const fs::path other = testing::temp_dir("localisation", "other");
  replay_run(recorded, other, from(ReplaySource::sensors, {"robot.localisation.particles=100"}));
  EXPECT_NE(read_file(other / "localisation.csv"), csv);
  EXPECT_LT(rmse(errors_m(other, false)), 0.10);
  for (const auto& d : {recorded, from_stream, again, other}) fs::remove_all(d);
}

}  // namespace
}  // namespace dcabot::experiment
