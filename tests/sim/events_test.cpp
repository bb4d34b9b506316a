// Scenario events in the simulated world: the laser sees an object appear at
// its event time and follow its path (analytic ranges), a moving box pushes
// the robot aside, and the camera draws what appeared.
#include <gtest/gtest.h>

#include "analytic.hpp"
#include "dcabot/config/load.hpp"
#include "dcabot/sim/sim_device.hpp"

namespace dcabot::sim {
namespace {

constexpr double kLaserAheadM = 0.4 + config::LaserSpec{}.mount_x_m;  // the beam's origin, y

/// The robot at (1.5, 0.4) facing +y (north) in the 3 m pen, still, without noise.
config::Config config_with(const std::string& objects) {
  config::Config c;
  c.scenario = config::parse_scenario(
      "name: t\npen: {width_m: 3, depth_m: 3}\n"
      "start: {x_m: 1.5, y_m: 0.4, heading_deg: 90}\n" +
          objects,
      "t.yaml");
  c.sensors.noise = false;
  return c;
}

/// The middle beam (straight ahead) of the laser frame, or nothing.
std::optional<double> ahead_m(const robot::SensorFrame& f) {
  if (!f.laser) return std::nullopt;
  return f.laser->range_m[f.laser->range_m.size() / 2];
}

TEST(SimEvents, TheLaserSeesABoxFromItsAppearTimeOn) {
  const config::Config c = config_with(
      "boxes: [{name: K, x_m: 1.5, y_m: 1.5, size_x_m: 0.2, size_y_m: 0.2, height_m: 0.5, "
      "present: false}]\n"
      "events: [{t_s: 1.0, object: K, action: appear}]\n");
  SimDevice dev(c, 1, {.camera = false});
  for (int k = 1; k <= 15; ++k) {
    const robot::SensorFrame f = dev.read();
    ASSERT_TRUE(ahead_m(f)) << f.stamp_s;
    // Before: the north wall at y = 3; from 1.0 s: the box's south face at y = 1.4.
    const double expected = f.stamp_s < 1.0 - 1e-9 ? 3.0 - kLaserAheadM : 1.4 - kLaserAheadM;
    EXPECT_NEAR(*ahead_m(f), expected, 1e-3) << "t = " << f.stamp_s;
  }
}

TEST(SimEvents, TheLaserFollowsABoxAlongItsPath) {
  // From y = 2.0 towards the robot at 0.1 m/s from t = 0.5 s, stopping at y = 1.2.
  const config::Config c = config_with(
      "boxes: [{name: K, x_m: 1.5, y_m: 2.0, size_x_m: 0.2, size_y_m: 0.2, height_m: 0.5}]\n"
      "events: [{t_s: 0.5, object: K, action: follow, waypoints: [[1.5, 1.2]], "
      "speed_mps: 0.1}]\n");
  SimDevice dev(c, 1, {.camera = false});
  for (int k = 1; k <= 120; ++k) {
    const robot::SensorFrame f = dev.read();
    const double centre_y = std::max(1.2, 2.0 - 0.1 * std::max(0.0, f.stamp_s - 0.5));
    EXPECT_NEAR(*ahead_m(f), centre_y - 0.1 - kLaserAheadM, 1e-3) << "t = " << f.stamp_s;
  }
}

TEST(SimEvents, AMovingBoxPushesTheRobot) {
  // The robot faces east at (1.5, 1.0): its front is at x = 1.71. A box comes from the
  // east to x = 1.75, its west face at 1.65: the robot must give way by 6 cm or more.
  config::Config c = config_with(
      "boxes: [{name: K, x_m: 2.5, y_m: 1.0, size_x_m: 0.2, size_y_m: 0.4, height_m: 0.5}]\n"
      "events: [{t_s: 0.1, object: K, action: follow, waypoints: [[1.75, 1.0]], "
      "speed_mps: 0.2}]\n");
  c.scenario.start = {1.5, 1.0, 0};
  SimDevice dev(c, 1, {.camera = false});
  for (int k = 0; k < 60; ++k) dev.read();  // 6 s: the box arrived at 3.85 s
  const config::Pose2 pose = dev.true_pose();
  EXPECT_LT(pose.x_m, 1.5 - 0.06 + 0.005);
  EXPECT_GT(pose.x_m, 1.3);  // pushed, not thrown
  EXPECT_NEAR(pose.y_m, 1.0, 0.02);
  // The box stands where its path ends: the laser sees its west face.
  const robot::SensorFrame f = dev.read();
  EXPECT_NEAR(*ahead_m(f), 1.65 - (pose.x_m + config::LaserSpec{}.mount_x_m), 2e-3);
}

/// Pixels of the image that are strongly pink.
int pink_pixels(const robot::CameraImage& image) {
  int n = 0;
  for (std::size_t i = 0; i + 2 < image.rgb.size(); i += 3)
    if (image.rgb[i] > 150 && image.rgb[i + 1] < 120 && image.rgb[i + 2] > 100) ++n;
  return n;
}

TEST(SimEvents, TheCameraDrawsWhatAppeared) {
  const config::Config c = config_with(
      "cylinders: [{name: I, x_m: 1.5, y_m: 1.3, radius_m: 0.1, height_m: 0.25, "
      "colour: [255, 105, 180], present: false}]\n"
      "events: [{t_s: 0.5, object: I, action: appear}, {t_s: 0.8, object: I, action: "
      "disappear}]\n");
  SimDevice dev(c, 1);
  std::vector<int> pink;
  for (int k = 1; k <= 10; ++k) {
    const robot::SensorFrame f = dev.read();
    ASSERT_TRUE(f.camera);
    pink.push_back(pink_pixels(*f.camera));
  }
  EXPECT_EQ(pink[3], 0);    // 0.4 s
  EXPECT_GT(pink[4], 200);  // 0.5 s: a cylinder 0.9 m ahead
  EXPECT_EQ(pink[6], pink[4]);
  EXPECT_EQ(pink[7], 0);  // 0.8 s: gone
}

}  // namespace
}  // namespace dcabot::sim
