// PAMP from synthetic images: a pink disc of known radius on a grey floor.
#include "dcabot/robot/vision.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <numbers>

#include <gtest/gtest.h>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "dcabot/common/error.hpp"
#include "dcabot/common/rng.hpp"
#include "vision_fixture.hpp"

namespace dcabot::robot {
namespace {

using test::disc_image;
using test::pink_training_bgr;

constexpr double kPi = std::numbers::pi;

TEST(Vision, DiscAreaWithinTenPercentOfPiRSquared) {
  Vision vision(config::VisionSpec{}, pink_training_bgr());
  for (int radius : {8, 20, 40}) {
    const VisionResult result = vision.analyse(disc_image({{160, 120, radius}}));
    const double expected = kPi * radius * radius;
    EXPECT_NEAR(result.area_px, expected, 0.1 * expected) << "radius " << radius;
  }
}

TEST(Vision, NoPinkNoPamp) {
  Vision vision(config::VisionSpec{}, pink_training_bgr());
  EXPECT_EQ(vision.analyse(disc_image({})).pamp, 0.0);
  // A saturated blue disc is not the training colour.
  EXPECT_EQ(vision.analyse(disc_image({{160, 120, 40}}, {40, 60, 200})).pamp, 0.0);
}

TEST(Vision, LargestRegionNotTheSum) {
  Vision vision(config::VisionSpec{}, pink_training_bgr());
  const VisionResult result = vision.analyse(disc_image({{80, 120, 20}, {230, 120, 30}}));
  EXPECT_NEAR(result.area_px, kPi * 30 * 30, 0.1 * kPi * 30 * 30);
}

TEST(Vision, TinySpecksAreIgnored) {
  Vision vision(config::VisionSpec{}, pink_training_bgr());
  CameraImage image = disc_image({});
  for (int i = 0; i < 3; ++i) {  // one pink pixel: below min_region_px and removed by opening
    auto* px = &image.rgb[static_cast<std::size_t>((50 * 320 + 50 + 20 * i) * 3)];
    px[0] = 255, px[1] = 105, px[2] = 180;
  }
  EXPECT_EQ(vision.analyse(image).area_px, 0.0);
}

TEST(Vision, PampIsScaledAreaClippedAt100) {
  config::VisionSpec spec;
  spec.pamp_scale = 0.01;
  Vision vision(spec, pink_training_bgr());
  const VisionResult mid = vision.analyse(disc_image({{160, 120, 30}}));
  EXPECT_DOUBLE_EQ(mid.pamp, mid.area_px * 0.01);
  EXPECT_NEAR(mid.pamp, kPi * 9.0, 0.1 * kPi * 9.0);
  spec.pamp_scale = 0.05;  // 2827 px * 0.05 = 141 -> 100
  EXPECT_EQ(Vision(spec, pink_training_bgr()).analyse(disc_image({{160, 120, 30}})).pamp, 100.0);
  EXPECT_EQ(pamp_from_area(-5.0, 1.0), 0.0);
  EXPECT_EQ(pamp_from_area(50.0, 1.0), 50.0);
}

TEST(Vision, ReadsTrainingImageFromFile) {
  const auto path = std::filesystem::temp_directory_path() / "dcabot_robot_vision_training.png";
  ASSERT_TRUE(cv::imwrite(path.string(), pink_training_bgr()));
  config::VisionSpec spec;
  spec.training_image = path.string();
  Vision vision = Vision::from_file(spec);
  EXPECT_GT(vision.analyse(disc_image({{160, 120, 20}})).area_px, 0.0);
  std::filesystem::remove(path);
  spec.training_image = "/nonexistent/pink.png";
  EXPECT_THROW(Vision::from_file(spec), InputError);
  EXPECT_THROW(Vision(spec, cv::Mat(10, 10, CV_8UC3, cv::Scalar(128, 128, 128))), InputError);
}

TEST(Vision, ShippedTrainingImageFindsScenarioPink) {
  config::VisionSpec spec;
  spec.training_image = DCABOT_SOURCE_DIR "/scenarios/pink_training.png";
  Vision vision = Vision::from_file(spec);
  // The scenario's pink (1.0, 0.41, 0.71), lit and shaded, and a neutral floor.
  const VisionResult pink = vision.analyse(disc_image({{160, 120, 25}}, {255, 105, 181}));
  EXPECT_NEAR(pink.area_px, kPi * 25 * 25, 0.1 * kPi * 25 * 25);
  EXPECT_EQ(vision.analyse(disc_image({})).area_px, 0.0);
}

// Hand cases: diagonal neighbours join (8-connectivity); a U's arms, apart
// in their first rows, are one region once the bottom joins them.
TEST(Vision, LargestRegionIsEightConnected) {
  cv::Mat diagonal = cv::Mat::zeros(5, 5, CV_8U);
  for (int i = 0; i < 5; ++i) diagonal.at<std::uint8_t>(i, i) = 255;
  EXPECT_EQ(Vision::largest_region_px(diagonal), 5.0);
  cv::Mat u = cv::Mat::zeros(6, 7, CV_8U);
  u(cv::Rect(1, 0, 1, 5)).setTo(255);  // left arm, 5 px
  u(cv::Rect(5, 0, 1, 5)).setTo(255);  // right arm, 5 px
  u(cv::Rect(1, 5, 5, 1)).setTo(255);  // bottom, 5 px
  u.at<std::uint8_t>(0, 3) = 255;      // a lone pixel between the arms
  EXPECT_EQ(Vision::largest_region_px(u), 15.0);
  EXPECT_EQ(Vision::largest_region_px(cv::Mat::zeros(4, 4, CV_8U)), 0.0);
}

// Against OpenCV's labelling on random masks dense enough for many merges.
TEST(Vision, LargestRegionEqualsConnectedComponents) {
  Rng rng(11);
  for (int trial = 0; trial < 200; ++trial) {
    const int rows = 1 + static_cast<int>(rng.below(60)),
              cols = 1 + static_cast<int>(rng.below(90));
    const double density = rng.uniform(0.05, 0.75);
    cv::Mat mask(rows, cols, CV_8U);
    for (int y = 0; y < rows; ++y)
      for (int x = 0; x < cols; ++x)
        mask.at<std::uint8_t>(y, x) = rng.uniform01() < density ? 255 : 0;
    cv::Mat labels, stats, centroids;
    const int count = cv::connectedComponentsWithStats(mask, labels, stats, centroids, 8, CV_32S);
    int expected = 0;
    for (int label = 1; label < count; ++label)
      expected = std::max(expected, stats.at<int>(label, cv::CC_STAT_AREA));
    ASSERT_EQ(Vision::largest_region_px(mask), expected) << "trial " << trial;
  }
}

TEST(Vision, MalformedImageGivesZero) {
  Vision vision(config::VisionSpec{}, pink_training_bgr());
  CameraImage image{0.0, 320, 240, std::vector<std::uint8_t>(10)};
  EXPECT_EQ(vision.analyse(image).area_px, 0.0);
}

}  // namespace
}  // namespace dcabot::robot
