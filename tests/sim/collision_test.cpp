// Collisions: driving into a wall or a cylinder is recorded, and the body stops
// at the surface instead of passing through, even at speed.
#include <gtest/gtest.h>

#include "analytic.hpp"
#include "dcabot/sim/world.hpp"

namespace dcabot::sim {
namespace {

TEST(Collision, DrivingIntoTheEastWallIsRecordedAndStopsAtItsFace) {
  const config::BodySpec body;
  World world(test::oates_pen(), body, 100.0, {2.0, 1.5, 0});
  world.set_wheel_speeds(0.3, 0.3);
  for (int i = 0; i < 500; ++i) world.step();
  ASSERT_GE(world.collision_count(), 1);
  EXPECT_EQ(world.collisions().front().object, "wall_east");
  // The front face (front_m ahead of the axle) meets x = 3 after (3 - 0.21 - 2) / 0.3 s.
  const double contact_x_m = 3.0 - body.front_m;
  EXPECT_NEAR(world.collisions().front().stamp_s, (contact_x_m - 2.0) / 0.3, 0.05);
  EXPECT_LT(world.pose().x_m, contact_x_m + 0.005);
  EXPECT_GT(world.pose().x_m, contact_x_m - 0.02);
  EXPECT_TRUE(world.in_contact());
}

TEST(Collision, AFastRobotDoesNotTunnelThroughAWall) {
  const config::BodySpec body;
  World world(test::oates_pen(), body, 100.0, {1.5, 1.5, 90});
  world.set_wheel_speeds(4.0, 4.0);  // 4 cm per step, near the wall's 5 cm
  for (int i = 0; i < 200; ++i) world.step();
  EXPECT_LT(world.pose().y_m, 3.0 - body.front_m + 0.01);
  EXPECT_EQ(world.collisions().front().object, "wall_north");
}

TEST(Collision, ACylinderIsAnObstacleAndEachNewContactCountsOnce) {
  const config::BodySpec body;
  // Facing B (centre 2.1, 0.9, radius 0.1) head on from the west.
  World world(test::oates_pen(), body, 100.0, {1.2, 0.9, 0});
  world.set_wheel_speeds(0.2, 0.2);
  for (int i = 0; i < 400; ++i) world.step();
  ASSERT_EQ(world.collision_count(), 1);
  EXPECT_EQ(world.collisions().front().object, "B");
  EXPECT_LT(world.pose().x_m, 2.0 - body.front_m + 0.01);
  world.set_wheel_speeds(-0.2, -0.2);  // back off: contact ends, no new count
  for (int i = 0; i < 100; ++i) world.step();
  EXPECT_FALSE(world.in_contact());
  EXPECT_EQ(world.collision_count(), 1);
}

TEST(Collision, APlacedBodyReportsWhatItOverlaps) {
  World inside(test::oates_pen(), {}, 100.0, {0.9, 2.1, 0});
  EXPECT_EQ(inside.overlapping(), std::vector<std::string>{"A"});
  World clear(test::oates_pen(), {}, 100.0, {1.5, 1.5, 0});
  EXPECT_TRUE(clear.overlapping().empty());
}

}  // namespace
}  // namespace dcabot::sim
