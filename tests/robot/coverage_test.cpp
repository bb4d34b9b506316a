// patrol.route coverage's goal choice on hand-made MCAV tables, and the
// controller's use of a view given from outside.
#include "dcabot/robot/coverage.hpp"

#include <cmath>

#include <gtest/gtest.h>

#include "dcabot/robot/controller.hpp"
#include "dcabot/robot_io/antigen.hpp"
#include "pen_world.hpp"
#include "vision_fixture.hpp"

namespace dcabot::robot {
namespace {

constexpr double kThreshold = 0.6;

/// A 3 m x 3 m arena without walls, 0.1 m cells inflated by 0.325 m: free
/// centres 0.35..2.65, so the reachable 300 mm squares are 1..8 both ways.
OccupancyGrid room() {
  config::ScenarioSpec s;
  s.min_x_m = 0, s.min_y_m = 0, s.max_x_m = 3, s.max_y_m = 3;
  return OccupancyGrid(s, 0.1, 0.325);
}

/// One presentation of every type of squares 1..8 (context 0: MCAV 0), except
/// `missing` segment of each square in `sparse`; those squares' types get context `context`.
dca::McavTable view_with(const config::AntigenSpec& antigen,
                         const std::vector<std::tuple<int, int, int, int>>& sparse) {
  dca::McavTable view;
  for (int sx = 1; sx <= 8; ++sx)
    for (int sy = 1; sy <= 8; ++sy)
      for (int k = 0; k < segment_count(antigen); ++k) {
        int context = 0;
        bool skip = false;
        for (const auto& [x, y, missing, c] : sparse)
          if (x == sx && y == sy) context = c, skip = (k == missing);
        if (!skip) view.add(encode_antigen({sx, sy, k}), context);
      }
  return view;
}

TEST(ChooseGoal, TheSquareSeenLeastAndItsSegmentSeenLeast) {
  const OccupancyGrid grid = room();
  const config::AntigenSpec antigen{};  // 300 mm, 30 deg
  const Wavefront w = wavefront(grid, grid.cell_at(1.55, 1.55));
  const auto goal =
      choose_goal(grid, w, antigen, view_with(antigen, {{6, 2, 7, 0}}), kThreshold, 90.0);
  ASSERT_TRUE(goal);
  EXPECT_EQ(goal->square_x, 6);
  EXPECT_EQ(goal->square_y, 2);
  EXPECT_EQ(goal->segment, 7);
  EXPECT_DOUBLE_EQ(goal->heading_deg, 225.0);
  // The square's centre (1.95, 0.75) is a cell centre: 4 diagonal and 4 straight steps.
  EXPECT_NEAR(goal->point.x_m, 1.95, 1e-9);
  EXPECT_NEAR(goal->point.y_m, 0.75, 1e-9);
  EXPECT_NEAR(goal->path_m, (4 * std::sqrt(2.0) + 4) * 0.1, 1e-9);
}

TEST(ChooseGoal, TiesGoToTheLeastSureThenTheNearestThenTheLowest) {
  const OccupancyGrid grid = room();
  const config::AntigenSpec antigen{};
  const Wavefront centre = wavefront(grid, grid.cell_at(1.55, 1.55));
  // Both squares have 11 presentations; (2, 5)'s are mature: MCAV 1, 0.4 from
  // the threshold, against (6, 2)'s MCAV 0, 0.6 from it.
  auto goal = choose_goal(grid, centre, antigen, view_with(antigen, {{6, 2, 7, 0}, {2, 5, 3, 1}}),
                          kThreshold, 0.0);
  ASSERT_TRUE(goal);
  EXPECT_EQ(std::pair(goal->square_x, goal->square_y), std::pair(2, 5));
  EXPECT_DOUBLE_EQ(goal->heading_deg, 105.0);
  // Equally sure: the nearer by path. From (1.55, 1.55), (2, 5)'s point (0.75, 1.65)
  // is 7 + sqrt 2 cells away and (6, 2)'s 4 + 4 sqrt 2; from (2.05, 1.05) the other way round.
  const dca::McavTable even = view_with(antigen, {{6, 2, 7, 0}, {2, 5, 3, 0}});
  goal = choose_goal(grid, centre, antigen, even, kThreshold, 0.0);
  EXPECT_EQ(std::pair(goal->square_x, goal->square_y), std::pair(2, 5));
  EXPECT_NEAR(goal->path_m, (7 + std::sqrt(2.0)) * 0.1, 1e-9);
  goal =
      choose_goal(grid, wavefront(grid, grid.cell_at(2.05, 1.05)), antigen, even, kThreshold, 0.0);
  EXPECT_EQ(std::pair(goal->square_x, goal->square_y), std::pair(6, 2));
  // Equally far ((1.35, 1.65) and (1.65, 1.35) from (1.55, 1.55)): the lower square.
  goal = choose_goal(grid, centre, antigen, view_with(antigen, {{5, 4, 0, 0}, {4, 5, 0, 0}}),
                     kThreshold, 0.0);
  EXPECT_EQ(std::pair(goal->square_x, goal->square_y), std::pair(4, 5));
}

TEST(ChooseGoal, SkippedSquaresWaitAndSegmentTiesTurnLeast) {
  const OccupancyGrid grid = room();
  const config::AntigenSpec antigen{};
  const Wavefront w = wavefront(grid, grid.cell_at(1.55, 1.55));
  // (6, 2) skipped: every other square ties, and the nearest is the robot's
  // own, (5, 5), at (1.65, 1.65).
  auto goal =
      choose_goal(grid, w, antigen, view_with(antigen, {{6, 2, 7, 0}}), kThreshold, 0.0, {{6, 2}});
  ASSERT_TRUE(goal);
  EXPECT_EQ(std::pair(goal->square_x, goal->square_y), std::pair(5, 5));
  // Nothing seen: the same square, arrived at with bearing 45 deg: segment 1.
  goal = choose_goal(grid, w, antigen, dca::McavTable{}, kThreshold, 300.0);
  EXPECT_EQ(std::pair(goal->square_x, goal->square_y), std::pair(5, 5));
  EXPECT_EQ(goal->segment, 1);
  // Starting on the square's point: the robot's own heading's segment (310 deg: 10).
  goal = choose_goal(grid, wavefront(grid, grid.cell_at(1.65, 1.65)), antigen, dca::McavTable{},
                     kThreshold, 310.0);
  EXPECT_EQ(goal->segment, 10);
  // 300 deg is as near segment 9's middle as 10's: the lower.
  goal = choose_goal(grid, wavefront(grid, grid.cell_at(1.65, 1.65)), antigen, dca::McavTable{},
                     kThreshold, 300.0);
  EXPECT_EQ(goal->segment, 9);
  // Every square skipped still leaves a goal; no free source leaves none.
  std::vector<std::pair<int, int>> all;
  for (int sx = 1; sx <= 8; ++sx)
    for (int sy = 1; sy <= 8; ++sy) all.push_back({sx, sy});
  EXPECT_TRUE(choose_goal(grid, w, antigen, dca::McavTable{}, kThreshold, 0.0, all));
  EXPECT_FALSE(choose_goal(grid, wavefront(grid, grid.cell_at(0.05, 0.05)), antigen,
                           dca::McavTable{}, kThreshold, 0.0));
}

TEST(Coverage, SweptRadiusIsTheFarthestBodyCorner) {
  const config::BodySpec body{};  // 0.511 long, 0.21 ahead of the axle, 0.425 wide
  EXPECT_NEAR(swept_radius_m(body), std::hypot(0.511 - 0.21, 0.2125), 1e-12);
}

/// A still robot's frame: no laser, no sonar (nothing near), encoders at zero.
SensorFrame still_frame(double t_s) {
  SensorFrame f;
  f.stamp_s = t_s;
  f.encoders = EncoderReading{t_s, 0, 0};
  return f;
}

TEST(Coverage, TheControllerChoosesByTheViewItIsGiven) {
  config::Config config;
  config.scenario = test::default_pen();
  config.patrol.route = config::Route::coverage;
  Controller controller(config, Vision(config.robot.vision, test::pink_training_bgr()), 1, 2);
  ASSERT_NE(controller.coverage(), nullptr);
  // Every type of the pen's squares seen once but square (7, 7)'s segment 2.
  dca::McavTable merged;
  for (int sx = 0; sx < 10; ++sx)
    for (int sy = 0; sy < 10; ++sy)
      for (int k = 0; k < 12; ++k)
        if (!(sx == 7 && sy == 7 && k == 2)) merged.add(encode_antigen({sx, sy, k}), 0);
  controller.set_view(&merged);
  const CycleRecord r = controller.step(still_frame(0.1));
  EXPECT_EQ(r.behaviour, BehaviourId::route);
  const auto& goal = controller.coverage()->goal();
  ASSERT_TRUE(goal);
  EXPECT_EQ(std::pair(goal->square_x, goal->square_y), std::pair(7, 7));
  EXPECT_EQ(goal->segment, 2);
  EXPECT_GT(controller.coverage()->path().size(), 1U);
}

TEST(Coverage, RouteWanderLeavesTheControllerAsItWas) {
  config::Config config;
  config.scenario = test::default_pen();
  ASSERT_EQ(config.patrol.route, config::Route::wander);  // the default
  Controller controller(config, Vision(config.robot.vision, test::pink_training_bgr()), 1, 2);
  EXPECT_EQ(controller.coverage(), nullptr);
  EXPECT_EQ(controller.step(still_frame(0.1)).behaviour, BehaviourId::wander);
  for (int k = 2; k <= 50; ++k)  // still frames: recovery takes over after a second
    EXPECT_NE(controller.step(still_frame(0.1 * k)).behaviour, BehaviourId::route);
  EXPECT_EQ(behaviour_name(BehaviourId::route), "route");
}

}  // namespace
}  // namespace dcabot::robot
