// A run's coverage in its run.done: kept by the recorder as the run goes,
// written by mark_run, read back by merge (run_coverage.hpp).
#include "dcabot/record/run_coverage.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <string>
#include <vector>

#include "../../analysis/scenarios.hpp"
#include "../folders.hpp"
#include "dcabot/common/error.hpp"
#include "dcabot/common/files.hpp"
#include "dcabot/config/load.hpp"
#include "dcabot/record/recorder.hpp"
#include "dcabot/record/run_done.hpp"
#include "dcabot/robot_io/antigen.hpp"

namespace dcabot::experiment {
namespace {

namespace fs = std::filesystem;
const fs::path kRoot = DCABOT_SOURCE_DIR;

// Types of square (sx, 0), segment s, in the default 300 mm / 30 deg encoding.
std::uint64_t type(int sx, int segment) { return robot::encode_antigen({sx, 0, segment}); }

// Square 1's segments 0..4: 0..2 anomalous, 3 and 4 normal (sorted by antigen, as find() needs).
analysis::TheoreticalModel five_types() {
  analysis::TheoreticalModel t;
  for (int s = 0; s < 5; ++s) {
    analysis::TheoreticalEntry e;
    e.antigen = type(1, s);
    e.square_x = 1;
    e.segment = s;
    e.anomalous = s < 3 ? 1 : 0;
    e.mcav = s < 3 ? 0.9 : 0.1;
    t.entries.push_back(e);
  }
  std::sort(t.entries.begin(), t.entries.end(),
            [](const auto& a, const auto& b) { return a.antigen < b.antigen; });
  return t;
}

// The paper's configuration in an empty 3 x 3 m pen, with a 0.5 m x 0.4 m
// body centred on its pose point and 30 mm cells.
config::Config empty_pen() {
  config::Config c = config::load_config(kRoot / "experiments.yaml", {"experiment.duration_s=2"});
  c.scenario = analysis::testing::pen(3.0, 3.0);
  c.robot.body.length_m = 0.5;
  c.robot.body.width_m = 0.4;
  c.robot.body.front_m = 0.25;
  c.analysis.truth_grid_mm = 30;
  return c;
}

// Drives +x from (1.02, 1.5) to (2.02, 1.5) in 11 cycles, presenting the
// robot's types (1,0), (1,1) twice, (1,3) and one outside the model.
RunDoneCoverage recorded_coverage(const fs::path& dir, bool ground_truth) {
  const config::Config c = empty_pen();
  fs::create_directories(dir);
  write_file_atomic(dir / "config.yaml", config::to_yaml(c));
  const RunSeeds seeds{1, 2, 3, 4};
  const analysis::TheoreticalModel theory = five_types();
  Recording recording;
  {
    Recorder recorder(c, dir, stream_header(c, {30, 0}, seeds, ground_truth), theory);
    const std::vector<std::uint64_t> presented{type(1, 0), type(1, 1), type(1, 1), type(1, 3),
                                               type(-1, 0)};
    for (int k = 0; k <= 10; ++k) {
      robot::SensorFrame frame;
      frame.stamp_s = 0.1 * k;
      robot::CycleRecord r;
      r.cycle = static_cast<std::uint64_t>(k);
      r.t_s = frame.stamp_s;
      r.x_m = 1.02 + 0.1 * k, r.y_m = 1.5, r.heading_deg = 0;
      if (ground_truth) frame.true_pose = config::Pose2{r.x_m, r.y_m, 0};
      if (k < static_cast<int>(presented.size()))
        r.presentations.push_back({r.t_s, k, presented[static_cast<std::size_t>(k)], 0, k % 2});
      recorder.cycle(frame, r);
    }
    recording = recorder.finish(0);
  }
  EXPECT_EQ(recording.presented_types.size(), 4U);
  EXPECT_TRUE(std::is_sorted(recording.presented_types.begin(), recording.presented_types.end()));
  mark_run(dir, theory, c, recording, 0, seeds, ground_truth, false);
  EXPECT_TRUE(verify_run(dir)) << verify_run(dir).problem;
  const auto read = read_run_coverage(dir);
  EXPECT_TRUE(read.has_value());
  return read.value_or(RunDoneCoverage{});
}

TEST(RunCoverage, AStraightPathInAnEmptyPenIsInItsRunDone) {
  // The body sweeps x 0.77..2.27, y 1.3..1.7: cell centres 0.015 + 0.03 k in
  // columns 26..75 and rows 43..56, 700 of the pen's 100 x 100 cells.
  const fs::path dir = testing::temp_dir("coverage", "straight");
  const RunDoneCoverage c = recorded_coverage(dir, true);
  ASSERT_TRUE(c.area.has_value());
  EXPECT_EQ(c.area->visited_cells, 700U);
  EXPECT_EQ(c.area->free_cells, 10000U);
  EXPECT_DOUBLE_EQ(c.area->cell_m, 0.03);
  EXPECT_NE(read_file(dir / kRunDoneFile)
                .find("coverage_area: {visited_cells: 700, free_cells: 10000, cell_m: 0.03, "
                      "fraction: 0.070000}\n"
                      "coverage_types: {presented: 3, outside: 1, model: 5, "
                      "anomalous_presented: 2, anomalous: 3}\n"),
            std::string::npos)
      << read_file(dir / kRunDoneFile);
  // The recorded trajectory gives the same cells (what merge computed before).
  const auto world = analysis::make_world(empty_pen().scenario);
  analysis::AreaCoverageOptions options;
  options.cell_m = 0.03;
  EXPECT_EQ(analysis::area_coverage(world, empty_pen().robot.body,
                                    analysis::read_trajectory(dir / "trajectory.csv"), options)
                .visited_cells,
            700U);
  fs::remove_all(dir);
}

TEST(RunCoverage, WithoutATruePoseTheAreaIsNotKnown) {
  // A real robot: trajectory.csv's true pose is the dead-reckoned one, so no area.
  const fs::path dir = testing::temp_dir("coverage", "no_truth");
  const RunDoneCoverage c = recorded_coverage(dir, false);
  EXPECT_FALSE(c.area.has_value());
  EXPECT_EQ(c.types.presented_types, 3U);
  EXPECT_EQ(c.types.presented_anomalous, 2U);
  EXPECT_NE(read_file(dir / kRunDoneFile).find("\ncoverage_area: none  # no true pose"),
            std::string::npos);
  fs::remove_all(dir);
}

/// A whole run.done (today's layout) with `coverage` as its coverage lines (line 9 on).
std::string run_done_with(const std::string& coverage) {
  return "cycles: 1\npresentations: 0\nantigen_types: 0\ncollisions: 0\nground_truth: true\n"
         "final_fp_rate: undefined\nfinal_fn_rate: undefined\n"
         "seeds: {world: 1, behaviour: 2, dca: 3}\n" +
         coverage + "files:\n  config.yaml: {bytes: 0, fnv1a64: cbf29ce484222325}\n";
}

TEST(RunCoverage, LinesRoundTrip) {
  RunDoneCoverage c;
  c.area = analysis::AreaCoverage{27889, 17600, 0.025};
  c.types = {427, 123, 2, 84, 30};
  // An older run.done has neither line.
  RunDone done = parse_run_done(run_done_with(""), "x");
  EXPECT_FALSE(done.coverage);
  done.coverage = done_coverage(c);
  const RunDone read = parse_run_done(run_done_text(done), "x");
  ASSERT_TRUE(read.coverage);
  const RunDoneCoverage back = run_done_coverage(*read.coverage);
  ASSERT_TRUE(back.area);
  EXPECT_EQ(back.area->free_cells, 27889U);
  EXPECT_EQ(back.area->visited_cells, 17600U);
  EXPECT_EQ(back.area->cell_m, 0.025);
  EXPECT_EQ(back.types.model_types, 427U);
  EXPECT_EQ(back.types.presented_types, 123U);
  EXPECT_EQ(back.types.outside_types, 2U);
  EXPECT_EQ(back.types.anomalous_types, 84U);
  EXPECT_EQ(back.types.presented_anomalous, 30U);
  c.area.reset();
  done.coverage = done_coverage(c);
  const RunDone none = parse_run_done(run_done_text(done), "x");
  ASSERT_TRUE(none.coverage);
  EXPECT_FALSE(none.coverage->area);
  EXPECT_EQ(none.coverage->types.presented, 123U);
}

TEST(RunCoverage, MalformedLinesNameTheLineAndKey) {
  const std::string types =
      "coverage_types: {presented: 3, outside: 1, model: 5, anomalous_presented: 2, anomalous: "
      "3}\n";
  auto error = [](const std::string& coverage) {
    try {
      parse_run_done(run_done_with(coverage), "r/run.done");
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_EQ(error(types), "r/run.done:10:1: coverage_area: missing (it has coverage_types)");
  EXPECT_EQ(error("coverage_area: {visited_cells: 7, free_cells: x, cell_m: 0.03, "
                  "fraction: 0.700000}\n" +
                  types),
            "r/run.done:9:47: coverage_area.free_cells: expected an integer, got 'x'");
  EXPECT_EQ(error("coverage_area: {visited_cells: 7, free_cells: 10, cell_m: 0.03, "
                  "fraction: 0.500000}\n" +
                  types),
            "r/run.done:9:75: coverage_area.fraction: 0.500000 is not visited_cells / free_cells "
            "(0.700000)");
  EXPECT_EQ(error("coverage_area: {visited_cells: 11, free_cells: 10, cell_m: 0.03, "
                  "fraction: 1.100000}\n" +
                  types),
            "r/run.done:9:16: coverage_area: more cells visited than free");
  EXPECT_EQ(error("coverage_area: {visited: 7}\n" + types),
            "r/run.done:9:17: coverage_area.visited: unknown key");
  EXPECT_EQ(error("coverage_area: none\ncoverage_types: {presented: 6, outside: 1, model: 5, "
                  "anomalous_presented: 2, anomalous: 3}\n"),
            "r/run.done:10:17: coverage_types: a count exceeds the one it is part of");
  EXPECT_EQ(error("coverage_area: none\n" + types + types),
            "r/run.done:11:1: coverage_types: given twice");
}

}  // namespace
}  // namespace dcabot::experiment
