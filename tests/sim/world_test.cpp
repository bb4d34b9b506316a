// World::cast_ray visits the sensor meshes directly; Bullet's general
// rayTest (broadphase tree + collision filter) must give the same bits.
#include "dcabot/sim/world.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <string>

#include "analytic.hpp"
#include "dcabot/common/rng.hpp"
#include "dcabot/config/load.hpp"

namespace dcabot::sim {
namespace {

config::ScenarioSpec shipped(const std::string& name) {
  return config::load_scenario(std::string(DCABOT_SOURCE_DIR) + "/scenarios/" + name);
}

/// Random rays from random points in and around the arena (heights from the
/// floor to above the walls, the laser plane and sonar cones among them).
/// Bullet's broadphase boxes are tight until the first physics step fattens
/// them (by gContactBreakingThreshold); before it, Bullet's own rayTest can
/// miss a ray that only grazes a box's edge. A run reads its sensors after
/// steps, so the reference is Bullet on a stepped world.
void expect_bit_equal_casts(const config::ScenarioSpec& scenario, std::uint64_t seed) {
  const World fresh(scenario, {}, 100.0, scenario.start);
  World stepped(scenario, {}, 100.0, scenario.start);
  stepped.step();
  Rng rng(seed);
  int hits = 0, fresh_bullet_missed = 0;
  for (int i = 0; i < 20000; ++i) {
    const Eigen::Vector3d from{rng.uniform(scenario.min_x_m - 0.5, scenario.max_x_m + 0.5),
                               rng.uniform(scenario.min_y_m - 0.5, scenario.max_y_m + 0.5),
                               i % 4 == 0 ? 0.33 : rng.uniform(0.01, 0.8)};
    const double azimuth = rng.uniform(0, 2 * std::numbers::pi);
    const double elevation = i % 4 == 0 ? 0.0 : rng.uniform(-0.4, 0.4);
    const Eigen::Vector3d dir{std::cos(elevation) * std::cos(azimuth),
                              std::cos(elevation) * std::sin(azimuth), std::sin(elevation)};
    const double max_m = i % 2 == 0 ? 8.0 : 5.0;
    const auto direct = fresh.cast_ray(from, dir, max_m);
    const auto bullet = stepped.cast_ray_broadphase(from, dir, max_m);
    ASSERT_EQ(direct.has_value(), bullet.has_value()) << "ray " << i;
    if (direct) {
      ASSERT_EQ(*direct, *bullet) << "ray " << i;  // exact, not near
      ++hits;
    }
    ASSERT_EQ(stepped.cast_ray(from, dir, max_m), direct) << "ray " << i;
    // Where Bullet on the fresh world differs, it missed a hit (never found a nearer one).
    const auto bullet_fresh = fresh.cast_ray_broadphase(from, dir, max_m);
    if (bullet_fresh != direct) {
      ++fresh_bullet_missed;
      ASSERT_TRUE(direct.has_value()) << "ray " << i;
      ASSERT_TRUE(!bullet_fresh || *bullet_fresh > *direct) << "ray " << i;
    }
  }
  EXPECT_GT(hits, 8000);               // about half the rays meet something
  EXPECT_LT(fresh_bullet_missed, 20);  // grazing rays are rare
}

TEST(WorldRays, DirectCastEqualsBulletsRayTestInThePaperPen) {
  expect_bit_equal_casts(test::oates_pen(), 1);
  expect_bit_equal_casts(shipped("oates2007.yaml"), 2);
}

TEST(WorldRays, DirectCastEqualsBulletsRayTestInTheLargePen) {
  expect_bit_equal_casts(shipped("large_pen.yaml"), 3);
}

TEST(WorldRays, FloorAndRobotAreNeverHit) {
  const config::ScenarioSpec scenario = test::oates_pen();
  const World world(scenario, {}, 100.0, {1.5, 1.5, 0});
  // Straight down from above the robot: through the body and onto the floor.
  EXPECT_FALSE(world.cast_ray({1.5, 1.5, 1.0}, {0, 0, -1}, 2.0).has_value());
  // Level, east, from the body's centre: the east wall's inner face at x = 3.
  const auto east = world.cast_ray({1.5, 1.5, 0.33}, {1, 0, 0}, 8.0);
  ASSERT_TRUE(east.has_value());
  EXPECT_NEAR(*east, 1.5, 1e-6);
}

}  // namespace
}  // namespace dcabot::sim
