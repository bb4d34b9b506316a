// The pictures and files of `dcabot sense` (draw/snapshot_png.hpp).
#include <gtest/gtest.h>

#include <opencv2/imgcodecs.hpp>

#include <filesystem>

#include "dcabot/config/load.hpp"
#include "dcabot/draw/snapshot_png.hpp"

namespace dcabot::draw {
namespace {

config::Config shipped() {
  config::Config c;
  c.scenario = config::load_scenario(std::string(DCABOT_SOURCE_DIR) + "/scenarios/oates2007.yaml");
  c.sensors.noise = false;
  return c;
}

TEST(SnapshotPng, PicturesHaveTheirSizes) {
  const config::Config c = shipped();
  const sim::Snapshot snap = sim::take_snapshot(c, {1.5, 0.4, 90}, 1, true);
  const cv::Mat camera = cv::imdecode(camera_png(snap.camera), cv::IMREAD_COLOR);
  EXPECT_EQ(camera.cols, 320);
  EXPECT_EQ(camera.rows, 240);
  const cv::Mat map = cv::imdecode(map_png(c, snap), cv::IMREAD_COLOR);
  EXPECT_EQ(map.rows, 800);  // the pen's long side sets the size; the legend is beside it
  EXPECT_GT(map.cols, 800);
}

// The camera PNG is lossless: decoded (BGR) it holds the frame's RGB bytes.
TEST(SnapshotPng, CameraPngHoldsTheFramesPixels) {
  robot::CameraImage image;
  image.width_px = 3;
  image.height_px = 2;
  image.rgb = {255, 0, 0, 0, 255, 0, 0, 0, 255, 10, 20, 30, 200, 100, 50, 1, 2, 3};
  const cv::Mat bgr = cv::imdecode(camera_png(image), cv::IMREAD_COLOR);
  ASSERT_EQ(bgr.cols, 3);
  ASSERT_EQ(bgr.rows, 2);
  for (int y = 0; y < 2; ++y)
    for (int x = 0; x < 3; ++x) {
      const cv::Vec3b px = bgr.at<cv::Vec3b>(y, x);
      const std::size_t at = (std::size_t(y) * 3 + std::size_t(x)) * 3;
      EXPECT_EQ(px[2], image.rgb[at]) << x << "," << y;
      EXPECT_EQ(px[1], image.rgb[at + 1]) << x << "," << y;
      EXPECT_EQ(px[0], image.rgb[at + 2]) << x << "," << y;
    }
}

TEST(SnapshotPng, WritesTheFourFiles) {
  const config::Config c = shipped();
  const sim::Snapshot snap = sim::take_snapshot(c, {1.5, 0.4, 90}, 1, true);
  const std::filesystem::path dir =
      std::filesystem::path(::testing::TempDir()) / "dcabot_draw_snapshot";
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  write_snapshot(dir, c, snap);
  for (const char* name : {"laser.csv", "sonar.csv", "camera.png", "map.png"})
    EXPECT_GT(std::filesystem::file_size(dir / name), 0U) << name;
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace dcabot::draw
