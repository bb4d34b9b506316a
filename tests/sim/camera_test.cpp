// The camera: pink pixels of a rendered frame fall where cylinder A projects
// through the camera model (render::project), with the projected area's count.
#include <gtest/gtest.h>

#include <algorithm>
#include <vector>

#include "analytic.hpp"
#include "dcabot/config/load.hpp"
#include "dcabot/sim/camera.hpp"

namespace dcabot::sim {
namespace {

struct P2 {
  double u, v;
};

double cross(const P2& o, const P2& a, const P2& b) {
  return (a.u - o.u) * (b.v - o.v) - (a.v - o.v) * (b.u - o.u);
}

/// Andrew's monotone chain; counter-clockwise in (u, v).
std::vector<P2> convex_hull(std::vector<P2> pts) {
  std::sort(pts.begin(), pts.end(),
            [](P2 a, P2 b) { return a.u < b.u || (a.u == b.u && a.v < b.v); });
  std::vector<P2> hull(2 * pts.size());
  std::size_t k = 0;
  for (std::size_t i = 0; i < pts.size(); ++i) {
    while (k >= 2 && cross(hull[k - 2], hull[k - 1], pts[i]) <= 0) --k;
    hull[k++] = pts[i];
  }
  for (std::size_t i = pts.size() - 1, t = k + 1; i > 0; --i) {
    while (k >= t && cross(hull[k - 2], hull[k - 1], pts[i - 1]) <= 0) --k;
    hull[k++] = pts[i - 1];
  }
  hull.resize(k - 1);
  return hull;
}

/// Signed distance from p to the hull's boundary, negative inside.
double hull_distance(const std::vector<P2>& hull, const P2& p) {
  double outside = -1e9, nearest_edge = 1e9;
  for (std::size_t i = 0; i < hull.size(); ++i) {
    const P2& a = hull[i];
    const P2& b = hull[(i + 1) % hull.size()];
    const double len = std::hypot(b.u - a.u, b.v - a.v);
    outside = std::max(outside, -cross(a, b, p) / len);  // > 0: beyond this edge
    const double t =
        std::clamp(((p.u - a.u) * (b.u - a.u) + (p.v - a.v) * (b.v - a.v)) / (len * len), 0.0, 1.0);
    nearest_edge = std::min(nearest_edge,
                            std::hypot(p.u - a.u - t * (b.u - a.u), p.v - a.v - t * (b.v - a.v)));
  }
  return outside > 0 ? nearest_edge : outside;
}

bool pink(const std::uint8_t* rgb) {
  const double r = rgb[0], g = rgb[1], b = rgb[2];
  const double hi = std::max({r, g, b}), lo = std::min({r, g, b});
  if (hi < 40 || (hi - lo) / hi < 0.3 || hi != r) return false;
  const double hue_deg = 60.0 * (g - b) / (hi - lo);  // red sector: -60..60
  return hue_deg < -10 && hue_deg > -60;              // pink is about -30 (330 deg)
}

TEST(Camera, PinkPixelsFillTheProjectionOfCylinderA) {
  const config::ScenarioSpec scenario = test::oates_pen();
  const config::CameraSpec spec;
  SimCamera camera(scenario, spec);
  // 1.1 m from A, facing it (heading 135 deg); B is behind the robot.
  const double back_m = 1.1 / std::sqrt(2.0);
  const config::Pose2 pose{0.9 + back_m, 2.1 - back_m, 135};
  const robot::CameraImage image = camera.capture(pose, 0.5);
  ASSERT_EQ(image.width_px, spec.width_px);
  ASSERT_EQ(image.height_px, spec.height_px);
  ASSERT_EQ(image.rgb.size(), std::size_t(spec.width_px * spec.height_px * 3));
  EXPECT_EQ(image.stamp_s, 0.5);

  // A cylinder's convex hull is that of its two rims, so its image is the hull
  // of the projected rims.
  const auto& a = scenario.cylinders[0];
  std::vector<P2> rims;
  for (int k = 0; k < 720; ++k) {
    const double t = k * test::kDeg / 2;
    for (double z : {0.0, a.height_m}) {
      const auto px =
          render::project(camera_model(spec), camera_pose(spec, pose),
                          a.x_m + a.radius_m * std::cos(t), a.y_m + a.radius_m * std::sin(t), z);
      ASSERT_TRUE(px.has_value());
      rims.push_back({px->u, px->v});
    }
  }
  const std::vector<P2> hull = convex_hull(rims);
  int expected = 0, found = 0, stray = 0;
  for (int v = 0; v < image.height_px; ++v) {
    for (int u = 0; u < image.width_px; ++u) {
      const P2 centre{u + 0.5, v + 0.5};
      const double d = hull_distance(hull, centre);
      if (d < 0) ++expected;
      if (pink(&image.rgb[std::size_t((v * image.width_px + u) * 3)])) {
        ++found;
        if (d > 1.5) ++stray;
      }
    }
  }
  ASSERT_GT(expected, 2000);  // about 70 x 90 px
  EXPECT_NEAR(found, expected, 0.10 * expected);
  EXPECT_LE(stray, found / 100);
}

TEST(Camera, PoseFollowsTheMount) {
  const config::CameraSpec spec;
  const render::CameraPose p = camera_pose(spec, {1.0, 2.0, 90});
  EXPECT_NEAR(p.x_m, 1.0, 1e-12);
  EXPECT_NEAR(p.y_m, 2.0 + spec.mount_x_m, 1e-12);
  EXPECT_EQ(p.z_m, spec.mount_z_m);
  EXPECT_NEAR(p.yaw_rad, 90 * test::kDeg, 1e-12);
  EXPECT_NEAR(p.pitch_rad, spec.tilt_deg * test::kDeg, 1e-12);
}

// A pen's walls close its rectangle, so the scene says so (and the renderer
// may leave out the floor beyond them); walls given one by one do not.
TEST(Camera, APenMakesAnEnclosureOfItsInnerFaces) {
  config::ScenarioSpec scenario;
  scenario.pen = config::PenSpec{4.0, 2.5, 0.4, 0.03, {}};
  scenario.cylinders = {{"A", 0.9, 2.1, 0.10, 0.25, {1.0, 0.41, 0.71}, true}};
  config::after_reading(scenario);
  const render::Scene scene = scene_from_scenario(scenario);
  ASSERT_TRUE(scene.enclosure.has_value());
  EXPECT_EQ(scene.enclosure->min_x_m, 0.0);
  EXPECT_EQ(scene.enclosure->min_y_m, 0.0);
  EXPECT_EQ(scene.enclosure->max_x_m, 4.0);
  EXPECT_EQ(scene.enclosure->max_y_m, 2.5);
  EXPECT_EQ(scene.enclosure->height_m, 0.4);
  EXPECT_EQ(scene.enclosure->thickness_m, 0.03);
  // The first four boxes are the pen's walls: 0.03 m thick, 0.4 m tall, inner faces on the bounds.
  ASSERT_GE(scene.boxes.size(), 4u);
  EXPECT_NEAR(scene.boxes[0].cy_m + scene.boxes[0].size_y_m / 2, 0.0, 1e-12);  // south
  EXPECT_NEAR(scene.boxes[1].cy_m - scene.boxes[1].size_y_m / 2, 2.5, 1e-12);  // north
  for (int i = 0; i < 4; ++i) EXPECT_EQ(scene.boxes[std::size_t(i)].size_z_m, 0.4);
  // Same frames with and without it.
  render::Scene open = scene;
  open.enclosure.reset();
  SimCamera fast(scene, {}), plain(open, {});
  for (const config::Pose2& pose :
       {config::Pose2{2.0, 1.2, 30}, config::Pose2{0.3, 0.3, 225}, config::Pose2{3.6, 2.2, 100}}) {
    EXPECT_EQ(fast.capture(pose, 0.0).rgb, plain.capture(pose, 0.0).rgb);
  }
  EXPECT_FALSE(scene_from_scenario(test::oates_pen()).enclosure.has_value());
}

}  // namespace
}  // namespace dcabot::sim
