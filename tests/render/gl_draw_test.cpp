// gl_draw: the split drawing (objects, then the floor with GL_LEQUAL, without
// the cells a pen hides when the camera is inside) gives the bytes of the plain
// drawing, every triangle in mesh order with GL_LESS, on random poses in and
// around two pens.
#include "gl_draw.hpp"

#include <gtest/gtest.h>

#include <cstdint>
#include <random>
#include <vector>

#include "dcabot/render/renderer.hpp"
#include "mesh.hpp"
#include "pink.hpp"

namespace dcabot::render::detail {
namespace {

// A pen as sim builds it: walls whose inner faces bound [0, w] x [0, d],
// reaching past the corners, the floor 2 m beyond them, and the enclosure.
Scene pen(double w, double d, double t, double h) {
  Scene scene;
  scene.floor_min_x_m = scene.floor_min_y_m = -2.0;
  scene.floor_max_x_m = w + 2.0;
  scene.floor_max_y_m = d + 2.0;
  const Colour wall{0.8f, 0.78f, 0.75f};
  scene.boxes = {{w / 2, -t / 2, h / 2, w + 2 * t, t, h, 0.0, wall},
                 {w / 2, d + t / 2, h / 2, w + 2 * t, t, h, 0.0, wall},
                 {-t / 2, d / 2, h / 2, d + 2 * t, t, h, 1.5707963267948966, wall},
                 {w + t / 2, d / 2, h / 2, d + 2 * t, t, h, 1.5707963267948966, wall}};
  scene.cylinders = {{0.9, 2.1, 0.10, 0.25, test::kPink}, {w - 0.1, 0.9, 0.10, 0.60, test::kPink}};
  scene.boxes.push_back({1.2, d - 0.15, 0.1, 0.4, 0.3, 0.2, 0.3, test::kPink});  // against a wall
  scene.light = {w / 2, d / 2, 3.0, 0.4f, 0.6f};
  scene.enclosure = Enclosure{0.0, 0.0, w, d, h, t};
  return scene;
}

std::vector<std::uint8_t> plain(const Scene& scene, const CameraModel& model,
                                const CameraPose& pose) {
  static auto context = make_osmesa_context(model.width_px, model.height_px);
  context->make_current();
  set_fixed_state(scene);
  begin_frame(scene, model, pose);
  draw_in_order(index_mesh(build_mesh(scene)));
  std::vector<std::uint8_t> rgb(std::size_t(model.width_px) * std::size_t(model.height_px) * 3);
  context->read_rgb(rgb);
  return rgb;
}

// Poses anywhere in [lo, hi] at camera heights 0.02..0.6 m, looking anywhere.
void expect_same_bytes(const Scene& scene, double lo_x, double hi_x, double lo_y, double hi_y,
                       int poses, int expect_inside_at_least) {
  const CameraModel model{};
  Renderer renderer(scene, model);
  const int all = static_cast<int>(index_mesh(build_mesh(scene)).index.size() / 3);
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> x(lo_x, hi_x), y(lo_y, hi_y), z(0.02, 0.6);
  std::uniform_real_distribution<double> yaw(-3.2, 3.2), pitch(-0.8, 0.4);
  int inside = 0;
  for (int i = 0; i < poses; ++i) {
    const CameraPose pose{x(rng), y(rng), z(rng), yaw(rng), pitch(rng)};
    const Image image = renderer.render(pose);
    if (renderer.triangles_drawn() < all) ++inside;
    ASSERT_EQ(image.rgb, plain(scene, model, pose))
        << i << ": " << pose.x_m << ' ' << pose.y_m << ' ' << pose.z_m;
  }
  EXPECT_GE(inside, expect_inside_at_least);  // the short cut was really taken
}

TEST(GlDraw, SplitDrawingGivesThePlainBytesInTheShippedPen) {
  expect_same_bytes(pen(3.0, 3.0, 0.05, 0.5), 0.0, 3.0, 0.0, 3.0, 300, 150);
}

TEST(GlDraw, SplitDrawingGivesThePlainBytesCloseToTheWalls) {
  expect_same_bytes(pen(3.0, 3.0, 0.05, 0.5), -0.1, 0.25, -0.1, 3.1, 200, 50);
}

TEST(GlDraw, SplitDrawingGivesThePlainBytesInALongThinWalledPen) {
  expect_same_bytes(pen(7.0, 2.5, 0.02, 0.4), 0.0, 7.0, 0.0, 2.5, 200, 60);
}

TEST(GlDraw, SplitDrawingGivesThePlainBytesOutsideThePen) {
  // From outside or above, every floor cell is drawn.
  const Scene scene = pen(3.0, 3.0, 0.05, 0.5);
  expect_same_bytes(scene, -1.9, -0.2, -1.9, 4.9, 60, 0);
}

TEST(GlDraw, SplitMeshKeepsTheCellsNextToThePen) {
  // 3 m pen with 2 m of floor around it: 14 x 14 cells of 0.5 m; the cells
  // from -0.5 to 3.5 m are kept (8 x 8), the two rings beyond are not.
  const Scene scene = pen(3.0, 3.0, 0.05, 0.5);
  const IndexedMesh mesh = index_mesh(build_mesh(scene));
  const DrawLists lists = split_mesh(mesh, scene);
  EXPECT_EQ(lists.floor.size(), 14u * 14u * 6u);
  EXPECT_EQ(lists.floor_seen.size(), 8u * 8u * 6u);
  EXPECT_EQ(lists.floor.size() + lists.objects.size(), mesh.index.size());
  Scene open = scene;
  open.enclosure.reset();
  EXPECT_TRUE(split_mesh(mesh, open).floor_seen.empty());
}

}  // namespace
}  // namespace dcabot::render::detail
