#include "dcabot/analysis/coverage.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <stdexcept>
#include <vector>

#include "dcabot/robot_io/antigen.hpp"
#include "scenarios.hpp"

namespace dcabot::analysis {
namespace {

// A 0.5 m x 0.4 m body centred on its pose point: front and rear 0.25 m, sides 0.2 m.
config::BodySpec square_body() {
  config::BodySpec body;
  body.length_m = 0.5;
  body.width_m = 0.4;
  body.front_m = 0.25;
  return body;
}

TrajectoryRecord pose(double t_s, double x_m, double y_m, double heading_deg) {
  return {t_s, x_m, y_m, heading_deg, x_m, y_m, heading_deg};
}

AreaCoverageOptions cells(double cell_m, Footprint footprint = Footprint::body) {
  return {cell_m, footprint};
}

TEST(AnalysisCoverage, StraightPathInAnEmptyPen) {
  // Along +x from (1.02, 1.5) to (2.02, 1.5), recorded only at its ends: the
  // body sweeps x in [0.77, 2.27], y in [1.3, 1.7]. With 0.1 m cells (centres
  // at 0.05 + 0.1 k) that is columns 0.85..2.25 (15) x rows 1.35..1.65 (4) =
  // 60 of the 30 x 30 = 900 cells: 1.5 m x 0.4 m / 9 m^2 = 1/15.
  const World2d pen = make_world(testing::pen(3.0, 3.0));
  const std::vector<TrajectoryRecord> path{pose(0, 1.02, 1.5, 0), pose(10, 2.02, 1.5, 0)};
  AreaCoverage c = area_coverage(pen, square_body(), path, cells(0.1));
  EXPECT_EQ(c.free_cells, 900U);
  EXPECT_EQ(c.visited_cells, 60U);
  EXPECT_DOUBLE_EQ(*c.fraction(), 1.0 / 15.0);
  // 30 mm cells (the truth grid): centres 0.015 + 0.03 k; columns k = 26..75
  // (50) and rows 43..56 (14): 700 of 100 x 100.
  c = area_coverage(pen, square_body(), path, cells(0.03));
  EXPECT_EQ(c.free_cells, 10000U);
  EXPECT_EQ(c.visited_cells, 700U);
  // The same path sampled every 0.1 m covers the same cells.
  std::vector<TrajectoryRecord> dense;
  for (int k = 0; k <= 10; ++k) dense.push_back(pose(k, 1.02 + 0.1 * k, 1.5, 0));
  EXPECT_EQ(area_coverage(pen, square_body(), dense, cells(0.03)).visited_cells, 700U);
}

TEST(AnalysisCoverage, TrackerFedOnePoseAtATimeIsTheWholePath) {
  // The straight path above, fed as a recorder feeds it: 700 cells of 10000
  // (columns 26..75 x rows 43..56 at 30 mm), whether sampled at its ends or
  // every 0.1 m, and a tracker moved mid-path keeps what it marked.
  const World2d pen = make_world(testing::pen(3.0, 3.0));
  AreaTracker ends(pen, square_body(), cells(0.03));
  ends.add(1.02, 1.5, 0);
  EXPECT_EQ(ends.result().visited_cells, 16U * 14U);  // the body alone: columns 26..41
  ends.add(2.02, 1.5, 0);
  EXPECT_EQ(ends.result().free_cells, 10000U);
  EXPECT_EQ(ends.result().visited_cells, 700U);
  AreaTracker dense(pen, square_body(), cells(0.03));
  for (int k = 0; k <= 5; ++k) dense.add(1.02 + 0.1 * k, 1.5, 0);
  AreaTracker moved = std::move(dense);
  for (int k = 6; k <= 10; ++k) moved.add(1.02 + 0.1 * k, 1.5, 0);
  EXPECT_EQ(moved.result().visited_cells, 700U);
  // A wandering path with turns and a gap: the same cells as area_coverage.
  const double nan = std::numeric_limits<double>::quiet_NaN();
  std::vector<TrajectoryRecord> path;
  AreaTracker tracker(pen, square_body(), cells(0.03));
  for (int k = 0; k < 200; ++k) {
    const double t = 0.1 * k;
    path.push_back(pose(t, 1.5 + std::cos(t) * (0.3 + 0.04 * t), 1.5 + std::sin(2 * t) * 0.8,
                        k == 50 ? nan : std::fmod(37.0 * t, 360.0)));
    tracker.add(path.back().true_x_m, path.back().true_y_m, path.back().true_heading_deg);
  }
  const AreaCoverage whole = area_coverage(pen, square_body(), path, cells(0.03));
  EXPECT_GT(whole.visited_cells, 700U);
  EXPECT_EQ(tracker.result().visited_cells, whole.visited_cells);
  EXPECT_THROW(AreaTracker(pen, square_body(), cells(0.0)), std::invalid_argument);
}

TEST(AnalysisCoverage, CentreFootprintMarksTheCellsOfThePath) {
  // x from 1.02 to 2.02 in row y = 1.5: cells floor(10.2) .. floor(20.2), 11 of 900.
  const World2d pen = make_world(testing::pen(3.0, 3.0));
  const std::vector<TrajectoryRecord> path{pose(0, 1.02, 1.5, 0), pose(10, 2.02, 1.5, 0)};
  const AreaCoverage c = area_coverage(pen, square_body(), path, cells(0.1, Footprint::centre));
  EXPECT_EQ(c.visited_cells, 11U);
  EXPECT_DOUBLE_EQ(*c.fraction(), 11.0 / 900.0);
}

TEST(AnalysisCoverage, TurningInPlaceSweepsTheDiscOfTheHalfDiagonal) {
  // A full turn at (1.5, 1.5) sweeps the disc of radius hypot(0.25, 0.2) =
  // 0.320. Cell centres lie at offsets +-0.05, +-0.15, +-0.25 from it; those
  // within 0.320 (a^2 + b^2 <= 0.1025) are, per quadrant, (.05,.05) (.05,.15)
  // (.15,.05) (.05,.25) (.25,.05) (.15,.15) (.15,.25) (.25,.15): 8, so 32.
  const World2d pen = make_world(testing::pen(3.0, 3.0));
  const std::vector<TrajectoryRecord> turn{pose(0, 1.5, 1.5, 0), pose(1, 1.5, 1.5, 120),
                                           pose(2, 1.5, 1.5, 240), pose(3, 1.5, 1.5, 360)};
  EXPECT_EQ(area_coverage(pen, square_body(), turn, cells(0.1)).visited_cells, 32U);
  // Standing still at (1.52, 1.5), heading 0: the body alone, x in [1.27, 1.77]
  // and y in [1.3, 1.7], 5 x 4 centres.
  const std::vector<TrajectoryRecord> still{pose(0, 1.52, 1.5, 0)};
  EXPECT_EQ(area_coverage(pen, square_body(), still, cells(0.1)).visited_cells, 20U);
}

TEST(AnalysisCoverage, ObstaclesAndPartialCellsAreNotFree) {
  // A cylinder of radius 0.1 at (1.5, 1.5) covers the 4 centres at
  // (1.45|1.55, 1.45|1.55) (0.071 away); the next ones are 0.158 away.
  config::ScenarioSpec scenario = testing::pen(3.0, 3.0);
  scenario.cylinders.push_back(testing::cylinder("P_tall", 1.5, 1.5, 0.6, false));
  const World2d world = make_world(scenario);
  const std::vector<TrajectoryRecord> across{pose(0, 1.02, 1.5, 0), pose(10, 2.02, 1.5, 0)};
  const AreaCoverage c = area_coverage(world, square_body(), across, cells(0.1));
  EXPECT_EQ(c.free_cells, 896U);
  EXPECT_EQ(c.visited_cells, 56U);  // the body "passed over" the cylinder's cells: not counted
  // A 1.0 x 0.93 m pen in 0.1 m cells: 10 x 10 cells, the top row's centres
  // (y = 0.95) lie outside the bounds.
  EXPECT_EQ(
      area_coverage(make_world(testing::pen(1.0, 0.93)), square_body(), {}, cells(0.1)).free_cells,
      90U);
}

TEST(AnalysisCoverage, EdgeCases) {
  const World2d pen = make_world(testing::pen(3.0, 3.0));
  const AreaCoverage none = area_coverage(pen, square_body(), {}, cells(0.1));
  EXPECT_EQ(none.visited_cells, 0U);
  EXPECT_DOUBLE_EQ(*none.fraction(), 0.0);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const std::vector<TrajectoryRecord> gappy{pose(0, 1.02, 1.5, 0), pose(5, nan, 1.5, 0),
                                            pose(10, 2.02, 1.5, 0)};
  EXPECT_EQ(area_coverage(pen, square_body(), gappy, cells(0.1)).visited_cells, 60U);
  World2d empty;  // zero-size bounds: no cell at all
  EXPECT_FALSE(area_coverage(empty, square_body(), {}, cells(0.1)).fraction());
  EXPECT_THROW(area_coverage(pen, square_body(), {}, cells(0.0)), std::invalid_argument);
  EXPECT_THROW(area_coverage(pen, square_body(), {}, cells(1e-5)), std::invalid_argument);
}

// Antigen types of square (sx, 0) segment s in the default 300 mm / 30 deg encoding.
std::uint64_t type(int sx, int segment) { return robot::encode_antigen({sx, 0, segment}); }

TheoreticalModel three_anomalous_two_normal() {
  TheoreticalModel t;
  for (int s = 0; s < 5; ++s) {
    TheoreticalEntry e;
    e.antigen = type(1, s);
    e.square_x = 1;
    e.segment = s;
    e.anomalous = s < 3 ? 1 : 0;
    e.mcav = s < 3 ? 0.9 : 0.1;
    t.entries.push_back(e);
  }
  return t;
}

TEST(AnalysisCoverage, AntigenTypesPresented) {
  // Robot antigen: anomalous types 0 and 1 (twice), normal type 3, and one
  // type outside the table. True antigen: anomalous 2 only, and normal 4.
  const TheoreticalModel truth = three_anomalous_two_normal();
  const std::vector<PresentationRecord> presented{{1.0, 0, type(1, 0), 1, type(1, 2)},
                                                  {1.0, 1, type(1, 1), 0, type(1, 2)},
                                                  {2.0, 2, type(1, 1), 1, type(1, 4)},
                                                  {2.0, 3, type(1, 3), 0, type(1, 4)},
                                                  {3.0, 4, type(-1, 0), 0, type(1, 4)}};
  const AntigenCoverage robot = antigen_coverage(presented, AntigenSource::robot, truth);
  EXPECT_EQ(robot.model_types, 5U);
  EXPECT_EQ(robot.presented_types, 3U);
  EXPECT_EQ(robot.outside_types, 1U);
  EXPECT_EQ(robot.anomalous_types, 3U);
  EXPECT_EQ(robot.presented_anomalous, 2U);
  EXPECT_DOUBLE_EQ(*robot.fraction_presented(), 3.0 / 5.0);
  EXPECT_DOUBLE_EQ(*robot.fraction_anomalous_presented(), 2.0 / 3.0);

  const AntigenCoverage truepose = antigen_coverage(presented, AntigenSource::true_pose, truth);
  EXPECT_EQ(truepose.presented_types, 2U);
  EXPECT_EQ(truepose.outside_types, 0U);
  EXPECT_EQ(truepose.presented_anomalous, 1U);
  EXPECT_DOUBLE_EQ(*truepose.fraction_anomalous_presented(), 1.0 / 3.0);

  // The FN rate's denominator (FN + TP) is the anomalous types presented.
  const auto rows = compute_fpfn(presented, AntigenSource::robot, truth, 0.6, 1.0, 3.0);
  EXPECT_EQ(rows.back().tp + rows.back().fn, robot.presented_anomalous);
  EXPECT_EQ(rows.back().types_seen, robot.presented_types + robot.outside_types);
}

TEST(AnalysisCoverage, AntigenTypesFromTheDistinctTypesPresented) {
  // The robot's types of the presentations above, as a run's MCAV table holds them.
  const TheoreticalModel truth = three_anomalous_two_normal();
  const std::vector<std::uint64_t> types{type(1, 0), type(1, 1), type(1, 3), type(-1, 0)};
  const AntigenCoverage c = antigen_coverage(types, truth);
  EXPECT_EQ(c.model_types, 5U);
  EXPECT_EQ(c.presented_types, 3U);
  EXPECT_EQ(c.outside_types, 1U);
  EXPECT_EQ(c.anomalous_types, 3U);
  EXPECT_EQ(c.presented_anomalous, 2U);
}

TEST(AnalysisCoverage, AntigenFractionsUndefinedWithoutTypes) {
  const AntigenCoverage none = antigen_coverage({}, AntigenSource::robot, TheoreticalModel{});
  EXPECT_FALSE(none.fraction_presented());
  EXPECT_FALSE(none.fraction_anomalous_presented());
  TheoreticalModel normal = three_anomalous_two_normal();
  for (auto& e : normal.entries) e.anomalous = 0;
  const AntigenCoverage c = antigen_coverage({}, AntigenSource::robot, normal);
  EXPECT_DOUBLE_EQ(*c.fraction_presented(), 0.0);
  EXPECT_FALSE(c.fraction_anomalous_presented());
}

}  // namespace
}  // namespace dcabot::analysis
