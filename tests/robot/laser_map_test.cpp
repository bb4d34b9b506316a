// The laser's map of a scenario: what is in it, and its likelihood field
// against the analytic distance to the nearest wall or cylinder.
#include "dcabot/robot/laser_map.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "pen_world.hpp"

namespace dcabot::robot {
namespace {

/// Analytic distance from a point inside the pen to the nearest laser obstacle:
/// a wall's inner face or cylinder B's surface (A is below the scan plane).
double nearest_obstacle_m(double x, double y) {
  const double walls = std::min({x, y, 3.0 - x, 3.0 - y});
  return std::min(walls, std::hypot(x - 2.1, y - 0.9) - 0.1);
}

TEST(LaserMap, HoldsWallsAndTallObjectsOnly) {
  const LaserMap map(test::default_pen(), {});
  EXPECT_TRUE(map.occupied(2.1, 0.9));    // B, 0.60 m tall, reaches the 0.33 m plane
  EXPECT_FALSE(map.occupied(0.9, 2.1));   // A, 0.25 m: the laser passes over it
  EXPECT_TRUE(map.occupied(-0.02, 1.5));  // inside the west wall
  EXPECT_FALSE(map.occupied(1.5, 1.5));
  EXPECT_FALSE(map.free(2.1, 0.9, 0.0));
  EXPECT_TRUE(map.free(0.9, 2.1, 0.05));
  EXPECT_FALSE(map.free(3.2, 1.0, 0.0));  // outside the arena
}

TEST(LaserMap, FieldIsTheDistanceToTheNearestObstacleWithinOneCell) {
  const LaserMap map(test::default_pen(), {.resolution_m = 0.01, .max_distance_m = 2.0});
  Rng rng(3);
  for (int i = 0; i < 2000; ++i) {
    const double x = rng.uniform(0.02, 2.98), y = rng.uniform(0.02, 2.98);
    if (std::hypot(x - 2.1, y - 0.9) < 0.12) continue;
    const double truth = std::min(2.0, nearest_obstacle_m(x, y));
    // Cell centres to cell centres: off by at most a cell diagonal.
    EXPECT_NEAR(map.distance_m(x, y), truth, 0.0142) << x << ", " << y;
  }
}

TEST(LaserMap, FieldIsClampedAndMaximalOffTheGrid) {
  const LaserMap map(test::default_pen(), {.max_distance_m = 0.3});
  EXPECT_FLOAT_EQ(map.distance_m(1.5, 1.5), 0.3F);
  EXPECT_EQ(map.distance_m(-5.0, 1.0), 0.3);
  EXPECT_EQ(map.distance_m(1.0, 40.0), 0.3);
}

TEST(LaserMap, RejectsAGridBeyondOneHundredMillionCells) {
  config::ScenarioSpec huge = test::default_pen();
  huge.max_x_m = huge.max_y_m = 1000;
  EXPECT_THROW(LaserMap(huge, {.resolution_m = 0.01}), std::invalid_argument);
}

}  // namespace
}  // namespace dcabot::robot
