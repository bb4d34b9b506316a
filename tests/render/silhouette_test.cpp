// The pink pixels GL draws against the cylinder's silhouette projected through
// the pinhole model (project()), computed without GL.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <ostream>
#include <string>
#include <vector>

#include "dcabot/render/renderer.hpp"
#include "pink.hpp"

namespace dcabot::render {
namespace {

using test::Point2;

Scene floor_wall_and(const Cylinder& cylinder) {
  Scene scene;
  scene.floor_min_x_m = -3;
  scene.floor_min_y_m = -3;
  scene.floor_max_x_m = 3;
  scene.floor_max_y_m = 3;
  scene.light = {0.5, 0.0, 3.0, 0.35f, 0.65f};
  // A pale wall behind, as the pen's: it must not read as pink.
  scene.boxes.push_back(Box{2.5, 0.0, 0.25, 0.05, 5.0, 0.5, 0.0, {0.8f, 0.8f, 0.78f}});
  scene.cylinders.push_back(cylinder);
  return scene;
}

// A vertical cylinder is convex, so its image is the convex hull of the images
// of its top and bottom rims.
std::vector<Point2> projected_silhouette(const CameraModel& model, const CameraPose& pose,
                                         const Cylinder& cyl) {
  std::vector<Point2> points;
  constexpr int kSamples = 1440;
  for (int i = 0; i < kSamples; ++i) {
    const double a = 2.0 * std::numbers::pi * i / kSamples;
    const double x = cyl.cx_m + cyl.radius_m * std::cos(a);
    const double y = cyl.cy_m + cyl.radius_m * std::sin(a);
    for (double z : {0.0, cyl.height_m}) {
      const auto p = project(model, pose, x, y, z);
      EXPECT_TRUE(p.has_value()) << "test geometry: the whole cylinder must be in view";
      if (p) points.push_back({p->u, p->v});
    }
  }
  return test::convex_hull(points);
}

struct SilhouetteCase {
  const char* name;
  CameraPose pose;
  Cylinder cylinder;
};

void PrintTo(const SilhouetteCase& c, std::ostream* os) { *os << c.name; }

class RenderSilhouette : public ::testing::TestWithParam<SilhouetteCase> {};

TEST_P(RenderSilhouette, PinkPixelsFillTheProjectedCylinder) {
  const SilhouetteCase& c = GetParam();
  const CameraModel model{320, 240, 48.0, 0.05, 20.0};
  Renderer renderer(floor_wall_and(c.cylinder), model);
  const Image image = renderer.render(c.pose);
  const std::vector<Point2> hull = projected_silhouette(model, c.pose, c.cylinder);
  const double area_px = test::polygon_area(hull);
  ASSERT_GT(area_px, 500.0) << "test geometry: the cylinder should be a sizeable blob";

  const auto pink = test::pink_pixels(image);
  int outside = 0;
  for (const auto& px : pink) {
    const Point2 centre{px.col + 0.5, px.row + 0.5};
    if (test::inside_distance(hull, centre) < -1.0) ++outside;  // 1 px for edge rasterisation
  }
  EXPECT_EQ(outside, 0) << "pink pixels outside the projected silhouette";
  const double count = static_cast<double>(pink.size());
  EXPECT_NEAR(count / area_px, 1.0, 0.10) << "pink " << count << " px, silhouette " << area_px;
}

constexpr Colour kPink = test::kPink;

INSTANTIATE_TEST_SUITE_P(
    Poses, RenderSilhouette,
    ::testing::Values(
        // Short cylinder A straight ahead, camera at the robot's height, tilted down.
        SilhouetteCase{"ahead", {0.0, 0.0, 0.3, 0.0, -0.15}, {1.0, 0.05, 0.10, 0.25, kPink}},
        // Tall cylinder B off-axis, camera yawed and level: tests yaw's sign and the frame.
        SilhouetteCase{"yawed", {0.2, -0.4, 0.3, 0.5, 0.0}, {1.2, 0.25, 0.10, 0.60, kPink}},
        // Close up and looking down steeply: the top cap is in view.
        SilhouetteCase{"above", {0.0, 0.0, 0.7, 0.0, -0.6}, {0.75, -0.1, 0.10, 0.25, kPink}}),
    [](const auto& test_info) { return std::string(test_info.param.name); });

TEST(RenderSilhouette, NoPinkWhenTheCylinderIsBehindOrBeside) {
  const CameraModel model{320, 240, 48.0, 0.05, 20.0};
  const Cylinder cylinder{1.0, 0.0, 0.10, 0.60, kPink};
  Renderer renderer(floor_wall_and(cylinder), model);
  // Control: facing it, it is seen.
  EXPECT_GT(test::pink_pixels(renderer.render({0.0, 0.0, 0.3, 0.0, 0.0})).size(), 1000u);
  // Behind: the camera stands past the cylinder looking further along +x.
  EXPECT_TRUE(test::pink_pixels(renderer.render({1.5, 0.0, 0.3, 0.0, 0.0})).empty());
  // Beside: turned 60 deg away (more than hfov / 2 plus the cylinder's half-angle).
  EXPECT_TRUE(test::pink_pixels(renderer.render({0.0, 0.0, 0.3, 1.05, 0.0})).empty());
  EXPECT_TRUE(test::pink_pixels(renderer.render({0.0, 0.0, 0.3, -1.05, 0.0})).empty());
}

}  // namespace
}  // namespace dcabot::render
