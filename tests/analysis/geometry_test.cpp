#include "dcabot/analysis/geometry.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "scenarios.hpp"

namespace dcabot::analysis {
namespace {

TEST(AnalysisGeometry, RayMeetsDiscAtAnalyticDistance) {
  World2d world;
  world.discs.push_back({2.0, 1.0, 0.5, true});
  // From (0, 1) along +x: the circle's near side at x = 1.5.
  auto hit = cast_ray(world, 0.0, 1.0, 1.0, 0.0, 10.0);
  ASSERT_TRUE(hit);
  EXPECT_NEAR(hit->distance_m, 1.5, 1e-12);
  EXPECT_TRUE(hit->anomalous);
  // Offset chord: y = 1.3 meets x = 2 - sqrt(0.25 - 0.09) = 1.6.
  hit = cast_ray(world, 0.0, 1.3, 1.0, 0.0, 10.0);
  ASSERT_TRUE(hit);
  EXPECT_NEAR(hit->distance_m, 1.6, 1e-12);
  EXPECT_FALSE(cast_ray(world, 0.0, 1.6, 1.0, 0.0, 10.0));   // passes above
  EXPECT_FALSE(cast_ray(world, 0.0, 1.0, -1.0, 0.0, 10.0));  // points away
  EXPECT_FALSE(cast_ray(world, 0.0, 1.0, 1.0, 0.0, 1.4));    // beyond range
}

TEST(AnalysisGeometry, RayMeetsRotatedBoxFace) {
  World2d world;
  // A 1 x 0.2 box at (2, 0) rotated 90 deg: it spans x 1.9..2.1, y -0.5..0.5.
  const double c = std::cos(std::numbers::pi / 2), s = std::sin(std::numbers::pi / 2);
  world.rects.push_back({2.0, 0.0, 0.5, 0.1, c, s, false});
  auto hit = cast_ray(world, 0.0, 0.4, 1.0, 0.0, 10.0);
  ASSERT_TRUE(hit);
  EXPECT_NEAR(hit->distance_m, 1.9, 1e-12);
  EXPECT_FALSE(hit->anomalous);
  EXPECT_FALSE(cast_ray(world, 0.0, 0.6, 1.0, 0.0, 10.0));
  // Diagonal ray from the origin at 45 deg meets the face x = 1.9 at y = 1.9: above the box.
  const double d = std::sqrt(0.5);
  EXPECT_FALSE(cast_ray(world, 0.0, 0.0, d, d, 10.0));
  hit = cast_ray(world, 1.5, 0.0, d, d, 10.0);  // meets x = 1.9 at y = 0.4
  ASSERT_TRUE(hit);
  EXPECT_NEAR(hit->distance_m, 0.4 * std::sqrt(2.0), 1e-12);
}

TEST(AnalysisGeometry, NearestOfSeveralShapesWins) {
  const World2d world = make_world(testing::oates2007());
  // From (0.9, 1.5) straight up: A's lower side at y = 2.0, before the north wall at 3.0.
  auto hit = cast_ray(world, 0.9, 1.5, 0.0, 1.0, 10.0);
  ASSERT_TRUE(hit);
  EXPECT_NEAR(hit->distance_m, 0.5, 1e-12);
  EXPECT_TRUE(hit->anomalous);
  // Straight down from there: the south wall's inner face at y = 0.
  hit = cast_ray(world, 0.9, 1.5, 0.0, -1.0, 10.0);
  ASSERT_TRUE(hit);
  EXPECT_NEAR(hit->distance_m, 1.5, 1e-12);
  EXPECT_FALSE(hit->anomalous);
}

TEST(AnalysisGeometry, BlockedInsideShapesAndOutsideArena) {
  const World2d world = make_world(testing::oates2007());
  EXPECT_TRUE(blocked(world, 0.9, 2.1));        // A's centre
  EXPECT_TRUE(blocked(world, 0.95, 2.1));       // inside A
  EXPECT_FALSE(blocked(world, 1.05, 2.1));      // 0.15 from A's centre
  EXPECT_TRUE(blocked(world, 1.05, 2.1, 0.1));  // within a 0.1 m clearance
  EXPECT_TRUE(blocked(world, -0.01, 1.0));      // outside the bounds
  EXPECT_TRUE(blocked(world, 1.0, 3.01));
  EXPECT_FALSE(blocked(world, 0.01, 1.0));
  EXPECT_TRUE(blocked(world, 0.01, 1.0, 0.02));  // within 0.02 of the west wall
}

}  // namespace
}  // namespace dcabot::analysis
