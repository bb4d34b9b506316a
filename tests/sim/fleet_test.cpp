// Several robots in one world: they see, hit and film each other; the
// lockstep fleet gives the same frames whatever order its members read in.
#include <gtest/gtest.h>

#include <cmath>

#include "analytic.hpp"
#include "dcabot/common/error.hpp"
#include "dcabot/render/renderer.hpp"
#include "dcabot/sim/camera.hpp"
#include "dcabot/sim/sensors.hpp"
#include "dcabot/sim/sim_device.hpp"
#include "dcabot/sim/sim_fleet.hpp"

namespace dcabot::sim {
namespace {

config::Config pen_config(bool noise) {
  config::Config c;
  c.scenario = test::oates_pen();
  c.scenario.cylinders.clear();  // nothing but the walls and the robots
  c.sensors.noise = noise;
  return c;
}

/// What the fleet puts above a robot's body for the others' sensors (sim_fleet.cpp).
double outline_top_m(const config::Config& c) {
  return std::max(c.sensors.laser.height_m, c.sensors.camera.mount_z_m) + 0.05;
}

TEST(Fleet, TheMiddleBeamReadsTheDistanceToTheOtherRobotsFace) {
  const config::Config c = pen_config(false);
  const config::BodySpec& b = c.robot.body;
  const double top_m = outline_top_m(c);
  // Robot 1 ahead, facing away: its rear face is length - front behind its axle.
  World world(c.scenario, {{"r0", b, {0.8, 1.5, 0}, top_m}, {"r1", b, {2.0, 1.5, 0}, top_m}}, 100);
  const double laser_x_m = 0.8 + c.sensors.laser.mount_x_m;
  const robot::LaserScan scan = scan_laser(world, 0, c.sensors.laser, 0.0, nullptr);
  ASSERT_EQ(scan.range_m.size(), 181u);
  const double rear_m = 2.0 - (b.length_m - b.front_m);
  EXPECT_NEAR(scan.range_m[90], rear_m - laser_x_m, 1e-5);
  // Turned to face +y, robot 1 shows its side: half its width from its box centre.
  World side(c.scenario, {{"r0", b, {0.8, 1.5, 0}, top_m}, {"r1", b, {2.0, 1.5, 90}, top_m}}, 100);
  const robot::LaserScan side_scan = scan_laser(side, 0, c.sensors.laser, 0.0, nullptr);
  EXPECT_NEAR(side_scan.range_m[90], 2.0 - b.width_m / 2 - laser_x_m, 1e-5);
  // Robot 1's beam back at robot 0: robot 0's front face, front_m ahead of its axle.
  World facing(c.scenario, {{"r0", b, {0.8, 1.5, 0}, top_m}, {"r1", b, {2.0, 1.5, 180}, top_m}},
               100);
  const robot::LaserScan back = scan_laser(facing, 1, c.sensors.laser, 0.0, nullptr);
  EXPECT_NEAR(back.range_m[90], (2.0 - c.sensors.laser.mount_x_m) - (0.8 + b.front_m), 1e-5);
}

TEST(Fleet, ARobotNeverSeesItselfAndARobotItsRaysMissChangesNothing) {
  const config::Config c = pen_config(false);
  const config::BodySpec& b = c.robot.body;
  const double top_m = outline_top_m(c);
  // Robot 1 stands behind robot 0's laser (which looks forward over 180 degrees).
  World alone(c.scenario, b, 100, {1.5, 1.5, 0});
  World two(c.scenario, {{"r0", b, {1.5, 1.5, 0}, top_m}, {"r1", b, {0.5, 1.5, 0}, top_m}}, 100);
  const robot::LaserScan a = scan_laser(alone, c.sensors.laser, 0.0, nullptr);
  const robot::LaserScan t = scan_laser(two, 0, c.sensors.laser, 0.0, nullptr);
  EXPECT_EQ(a.range_m, t.range_m);  // bit for bit: robot 0's own mesh is never hit
  SonarRing ring(c.sensors.sonar);
  for (int i = 1; i < 7; ++i) {  // the front array's side and forward transducers
    EXPECT_EQ(ring.fire(alone, i, nullptr), ring.fire(two, 0, i, nullptr)) << i;
  }
  // A rear transducer (170 degrees) hears robot 1's front face: between the
  // perpendicular distance and the distance along its axis.
  const auto& rear = c.sensors.sonar.transducers[12];
  ASSERT_NEAR(rear.heading_deg, 170.0, 1e-9);
  const double gap_m = (1.5 + rear.x_m) - (0.5 + b.front_m);
  const double heard_m = ring.fire(two, 0, 12, nullptr);
  EXPECT_GE(heard_m, gap_m - 1e-4);
  EXPECT_LE(heard_m, gap_m / std::cos(10 * test::kDeg) + 1e-4);
  EXPECT_GT(ring.fire(alone, 12, nullptr), gap_m + 0.5);  // alone: the west wall
}

TEST(Fleet, TwoRobotsDrivenIntoEachOtherRecordOnePairContact) {
  const config::Config c = pen_config(false);
  const config::BodySpec& b = c.robot.body;
  World world(c.scenario, {{"r0", b, {0.8, 1.5, 0}, 0}, {"r1", b, {2.2, 1.5, 180}, 0}}, 100);
  world.set_wheel_speeds(0, 0.3, 0.3);
  world.set_wheel_speeds(1, 0.3, 0.3);
  for (int i = 0; i < 400; ++i) world.step();  // they meet after about 1.6 s, then push
  EXPECT_EQ(world.pair_contact_count(0, 1), 1);
  EXPECT_EQ(world.pair_contact_count(1, 0), 1);
  ASSERT_EQ(world.collisions(0).size(), 1u);
  ASSERT_EQ(world.collisions(1).size(), 1u);
  EXPECT_EQ(world.collisions(0)[0].object, "r1");
  EXPECT_EQ(world.collisions(1)[0].object, "r0");
  EXPECT_EQ(world.collisions(0)[0].stamp_s, world.collisions(1)[0].stamp_s);
  // Gap between the front faces: 1.4 - 2 front_m, closed at 0.6 m/s.
  EXPECT_NEAR(world.collisions(0)[0].stamp_s, (1.4 - 2 * b.front_m) / 0.6, 0.03);
  EXPECT_TRUE(world.in_contact(0) && world.in_contact(1));
  // Pushing, they press in by at most a centimetre: neither went through the other.
  EXPECT_LT(world.pose(0).x_m + b.front_m, world.pose(1).x_m - b.front_m + 0.01);
}

TEST(Fleet, OverlappingNamesTheOtherRobot) {
  const config::Config c = pen_config(false);
  const config::BodySpec& b = c.robot.body;
  World world(c.scenario, {{"r0", b, {1.0, 1.5, 0}, 0}, {"r1", b, {1.3, 1.5, 0}, 0}}, 100);
  EXPECT_EQ(world.overlapping(0), std::vector<std::string>{"r1"});
  EXPECT_EQ(world.overlapping(1), std::vector<std::string>{"r0"});
}

/// The first camera frame robot `i` of `fleet` takes.
robot::CameraImage first_image(SimFleet& fleet, std::size_t i) {
  for (;;) {
    for (std::size_t m = 0; m < fleet.size(); ++m) {
      robot::SensorFrame f = fleet.device(m).read();
      if (m == i && f.camera) return *f.camera;
    }
  }
}

TEST(Fleet, ACameraDrawsTheOtherRobotInItsGreyWhereItStands) {
  const config::Config c = pen_config(false);
  // Robot 1 at (1, 1.5) looks along +x at robot 0 standing sideways at (2, 1.5).
  SimFleet both(c, {{&c, 1, {2.0, 1.5, 90}, "r0"}, {&c, 2, {1.0, 1.5, 0}, "r1"}});
  const robot::CameraImage seen = first_image(both, 1);
  SimFleet alone(c, {{&c, 2, {1.0, 1.5, 0}, "r1"}});
  const robot::CameraImage empty = first_image(alone, 0);
  // Robot 0's side face at x = 2 - width/2, half way up its outline.
  const double z_m = (0.02 + outline_top_m(c)) / 2;
  const auto px =
      render::project(camera_model(c.sensors.camera), camera_pose(c.sensors.camera, {1.0, 1.5, 0}),
                      2.0 - c.robot.body.width_m / 2, 1.5, z_m);
  ASSERT_TRUE(px.has_value());
  const auto at = [&](const robot::CameraImage& im, int k) {
    const std::size_t i = 3 * (std::size_t(px->v) * std::size_t(im.width_px) + std::size_t(px->u));
    return int(im.rgb[i + std::size_t(k)]);
  };
  // Lit grey: 0.22 x (ambient + diffuse) x 255 at most 56, equal channels.
  EXPECT_LE(at(seen, 0), 57);
  EXPECT_EQ(at(seen, 0), at(seen, 1));
  EXPECT_EQ(at(seen, 1), at(seen, 2));
  // Without robot 0 the far wall (0.8 grey) is there, far brighter.
  EXPECT_GT(at(empty, 0), 70);
}

/// A reply that depends on what the member saw, so a frame out of place shows.
robot::DriveCommand reply(const robot::SensorFrame& f, std::size_t member) {
  const double ahead_m = f.laser ? double(f.laser->range_m[90]) : 1.0;
  return {std::min(0.3, 0.2 * ahead_m), member == 0 ? 0.4 : -0.3};
}

void expect_same(const robot::SensorFrame& a, const robot::SensorFrame& b) {
  EXPECT_EQ(a.stamp_s, b.stamp_s);
  ASSERT_EQ(a.laser.has_value(), b.laser.has_value());
  if (a.laser) {
    EXPECT_EQ(a.laser->range_m, b.laser->range_m);
  }
  ASSERT_EQ(a.sonar.size(), b.sonar.size());
  for (std::size_t i = 0; i < a.sonar.size(); ++i)
    EXPECT_EQ(a.sonar[i].range_m, b.sonar[i].range_m);
  EXPECT_EQ(a.encoders->left_ticks, b.encoders->left_ticks);
  EXPECT_EQ(a.encoders->right_ticks, b.encoders->right_ticks);
  EXPECT_EQ(a.true_pose->x_m, b.true_pose->x_m);
  EXPECT_EQ(a.true_pose->heading_deg, b.true_pose->heading_deg);
  EXPECT_EQ(a.stalled, b.stalled);
}

TEST(Fleet, FramesAreTheSameWhateverOrderTheMembersReadIn) {
  const config::Config c = pen_config(true);
  const std::vector<Member> members{{&c, 11, {1.0, 1.0, 30}, "r0"},
                                    {&c, 12, {2.0, 2.0, 200}, "r1"}};
  SimFleet forward(c, members, {.camera = false}), backward(c, members, {.camera = false});
  for (int cycle = 0; cycle < 60; ++cycle) {
    robot::SensorFrame f[2], b[2];
    for (std::size_t m : {0u, 1u}) {
      f[m] = forward.device(m).read();
      forward.device(m).write(reply(f[m], m));
    }
    for (std::size_t m : {1u, 0u}) {
      b[m] = backward.device(m).read();
      backward.device(m).write(reply(b[m], m));
    }
    for (std::size_t m : {0u, 1u}) expect_same(f[m], b[m]);
  }
  EXPECT_EQ(forward.cycles(), 60);
  // They moved, and not alike.
  EXPECT_GT(std::hypot(forward.true_pose(0).x_m - 1.0, forward.true_pose(0).y_m - 1.0), 0.3);
  EXPECT_NE(forward.true_pose(0).x_m, forward.true_pose(1).x_m);
}

TEST(Fleet, AMemberMayReadAheadAndItsFramesWait) {
  const config::Config c = pen_config(false);
  SimFleet fleet(c, {{&c, 1, {1.0, 1.0, 0}, "r0"}, {&c, 2, {2.0, 2.0, 0}, "r1"}},
                 {.camera = false});
  EXPECT_NEAR(fleet.device(0).read().stamp_s, 0.1, 1e-12);
  EXPECT_NEAR(fleet.device(0).read().stamp_s, 0.2, 1e-12);
  EXPECT_NEAR(fleet.time_s(), 0.2, 1e-12);
  EXPECT_NEAR(fleet.device(1).read().stamp_s, 0.1, 1e-12);  // kept for it
  EXPECT_NEAR(fleet.device(1).read().stamp_s, 0.2, 1e-12);
  EXPECT_EQ(fleet.cycles(), 2);
}

TEST(Fleet, DeactivatingOneMemberStopsOnlyIt) {
  const config::Config c = pen_config(false);
  SimFleet fleet(c, {{&c, 1, {1.0, 1.0, 0}, "r0"}, {&c, 2, {1.0, 2.0, 0}, "r1"}},
                 {.camera = false});
  for (std::size_t m : {0u, 1u}) fleet.device(m).write({0.2, 0.0});
  fleet.device(1).deactivate();
  for (int i = 0; i < 10; ++i) {
    for (std::size_t m : {0u, 1u}) fleet.device(m).read();
  }
  EXPECT_NEAR(fleet.true_pose(0).x_m, 1.2, 0.003);
  EXPECT_NEAR(fleet.true_pose(1).x_m, 1.0, 1e-6);
}

TEST(Fleet, AOneMemberFleetIsSimDeviceBitForBit) {
  config::Config c = pen_config(true);
  c.scenario.start = {1.2, 0.8, 45};
  SimDevice device(c, 5, {.camera = false});
  SimFleet fleet(c, {{&c, 5, c.scenario.start, "solo"}}, {.camera = false});
  for (int cycle = 0; cycle < 40; ++cycle) {
    const robot::SensorFrame a = device.read(), b = fleet.device(0).read();
    expect_same(a, b);
    device.write(reply(a, 0));
    fleet.device(0).write(reply(b, 0));
  }
}

TEST(Fleet, MembersNeedOneControllerRate) {
  const config::Config c = pen_config(false);
  config::Config fast = c;
  fast.robot.controller.rate_hz = 20;
  const std::vector<Member> mixed{{&c, 1, {1, 1, 0}, "a"}, {&fast, 2, {2, 2, 0}, "b"}};
  EXPECT_THROW(SimFleet(c, mixed, {.camera = false}), InputError);
  EXPECT_THROW(SimFleet(c, std::vector<Member>{}, {.camera = false}), InputError);
}

}  // namespace
}  // namespace dcabot::sim
