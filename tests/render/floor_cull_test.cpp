// floor_cull: which floor cells lie beyond a pen's walls, and when the camera
// counts as inside it, against hand-computed bounds.
#include "floor_cull.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace dcabot::render::detail {
namespace {

// Inner faces bound [0, 3] x [0, 3]; walls 0.05 m thick and 0.5 m tall.
const Enclosure kPen{0.0, 0.0, 3.0, 3.0, 0.5, 0.05};

TEST(FloorCull, CellsWhollyAQuarterMetrePastTheOuterFacesAreBeyond) {
  // Outer faces at -0.05 and 3.05: beyond means max <= -0.3 or min >= 3.3 (either axis).
  EXPECT_TRUE(cell_beyond_walls(kPen, {-1.0, 0.0, -0.5, 0.5}));
  EXPECT_TRUE(cell_beyond_walls(kPen, {-0.8, 1.0, -0.3, 1.5}));
  EXPECT_FALSE(cell_beyond_walls(kPen, {-0.8, 1.0, -0.29, 1.5}));
  EXPECT_FALSE(cell_beyond_walls(kPen, {-0.5, 0.0, 0.0, 0.5}));  // meets the inner face
  EXPECT_TRUE(cell_beyond_walls(kPen, {3.3, 2.0, 3.8, 2.5}));
  EXPECT_FALSE(cell_beyond_walls(kPen, {3.29, 2.0, 3.8, 2.5}));
  EXPECT_TRUE(cell_beyond_walls(kPen, {1.0, 3.5, 1.5, 4.0}));
  EXPECT_TRUE(cell_beyond_walls(kPen, {1.0, -2.0, 1.5, -1.5}));
  EXPECT_FALSE(cell_beyond_walls(kPen, {1.0, 1.0, 1.5, 1.5}));
  EXPECT_TRUE(cell_beyond_walls(kPen, {-2.0, -2.0, -1.5, -1.5}));  // a corner cell
}

TEST(FloorCull, CameraClearsTheNearPlaneAtTheImageCorner) {
  // 320 x 240, hfov 48 deg, near 0.05 m: tan 24 deg = 0.445229, vertically
  // 0.75 of that; clearance 0.05 * sqrt(1 + 0.445229^2 + 0.333922^2) + 0.01 = 0.067222 m.
  const CameraModel model{};
  const double clear_m = 0.05 * std::sqrt(1 + 0.445229 * 0.445229 + 0.333922 * 0.333922) + 0.01;
  ASSERT_NEAR(clear_m, 0.067222, 1e-6);
  EXPECT_TRUE(camera_inside(kPen, model, {1.5, 1.5, 0.32, 0.7, -0.14}));
  EXPECT_TRUE(camera_inside(kPen, model, {clear_m + 1e-4, 1.5, 0.32, 0.0, 0.0}));
  EXPECT_FALSE(camera_inside(kPen, model, {clear_m - 1e-4, 1.5, 0.32, 0.0, 0.0}));
  EXPECT_TRUE(camera_inside(kPen, model, {1.5, 3.0 - clear_m - 1e-4, 0.32, 0.0, 0.0}));
  EXPECT_FALSE(camera_inside(kPen, model, {1.5, 3.0 - clear_m + 1e-4, 0.32, 0.0, 0.0}));
  EXPECT_FALSE(camera_inside(kPen, model, {-0.5, 1.5, 0.32, 0.0, 0.0}));  // outside the pen
  // Heights: above 0.01 m and no higher than 0.05 m below the wall tops.
  EXPECT_TRUE(camera_inside(kPen, model, {1.5, 1.5, 0.45, 0.0, 0.0}));
  EXPECT_FALSE(camera_inside(kPen, model, {1.5, 1.5, 0.46, 0.0, 0.0}));
  EXPECT_FALSE(camera_inside(kPen, model, {1.5, 1.5, 0.005, 0.0, 0.0}));
  // A wider field needs more room: hfov 90 deg, 4:3, near 0.05 m gives
  // 0.05 * sqrt(1 + 1 + 0.5625) + 0.01 = 0.090039 m.
  const CameraModel wide{320, 240, 90.0, 0.05, 20.0};
  EXPECT_TRUE(camera_inside(kPen, wide, {0.0901, 1.5, 0.3, 0.0, 0.0}));
  EXPECT_FALSE(camera_inside(kPen, wide, {0.0899, 1.5, 0.3, 0.0, 0.0}));
}

}  // namespace
}  // namespace dcabot::render::detail
