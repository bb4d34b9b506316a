// Renderer: image format, lighting against hand-computed shading, determinism
// (same pose, same bytes; across renderers and threads) and input checks.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <stdexcept>
#include <thread>
#include <vector>

#include "dcabot/render/renderer.hpp"
#include "pink.hpp"

namespace dcabot::render {
namespace {

Scene pen_scene() {
  Scene scene;
  scene.floor_min_x_m = -0.05;
  scene.floor_min_y_m = -0.05;
  scene.floor_max_x_m = 3.05;
  scene.floor_max_y_m = 3.05;
  const Colour wall{0.8f, 0.8f, 0.78f};
  scene.boxes = {{1.5, -0.025, 0.25, 3.1, 0.05, 0.5, 0.0, wall},
                 {1.5, 3.025, 0.25, 3.1, 0.05, 0.5, 0.0, wall},
                 {-0.025, 1.5, 0.25, 0.05, 3.1, 0.5, 0.0, wall},
                 {3.025, 1.5, 0.25, 0.05, 3.1, 0.5, 0.0, wall}};
  scene.cylinders = {{0.9, 2.1, 0.10, 0.25, test::kPink}, {2.1, 0.9, 0.10, 0.60, test::kPink}};
  scene.light = {1.5, 1.5, 3.0, 0.35f, 0.65f};
  return scene;
}

const CameraPose kStart{1.5, 0.4, 0.3, 1.2, -0.1};

std::array<int, 3> pixel(const Image& image, int col, int row) {
  const std::size_t i = 3 * (static_cast<std::size_t>(row) * image.width_px + col);
  return {image.rgb[i], image.rgb[i + 1], image.rgb[i + 2]};
}

TEST(RenderImage, SizeAndFormatFollowTheCameraModel) {
  const CameraModel model{160, 90, 60.0, 0.05, 20.0};
  Renderer renderer(pen_scene(), model);
  const Image image = renderer.render(kStart);
  EXPECT_EQ(image.width_px, 160);
  EXPECT_EQ(image.height_px, 90);
  EXPECT_EQ(image.rgb.size(), 160u * 90u * 3u);
  EXPECT_EQ(renderer.model().width_px, 160);
}

TEST(RenderImage, TopRowFirst) {
  // Level camera, nothing but an endless floor: sky above the horizon, floor below.
  Scene scene;
  scene.floor_min_x_m = -50;
  scene.floor_min_y_m = -50;
  scene.floor_max_x_m = 50;
  scene.floor_max_y_m = 50;
  Renderer renderer(scene, CameraModel{});
  const Image image = renderer.render({0.0, 0.0, 0.3, 0.0, 0.0});
  const Colour& sky = scene.background_colour;
  const auto top = pixel(image, 160, 0);
  EXPECT_NEAR(top[0], sky.r * 255, 1.0);
  EXPECT_NEAR(top[1], sky.g * 255, 1.0);
  EXPECT_NEAR(top[2], sky.b * 255, 1.0);
  const auto bottom = pixel(image, 160, 239);
  EXPECT_EQ(bottom[0], bottom[1]);  // the grey floor
  EXPECT_EQ(bottom[1], bottom[2]);
  EXPECT_LT(bottom[0], 0.35 * 255 + 1);
}

// Into the caller's buffer: the same bytes; every column of an odd-width
// image is read back (the RGBA -> RGB copy treats the last pixel apart).
TEST(RenderImage, IntoTheCallersBufferEveryColumn) {
  Scene scene;
  scene.floor_min_x_m = -50;
  scene.floor_min_y_m = -50;
  scene.floor_max_x_m = 50;
  scene.floor_max_y_m = 50;
  scene.boxes.push_back({3.0, 0.0, 0.5, 0.2, 8.0, 1.0, 0.0, test::kPink});  // a wall across
  const CameraModel model{161, 91, 60.0, 0.05, 20.0};
  Renderer renderer(scene, model);
  const CameraPose level{0.0, 0.0, 0.3, 0.0, 0.0};
  std::vector<std::uint8_t> buffer(161 * 91 * 3, 7);
  renderer.render(level, buffer);
  const Image image = renderer.render(level);
  EXPECT_EQ(buffer, image.rgb);
  const Colour& sky = scene.background_colour;
  for (int col = 0; col < 161; ++col) {
    const auto top = pixel(image, col, 0);  // sky above the wall, in every column
    EXPECT_NEAR(top[0], sky.r * 255, 1.0) << col;
    EXPECT_NEAR(top[2], sky.b * 255, 1.0) << col;
    const auto middle = pixel(image, col, 45);  // the pink wall at the horizon
    EXPECT_GT(middle[0], middle[1]) << col;
    const auto bottom = pixel(image, col, 90);  // the grey floor
    EXPECT_EQ(bottom[0], bottom[2]) << col;
  }
  std::vector<std::uint8_t> wrong(10);
  EXPECT_THROW(renderer.render(level, wrong), std::invalid_argument);
}

// Shading = colour x (ambient + diffuse x max(0, n.l)): a box top right under
// the light gets the full colour, a side facing away gets the ambient part.
TEST(RenderImage, LightingMatchesAmbientPlusDiffuse) {
  Scene scene;
  scene.light = {0.0, 0.0, 3.0, 0.35f, 0.65f};
  scene.boxes.push_back({0.0, 0.0, 0.25, 0.1, 0.1, 0.5, 0.0, test::kPink});
  Renderer renderer(scene, CameraModel{});
  // Straight down from 1 m above the top face (pitch -90 deg; yaw 0 puts +x at the top).
  const Image top = renderer.render({0.0, 0.0, 1.5, 0.0, -1.5707963267948966});
  const auto lit = pixel(top, 160, 120);
  EXPECT_NEAR(lit[0], 255, 2);
  EXPECT_NEAR(lit[1], 0.41 * 255, 2);
  EXPECT_NEAR(lit[2], 0.71 * 255, 2);
  // The +x side from 1 m in front: n = +x, the light is above the box, n.l < 0 at every vertex.
  const Image side = renderer.render({1.05, 0.0, 0.25, 3.141592653589793, 0.0});
  const auto dark = pixel(side, 160, 120);
  EXPECT_NEAR(dark[0], 0.35 * 255, 2);
  EXPECT_NEAR(dark[1], 0.35 * 0.41 * 255, 2);
  EXPECT_NEAR(dark[2], 0.35 * 0.71 * 255, 2);
  // Both still read as pink.
  EXPECT_TRUE(test::is_pink(test::to_hsv(top).at<cv::Vec3b>(120, 160)));
  EXPECT_TRUE(test::is_pink(test::to_hsv(side).at<cv::Vec3b>(120, 160)));
}

TEST(RenderImage, WallsAndFloorAreNotPink) {
  Scene scene = pen_scene();
  scene.cylinders.clear();
  Renderer renderer(scene, CameraModel{});
  for (double yaw = 0; yaw < 6.28; yaw += 0.5) {
    EXPECT_TRUE(test::pink_pixels(renderer.render({1.5, 1.5, 0.3, yaw, -0.1})).empty()) << yaw;
  }
}

TEST(RenderDeterminism, SamePoseSameBytes) {
  Renderer renderer(pen_scene(), CameraModel{});
  const Image first = renderer.render(kStart);
  renderer.render({2.0, 2.0, 0.3, 4.0, 0.0});  // something else in between
  EXPECT_EQ(renderer.render(kStart).rgb, first.rgb);
  Renderer other(pen_scene(), CameraModel{});
  EXPECT_EQ(other.render(kStart).rgb, first.rgb);
}

TEST(RenderDeterminism, InterleavedRenderersInOneThread) {
  Scene empty;
  Renderer a(pen_scene(), CameraModel{});
  Renderer b(empty, CameraModel{});
  const Image a_alone = a.render(kStart);
  const Image b_alone = b.render(kStart);
  EXPECT_NE(a_alone.rgb, b_alone.rgb);
  EXPECT_EQ(a.render(kStart).rgb, a_alone.rgb);  // b's context was current before
  EXPECT_EQ(b.render(kStart).rgb, b_alone.rgb);
}

TEST(RenderDeterminism, ParallelRenderersInTwoThreads) {
  std::vector<CameraPose> poses;
  for (int i = 0; i < 12; ++i) poses.push_back({1.5, 0.4 + 0.1 * i, 0.3, 0.5 * i, -0.1});
  std::vector<Image> reference;
  {
    Renderer renderer(pen_scene(), CameraModel{});
    for (const auto& pose : poses) reference.push_back(renderer.render(pose));
  }
  std::vector<std::vector<Image>> results(2);
  std::vector<std::thread> threads;
  for (int t = 0; t < 2; ++t) {
    threads.emplace_back([&, t] {
      Renderer renderer(pen_scene(), CameraModel{});
      for (const auto& pose : poses) results[t].push_back(renderer.render(pose));
    });
  }
  for (auto& thread : threads) thread.join();
  for (const auto& result : results) {
    ASSERT_EQ(result.size(), reference.size());
    for (std::size_t i = 0; i < result.size(); ++i) EXPECT_EQ(result[i].rgb, reference[i].rgb) << i;
  }
}

TEST(RenderInput, RejectsBadModelsAndMismatchedContexts) {
  EXPECT_THROW(Renderer(Scene{}, CameraModel{0, 240, 48.0, 0.05, 20.0}), std::invalid_argument);
  EXPECT_THROW(Renderer(Scene{}, CameraModel{320, 240, 180.0, 0.05, 20.0}), std::invalid_argument);
  EXPECT_THROW(Renderer(Scene{}, CameraModel{320, 240, 48.0, 1.0, 0.5}), std::invalid_argument);
  EXPECT_THROW(Renderer(Scene{}, CameraModel{}, make_osmesa_context(64, 48)),
               std::invalid_argument);
  EXPECT_THROW(make_osmesa_context(-1, 10), std::invalid_argument);
}

}  // namespace
}  // namespace dcabot::render
