// project() against hand-computed pinhole projections.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "dcabot/render/renderer.hpp"

namespace dcabot::render {
namespace {

constexpr double kPi = std::numbers::pi;

TEST(RenderProject, PointStraightAheadLandsOnTheImageCentre) {
  const CameraModel model{320, 240, 48.0, 0.05, 20.0};
  const CameraPose pose{1.0, 2.0, 0.3, 0.0, 0.0};
  const auto p = project(model, pose, 3.0, 2.0, 0.3);
  ASSERT_TRUE(p.has_value());
  EXPECT_NEAR(p->u, 160.0, 1e-9);
  EXPECT_NEAR(p->v, 120.0, 1e-9);
}

TEST(RenderProject, YawAndPitchTurnTheOpticalAxis) {
  const CameraModel model{320, 240, 48.0, 0.05, 20.0};
  // Yaw 90 deg looks along +y; pitch -30 deg looks down at a point 1 m ahead, tan(30) m below.
  const CameraPose pose{0.0, 0.0, 1.0, kPi / 2, -kPi / 6};
  const auto p = project(model, pose, 0.0, 1.0, 1.0 - std::tan(kPi / 6));
  ASSERT_TRUE(p.has_value());
  EXPECT_NEAR(p->u, 160.0, 1e-9);
  EXPECT_NEAR(p->v, 120.0, 1e-9);
}

TEST(RenderProject, PointAtHalfTheFieldOfViewLandsOnTheEdge) {
  const CameraModel model{320, 240, 48.0, 0.05, 20.0};
  const CameraPose pose{0.0, 0.0, 0.3, 0.0, 0.0};
  const double half_rad = 24.0 * kPi / 180.0;
  // Looking along +x, +y is to the left: column 0; -y is to the right: column 320.
  const auto left = project(model, pose, 2.0 * std::cos(half_rad), 2.0 * std::sin(half_rad), 0.3);
  const auto right = project(model, pose, 2.0 * std::cos(half_rad), -2.0 * std::sin(half_rad), 0.3);
  ASSERT_TRUE(left.has_value());
  ASSERT_TRUE(right.has_value());
  EXPECT_NEAR(left->u, 0.0, 1e-9);
  EXPECT_NEAR(right->u, 320.0, 1e-9);
  EXPECT_NEAR(left->v, 120.0, 1e-9);
}

TEST(RenderProject, HandComputedOffAxisPoint) {
  // f = 160 / tan(24 deg) = 359.3659 px. Point 2 m ahead, 0.1 m right, 0.2 m up:
  // u = 160 + f * 0.1 / 2, v = 120 - f * 0.2 / 2.
  const CameraModel model{320, 240, 48.0, 0.05, 20.0};
  const CameraPose pose{0.0, 0.0, 0.3, 0.0, 0.0};
  const double f = 160.0 / std::tan(24.0 * kPi / 180.0);
  EXPECT_NEAR(f, 359.3659, 1e-3);
  const auto p = project(model, pose, 2.0, -0.1, 0.5);
  ASSERT_TRUE(p.has_value());
  EXPECT_NEAR(p->u, 160.0 + f * 0.05, 1e-9);
  EXPECT_NEAR(p->v, 120.0 - f * 0.1, 1e-9);
}

TEST(RenderProject, VerticalFieldFollowsFromTheAspectRatio) {
  // Square pixels: a point at the top edge is at atan((h/2)/f) above the axis.
  const CameraModel model{320, 240, 48.0, 0.05, 20.0};
  const CameraPose pose{0.0, 0.0, 0.0, 0.0, 0.0};
  const double f = 160.0 / std::tan(24.0 * kPi / 180.0);
  const auto top = project(model, pose, 1.0, 0.0, 120.0 / f);
  ASSERT_TRUE(top.has_value());
  EXPECT_NEAR(top->v, 0.0, 1e-9);
}

TEST(RenderProject, BehindOrOutsideGivesNothing) {
  const CameraModel model{320, 240, 48.0, 0.05, 20.0};
  const CameraPose pose{0.0, 0.0, 0.3, 0.0, 0.0};
  EXPECT_FALSE(project(model, pose, -1.0, 0.0, 0.3).has_value());  // behind
  EXPECT_FALSE(project(model, pose, 0.0, 1.0, 0.3).has_value());   // 90 deg to the side
  EXPECT_FALSE(project(model, pose, 1.0, 0.5, 0.3).has_value());   // 26.6 deg > 24 deg left
  EXPECT_TRUE(project(model, pose, 1.0, 0.4, 0.3).has_value());    // 21.8 deg: inside
}

}  // namespace
}  // namespace dcabot::render
