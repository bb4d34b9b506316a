// The coverage planner on analytic grids: path lengths computed by hand,
// a wall's gap, and the inflation keeping every path point clear.
#include "dcabot/robot/route_grid.hpp"

#include <algorithm>
#include <cmath>

#include <gtest/gtest.h>

#include "pen_world.hpp"

namespace dcabot::robot {
namespace {

constexpr double kCell_m = 0.1;
constexpr double kClearance_m = 0.325;  // a 0.25 m radius and a 0.075 m margin

/// A 3 m x 3 m arena with no walls: only its bounds are obstacles.
config::ScenarioSpec empty_room() {
  config::ScenarioSpec s;
  s.min_x_m = 0, s.min_y_m = 0, s.max_x_m = 3, s.max_y_m = 3;
  return s;
}

TEST(OccupancyGrid, FreeCellsAreTheClearanceFromTheBounds) {
  const OccupancyGrid grid(empty_room(), kCell_m, kClearance_m);
  ASSERT_EQ(grid.width(), 30);  // not 31 from 3 / 0.1 = 30.000000000000004
  ASSERT_EQ(grid.height(), 30);
  // Centres 0.05, 0.15, ...: free from 0.35 (>= 0.325) to 2.65.
  EXPECT_FALSE(grid.free(grid.cell_at(0.25, 1.5)));
  EXPECT_TRUE(grid.free(grid.cell_at(0.35, 1.5)));
  EXPECT_TRUE(grid.free(grid.cell_at(2.65, 2.65)));
  EXPECT_FALSE(grid.free(grid.cell_at(2.75, 1.5)));
  int free_cells = 0;
  for (int c = 0; c < grid.cell_count(); ++c) free_cells += grid.free(c) ? 1 : 0;
  EXPECT_EQ(free_cells, 24 * 24);
  EXPECT_EQ(grid.cell_at(-5, 99), grid.index(0, 29));  // clamped
  EXPECT_EQ(grid.nearest_free(0.0, 0.0), grid.cell_at(0.35, 0.35));
}

TEST(Wavefront, EmptyRoomIsTheOctileDistanceAndShortensToTheStraightLine) {
  const OccupancyGrid grid(empty_room(), kCell_m, kClearance_m);
  const int source = grid.cell_at(0.55, 0.55), goal = grid.cell_at(2.45, 1.25);
  const Wavefront w = wavefront(grid, source);
  // 19 cells across and 7 up: 7 diagonal steps and 12 straight ones.
  EXPECT_NEAR(w.distance_m[static_cast<std::size_t>(goal)], (7 * std::sqrt(2.0) + 12) * kCell_m,
              1e-9);
  const std::vector<Point2> cells = cell_path(grid, w, goal);
  ASSERT_EQ(cells.size(), 20U);
  EXPECT_NEAR(path_length_m(cells), (7 * std::sqrt(2.0) + 12) * kCell_m, 1e-9);
  const std::vector<Point2> path = shorten(grid, cells);
  ASSERT_EQ(path.size(), 2U);
  EXPECT_NEAR(path_length_m(path), std::hypot(1.9, 0.7), 1e-9);
  EXPECT_NEAR(path.front().x_m, 0.55, 1e-9);
  EXPECT_NEAR(path.back().y_m, 1.25, 1e-9);
}

TEST(Wavefront, AWallWithAGapIsCrossedThroughTheGap) {
  config::ScenarioSpec s = empty_room();
  // A wall along x = 1.5 (0.1 m thick) with a 0.7 m gap for y in (1.2, 1.9).
  s.walls = {{"low", 1.5, -0.5, 1.5, 1.2, 0.1, 0.5, {}},
             {"high", 1.5, 1.9, 1.5, 3.5, 0.1, 0.5, {}}};
  const OccupancyGrid grid(s, kCell_m, kClearance_m);
  // Inflated by 0.325, the gap leaves one free row (centre y 1.55) for columns 1.25..1.75.
  for (double x : {1.25, 1.35, 1.45, 1.55, 1.65, 1.75})
    for (double y = 0.05; y < 3; y += kCell_m)
      EXPECT_EQ(grid.free(grid.cell_at(x, y)), std::abs(y - 1.55) < 1e-6) << x << " " << y;
  const int source = grid.cell_at(0.55, 0.55), goal = grid.cell_at(2.45, 0.55);
  const Wavefront w = wavefront(grid, source);
  // By hand: 4 up and 6 diagonal to (1.15, 1.55), 1 + 5 + 1 along the row to
  // (1.85, 1.55), then 6 diagonal and 4 down: 12 diagonal and 15 straight steps.
  const double cells_m = (12 * std::sqrt(2.0) + 15) * kCell_m;
  EXPECT_NEAR(w.distance_m[static_cast<std::size_t>(goal)], cells_m, 1e-9);
  const std::vector<Point2> path = shorten(grid, cell_path(grid, w, goal));
  // It crosses x = 1.5 inside the gap's free row...
  bool crossed = false;
  for (std::size_t i = 1; i < path.size(); ++i) {
    const Point2 &a = path[i - 1], &b = path[i];
    if ((a.x_m - 1.5) * (b.x_m - 1.5) > 0) continue;
    const double y = a.y_m + (b.y_m - a.y_m) * (1.5 - a.x_m) / (b.x_m - a.x_m);
    EXPECT_NEAR(y, 1.55, 0.05);
    crossed = true;
  }
  EXPECT_TRUE(crossed);
  // ... and is no longer than the cells' path, no shorter than the straight
  // lines to and from the free row's ends (x 1.2 and 1.8, at least y 1.5).
  const double lower_m = 2 * std::hypot(1.2 - 0.55, 1.5 - 0.55) + 0.6;
  EXPECT_LE(path_length_m(path), cells_m + 1e-9);
  EXPECT_GE(path_length_m(path), lower_m);
  EXPECT_LT(path_length_m(path), cells_m - 0.1);  // shortened by line of sight
}

TEST(Wavefront, AClosedWallLeavesTheOtherSideUnreached) {
  config::ScenarioSpec s = empty_room();
  s.walls = {{"across", 1.5, -0.5, 1.5, 3.5, 0.1, 0.5, {}}};
  const OccupancyGrid grid(s, kCell_m, kClearance_m);
  const Wavefront w = wavefront(grid, grid.cell_at(0.55, 0.55));
  EXPECT_FALSE(w.reached(grid.cell_at(2.45, 0.55)));
  EXPECT_TRUE(cell_path(grid, w, grid.cell_at(2.45, 0.55)).empty());
  EXPECT_TRUE(w.reached(grid.cell_at(0.95, 2.45)));
  EXPECT_FALSE(wavefront(grid, grid.cell_at(0.05, 0.05)).reached(grid.cell_at(0.55, 0.55)));
}

/// The default pen's obstacles, measured independently of the grid: inner wall faces and both
/// cylinders.
double pen_clearance_m(double x, double y) {
  return std::min(
      {x, 3 - x, y, 3 - y, std::hypot(x - 0.9, y - 2.1) - 0.1, std::hypot(x - 2.1, y - 0.9) - 0.1});
}

TEST(Wavefront, InflationKeepsEveryPointOfThePathTheRadiusFromObstacles) {
  const config::ScenarioSpec pen = test::default_pen();
  const double radius_m = 0.25;
  const OccupancyGrid grid(pen, kCell_m, radius_m + kCell_m * std::sqrt(0.5));
  for (int c = 0; c < grid.cell_count(); ++c)  // the grid's clearance is the analytic one
    EXPECT_NEAR(grid.clearance_m(c),
                std::max(0.0, pen_clearance_m(grid.centre(c).x_m, grid.centre(c).y_m)), 1e-9);
  // Across the pen past both cylinders, corner to corner and side to side.
  const std::pair<Point2, Point2> trips[] = {{{0.45, 0.45}, {2.55, 2.55}},
                                             {{2.55, 0.45}, {0.45, 2.55}},
                                             {{0.5, 2.1}, {1.4, 2.1}},
                                             {{2.1, 0.45}, {2.1, 1.45}}};
  for (const auto& [from, to] : trips) {
    const Wavefront w = wavefront(grid, grid.nearest_free(from.x_m, from.y_m));
    const std::vector<Point2> path =
        shorten(grid, cell_path(grid, w, grid.nearest_free(to.x_m, to.y_m)));
    ASSERT_GE(path.size(), 2U);
    double closest_m = 1e9;
    for (std::size_t i = 1; i < path.size(); ++i)
      for (int k = 0; k <= 100; ++k) {
        const double u = k / 100.0;
        closest_m = std::min(
            closest_m, pen_clearance_m(path[i - 1].x_m + u * (path[i].x_m - path[i - 1].x_m),
                                       path[i - 1].y_m + u * (path[i].y_m - path[i - 1].y_m)));
      }
    EXPECT_GE(closest_m, radius_m);
  }
}

}  // namespace
}  // namespace dcabot::robot
