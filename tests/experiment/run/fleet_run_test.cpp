// A fleet run (fleet_run.hpp) of patrol.yaml's two robots: the folder's
// files, the fleet's score against a count by hand of both robots'
// presentations, and the sharing's message flows: loss 1 and a radio out of
// range equal no sharing, and with presentations shared a robot's merged view
// holds exactly what the other presented before the last cycle.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <map>

#include "../folders.hpp"
#include "dcabot/analysis/fpfn.hpp"
#include "dcabot/analysis/run_files.hpp"
#include "dcabot/common/files.hpp"
#include "dcabot/config/load.hpp"
#include "dcabot/record/run_done.hpp"
#include "dcabot/replay/replay.hpp"
#include "dcabot/run/fleet_run.hpp"
#include "dcabot/run/model.hpp"
#include "dcabot/run/run.hpp"

namespace dcabot::experiment {
namespace {

namespace fs = std::filesystem;
const fs::path kRoot = DCABOT_SOURCE_DIR;

/// A 4 s run of `file` (patrol.yaml's two robots by default) with `overrides`, in its own folder.
struct FleetRun {
  explicit FleetRun(const std::string& name, std::vector<std::string> overrides,
                    const fs::path& file = kRoot / "patrol.yaml") {
    overrides.push_back("experiment.duration_s=4");
    model = std::make_unique<RunModel>(config::load_config(file, overrides));
    dir = testing::temp_dir("fleet", name);
    summary = run_one(*model, {30, 0}, dir);
  }
  ~FleetRun() { fs::remove_all(dir); }
  std::string file(const std::string& name) const { return read_file(dir / name); }
  std::string last_row(const std::string& name) const {
    const std::string text = file(name);
    const auto end = text.find_last_not_of('\n');
    return text.substr(text.rfind('\n', end) + 1, end - text.rfind('\n', end));
  }
  std::unique_ptr<RunModel> model;
  fs::path dir;
  RunSummary summary;
};

TEST(FleetRun, WritesEachRobotsRunAndTheFleetsFilesListedInOneRunDone) {
  const FleetRun run("files", {"patrol.sharing=none"});
  EXPECT_TRUE(verify_run(run.dir)) << verify_run(run.dir).problem;
  for (const char* robot : {"robot0", "robot1"}) {
    EXPECT_TRUE(verify_run(run.dir / robot)) << robot;  // each a one-robot run folder
    EXPECT_TRUE(fs::is_regular_file(run.dir / robot / "fpfn_merged.csv"));
  }
  const RunDone done = read_run_done(run.dir / kRunDoneFile);
  ASSERT_TRUE(done.fleet);
  EXPECT_EQ(done.fleet->head, (DoneFleetHead{2, "none", "wander"}));
  EXPECT_EQ(done.fleet->radio, DoneRadio{});  // nothing sent
  EXPECT_EQ(done.cycles, 40U);
  // A file the manifest lists, changed: the fleet run is no longer whole.
  write_file_atomic(run.dir / "robot1" / "mcav.csv", "t_s\n");
  EXPECT_FALSE(verify_run(run.dir));
}

// The worked study's fleets: 4 robots, and a fleet of one (patrol.robots 1).
TEST(FleetRun, FleetsOfFourAndOfOneRobot) {
  const fs::path study = kRoot / "studies" / "patrol_pen.yaml";
  const FleetRun four("four", {"patrol.sharing=mcav"}, study);
  EXPECT_TRUE(verify_run(four.dir)) << verify_run(four.dir).problem;
  EXPECT_TRUE(fs::is_directory(four.dir / "robot3"));
  const RunDone done = read_run_done(four.dir / kRunDoneFile);
  EXPECT_EQ(done.fleet->head.robots, 4U);
  EXPECT_EQ(done.fleet->radio.sent, 4U * 3U * 4U);  // 4 tables a robot, to each of 3 others
  const FleetRun one("one", {"patrol.robots=1", "patrol.sharing=presentations"}, study);
  EXPECT_TRUE(verify_run(one.dir)) << verify_run(one.dir).problem;
  EXPECT_FALSE(fs::exists(one.dir / "robot1"));
  EXPECT_EQ(read_run_done(one.dir / kRunDoneFile).fleet->radio.sent, 0U);  // nobody to tell
  EXPECT_EQ(one.file("robot0/fpfn_merged.csv"), one.file("robot0/fpfn.csv"));
  EXPECT_EQ(one.file("merged_fpfn.csv"), one.file("robot0/fpfn.csv"));
}

TEST(FleetRun, TheFleetScoreIsTheUnionOfBothRobotsPresentationsCountedByHand) {
  const FleetRun run("union", {"patrol.sharing=none"});
  std::map<std::uint64_t, std::pair<int, int>> table;  // type: mature, all
  for (const char* robot : {"robot0", "robot1"})
    for (const auto& p : analysis::read_presentations(run.dir / robot / "presentations.csv")) {
      table[p.antigen].first += p.context;
      table[p.antigen].second += 1;
    }
  int tp = 0, fp = 0, tn = 0, fn = 0;
  for (const auto& [antigen, counts] : table) {
    const analysis::TheoreticalEntry* e = run.model->theory().find(antigen);
    const bool truth = e && e->anomalous;
    const bool said = double(counts.first) / counts.second > 0.6;
    (truth ? (said ? tp : fn) : (said ? fp : tn)) += 1;
  }
  const std::string row = run.last_row("fleet_fpfn.csv");
  EXPECT_EQ(row.substr(row.find(',', row.find(',', row.find(',') + 1) + 1) + 1),
            std::to_string(tp) + "," + std::to_string(fp) + "," + std::to_string(tn) + "," +
                std::to_string(fn) + "," + std::to_string(table.size()) + "," +
                std::to_string(run.summary.presentations))
      << row;
}

TEST(FleetRun, LossOneAndARadioOutOfRangeEqualNoSharing) {
  const FleetRun none("none", {"patrol.sharing=none"});
  const FleetRun lost("lost", {"patrol.sharing=presentations", "patrol.radio.loss=1"});
  const FleetRun far("far", {"patrol.sharing=mcav", "patrol.radio.range_m=0.5"});
  for (const FleetRun* run : {&lost, &far})
    for (const char* robot : {"robot0", "robot1"}) {
      const std::string own = run->file(std::string(robot) + "/fpfn.csv");
      EXPECT_EQ(own, none.file(std::string(robot) + "/fpfn.csv"));         // the same world
      EXPECT_EQ(run->file(std::string(robot) + "/fpfn_merged.csv"), own);  // nothing learnt
    }
  const RunDone l = read_run_done(lost.dir / kRunDoneFile),
                f = read_run_done(far.dir / kRunDoneFile);
  EXPECT_GT(l.fleet->radio.sent, 0U);
  EXPECT_EQ(l.fleet->radio.lost, l.fleet->radio.sent);
  EXPECT_EQ(f.fleet->radio.sent, 8U);  // a table a second, each robot to the other
  EXPECT_EQ(f.fleet->radio.out_of_range, 8U);
}

TEST(FleetRun, SharedPresentationsReachTheOtherRobotFromTheNextCycleOn) {
  const FleetRun run("shared", {"patrol.sharing=presentations", "patrol.radio.loss=0",
                                "patrol.radio.latency_s=0"});
  const double last_cycle_s = 4.0;
  const std::uint64_t own =
      analysis::read_presentations(run.dir / "robot0" / "presentations.csv").size();
  std::uint64_t other = 0;
  for (const auto& p : analysis::read_presentations(run.dir / "robot1" / "presentations.csv"))
    other += p.t_s < last_cycle_s - 1e-6 ? 1 : 0;  // the last cycle's and the end's stay home
  const std::string row = run.last_row("robot0/fpfn_merged.csv");
  EXPECT_EQ(row.substr(row.rfind(',') + 1), std::to_string(own + other));
  const RunDone done = read_run_done(run.dir / kRunDoneFile);
  EXPECT_EQ(done.fleet->radio.lost + done.fleet->radio.out_of_range, 0U);
  EXPECT_EQ(done.fleet->radio.bytes, done.fleet->radio.sent * 24);
}

// patrol.sharing is a stream-level key: a run without sharing, replayed with
// MCAV tables over a lossy radio, gives the bytes of a run made with them.
TEST(FleetRun, ASharingModeReplaysOnTheSameStreams) {
  const std::vector<std::string> mcav{"patrol.sharing=mcav", "patrol.radio.loss=0.3",
                                      "patrol.radio.latency_s=0.25"};
  const FleetRun none("replay_none", {"patrol.sharing=none"});
  const FleetRun direct("replay_direct", mcav);
  std::vector<std::string> overrides = mcav;
  overrides.push_back("experiment.duration_s=4");
  const RunModel model(config::load_config(kRoot / "patrol.yaml", overrides));
  const fs::path out = testing::temp_dir("fleet", "replayed");
  const RunSeeds seeds = run_seeds(model.config(), {30, 0});
  replay_fleet_stream(model, run_config(model.config(), 30), none.dir, seeds, out);
  for (const char* file : {"fleet_fpfn.csv", "merged_fpfn.csv", "own_fpfn.csv", "radio.csv",
                           "robot0/fpfn_merged.csv", "robot1/fpfn_merged.csv", "robot1/mcav.csv",
                           "robot1/stream.bin", "fleet_coverage.csv", "contacts.csv"})
    EXPECT_EQ(read_file(out / file), direct.file(file)) << file;
  EXPECT_NE(direct.file("robot0/fpfn_merged.csv"), none.file("robot0/fpfn_merged.csv"));
  EXPECT_TRUE(verify_run(out)) << verify_run(out).problem;
  fs::remove_all(out);
}

}  // namespace
}  // namespace dcabot::experiment
