// Vision on frames rendered by the simulated camera: the largest pink region
// is cylinder A's silhouette projected through the camera model.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <opencv2/imgproc.hpp>

#include "../robot/vision_reference.hpp"
#include "dcabot/common/rng.hpp"
#include "dcabot/config/load.hpp"
#include "dcabot/render/renderer.hpp"
#include "dcabot/robot/vision.hpp"
#include "dcabot/sim/camera.hpp"

namespace dcabot {
namespace {

const std::filesystem::path kRoot = DCABOT_SOURCE_DIR;

/// Area of the convex hull of the cylinder's top and bottom rims, projected:
/// a convex solid's image is the hull of its projected points.
double projected_area_px(const config::CameraSpec& spec, const config::Pose2& pose,
                         const config::CylinderSpec& c) {
  std::vector<cv::Point2f> points;
  for (int i = 0; i < 720; ++i) {
    const double a = 2 * std::numbers::pi * i / 720;
    for (double z : {0.0, c.height_m}) {
      const auto p =
          render::project(sim::camera_model(spec), sim::camera_pose(spec, pose),
                          c.x_m + c.radius_m * std::cos(a), c.y_m + c.radius_m * std::sin(a), z);
      EXPECT_TRUE(p.has_value()) << "the whole cylinder must be in view";
      if (p) points.emplace_back(static_cast<float>(p->u), static_cast<float>(p->v));
    }
  }
  std::vector<cv::Point2f> hull;
  cv::convexHull(points, hull);
  return cv::contourArea(hull);
}

TEST(VisionOnRenderedFrames, LargestRegionIsTheProjectedCylinder) {
  const config::Config c = config::load_config(kRoot / "experiments.yaml");
  sim::SimCamera camera(c.scenario, c.sensors.camera);
  robot::Vision vision = robot::Vision::from_file(c.robot.vision);
  const config::CylinderSpec& a = c.scenario.cylinders[0];
  for (const config::Pose2 pose :
       {config::Pose2{0.9, 0.9, 90}, config::Pose2{0.3, 1.1, 60}, config::Pose2{1.8, 1.4, 142}}) {
    const auto image = camera.capture(pose, 0.0);
    const double expected_px = projected_area_px(c.sensors.camera, pose, a);
    const auto result = vision.analyse(image);
    EXPECT_NEAR(result.area_px, expected_px, 0.10 * expected_px)
        << "pose " << pose.x_m << "," << pose.y_m << "," << pose.heading_deg;
    EXPECT_GT(result.pamp, 0);
  }
}

TEST(VisionOnRenderedFrames, NoPinkNoPamp) {
  const config::Config c = config::load_config(kRoot / "experiments.yaml");
  sim::SimCamera camera(c.scenario, c.sensors.camera);
  robot::Vision vision = robot::Vision::from_file(c.robot.vision);
  const auto result = vision.analyse(camera.capture({2.5, 2.5, 0}, 0.0));
  EXPECT_EQ(result.area_px, 0);
  EXPECT_EQ(result.pamp, 0);
}

// The colour table and the bounding box give the direct pipeline's mask and
// area on what the camera really renders, at random poses across the pen.
TEST(VisionOnRenderedFrames, FastVisionEqualsTheDirectPipeline) {
  const config::Config c = config::load_config(kRoot / "experiments.yaml");
  sim::SimCamera camera(c.scenario, c.sensors.camera);
  const auto model =
      std::make_shared<const robot::VisionModel>(robot::VisionModel::from_file(c.robot.vision));
  robot::Vision vision(model);
  Rng rng(14);
  int with_area = 0;
  for (int i = 0; i < 400; ++i) {
    const config::Pose2 pose{rng.uniform(0.3, 2.7), rng.uniform(0.3, 2.7), rng.uniform(0, 360)};
    const robot::CameraImage image = camera.capture(pose, 0.0);
    ASSERT_EQ(cv::countNonZero(vision.mask(image) != robot::test::reference_mask(*model, image)), 0)
        << "pose " << pose.x_m << "," << pose.y_m << "," << pose.heading_deg;
    const double area = vision.analyse(image).area_px;
    ASSERT_EQ(area, robot::test::reference_area_px(*model, image));
    with_area += area > 0 ? 1 : 0;
  }
  EXPECT_GT(with_area, 40);  // the cylinders were in view often enough to matter
}

}  // namespace
}  // namespace dcabot
