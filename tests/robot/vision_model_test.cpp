// The colour table and the bounding box give exactly what the direct
// pipeline gives (tests/robot/vision_reference.hpp), on every colour and on
// random frames full of pink blobs, specks and bridges.
#include "dcabot/robot/vision_model.hpp"

#include <cstdint>
#include <memory>
#include <vector>

#include <gtest/gtest.h>
#include <opencv2/imgproc.hpp>

#include "dcabot/common/rng.hpp"
#include "dcabot/robot/vision.hpp"
#include "vision_fixture.hpp"
#include "vision_reference.hpp"

namespace dcabot::robot {
namespace {

using test::pink_training_bgr;

int random_int(Rng& rng, int lo, int hi) {  // [lo, hi]
  return lo + static_cast<int>(rng.below(static_cast<std::uint64_t>(hi - lo + 1)));
}

std::uint8_t random_byte(Rng& rng) { return static_cast<std::uint8_t>(rng.below(256)); }

/// A frame of noise with pink discs, rectangles and specks (some on the
/// borders, some one pixel wide), in shades around the training pink.
CameraImage random_frame(Rng& rng, int width_px, int height_px) {
  cv::Mat image(height_px, width_px, CV_8UC3);
  for (int y = 0; y < height_px; ++y)
    for (int x = 0; x < width_px; ++x)
      image.at<cv::Vec3b>(y, x) = {random_byte(rng), random_byte(rng), random_byte(rng)};
  const auto pink = [&rng] {
    const double shade = rng.uniform(0.3, 1.0);
    return cv::Scalar(255 * shade, 105 * shade + rng.uniform(-25, 25), 180 * shade);
  };
  const int shapes = random_int(rng, 0, 12);
  for (int i = 0; i < shapes; ++i) {
    const cv::Point centre(random_int(rng, -5, width_px + 5), random_int(rng, -5, height_px + 5));
    switch (random_int(rng, 0, 3)) {
      case 0:
        cv::circle(image, centre, random_int(rng, 1, 40), pink(), cv::FILLED);
        break;
      case 1:
        cv::rectangle(image, centre,
                      centre + cv::Point(random_int(rng, 1, 60), random_int(rng, 1, 3)), pink(),
                      cv::FILLED);
        break;
      case 2:
        cv::line(image, centre,
                 centre + cv::Point(random_int(rng, -80, 80), random_int(rng, -80, 80)), pink(),
                 random_int(rng, 1, 4));
        break;
      default:
        image.at<cv::Vec3b>(std::clamp(centre.y, 0, height_px - 1),
                            std::clamp(centre.x, 0, width_px - 1)) = {255, 105, 180};
    }
  }
  CameraImage out{0.0, width_px, height_px, {}};
  out.rgb.assign(image.data, image.data + image.total() * 3);
  return out;
}

TEST(VisionModel, TableAnswersThePipelineForEveryColour) {
  const VisionModel model(config::VisionSpec{}, pink_training_bgr());
  // All 2^24 colours in one image, in an order unlike the table's layout.
  cv::Mat all(4096, 4096, CV_8UC3);
  for (int i = 0; i < (1 << 24); ++i) {
    const auto r = std::uint8_t(i & 255), g = std::uint8_t((i >> 16) & 255),
               b = std::uint8_t(i >> 8);
    all.at<cv::Vec3b>(i >> 12, i & 4095) = {r, g, b};
  }
  const cv::Mat expected = model.threshold_mask(all);
  int mismatches = 0, matches = 0;
  for (int i = 0; i < (1 << 24); ++i) {
    const cv::Vec3b c = all.at<cv::Vec3b>(i >> 12, i & 4095);
    const bool want = expected.at<std::uint8_t>(i >> 12, i & 4095) != 0;
    matches += want ? 1 : 0;
    mismatches += model.matches(c[0], c[1], c[2]) != want ? 1 : 0;
  }
  EXPECT_EQ(mismatches, 0);
  EXPECT_GT(matches, 1000);           // the training pink and its shades match...
  EXPECT_LT(matches, (1 << 24) / 4);  // ...and most colours do not
}

// classify_row skips along runs of one colour; rows of runs of every length
// (1..12, so a run ends at every offset of its five-pixel steps), matching and
// not, must give matches() pixel by pixel.
TEST(VisionModel, ClassifyRowEqualsMatchesOnRunsOfEveryLength) {
  const VisionModel model(config::VisionSpec{}, pink_training_bgr());
  Rng rng(5);
  for (int trial = 0; trial < 2000; ++trial) {
    const int width = random_int(rng, 1, 200);
    std::vector<std::uint8_t> rgb;
    while (static_cast<int>(rgb.size()) < 3 * width) {
      const bool pink = rng.uniform01() < 0.4;
      const double shade = rng.uniform(0.3, 1.0);
      const std::uint8_t c[3] = {pink ? std::uint8_t(255 * shade) : random_byte(rng),
                                 pink ? std::uint8_t(105 * shade) : random_byte(rng),
                                 pink ? std::uint8_t(180 * shade) : random_byte(rng)};
      for (int n = random_int(rng, 1, 12); n > 0; --n) rgb.insert(rgb.end(), c, c + 3);
    }
    rgb.resize(std::size_t(3 * width));
    std::vector<std::uint8_t> mask(std::size_t(width), 7);
    const int matched = model.classify_row(rgb.data(), mask.data(), width);
    int expected = 0;
    for (int x = 0; x < width; ++x) {
      const std::uint8_t* p = &rgb[std::size_t(3 * x)];
      const bool want = model.matches(p[0], p[1], p[2]);
      expected += want ? 1 : 0;
      ASSERT_EQ(mask[std::size_t(x)], want ? 255 : 0) << "trial " << trial << " x " << x;
    }
    ASSERT_EQ(matched, expected) << "trial " << trial;
  }
}

TEST(VisionModel, MaskAndAreaEqualTheDirectPipelineOnRandomFrames) {
  const auto model = std::make_shared<const VisionModel>(config::VisionSpec{}, pink_training_bgr());
  Vision vision(model);
  Rng rng(2007);
  int with_area = 0;
  for (int frame = 0; frame < 300; ++frame) {
    // Odd sizes too: rows whose length is no multiple of any vector width.
    const bool odd = frame % 3 == 0;
    const CameraImage image = random_frame(rng, odd ? 97 : 320, odd ? 61 : 240);
    const cv::Mat expected = test::reference_mask(*model, image);
    const cv::Mat& got = vision.mask(image);
    ASSERT_EQ(cv::countNonZero(got != expected), 0) << "frame " << frame;
    const double area = vision.analyse(image).area_px;
    ASSERT_EQ(area, test::reference_area_px(*model, image)) << "frame " << frame;
    with_area += area > 0 ? 1 : 0;
  }
  EXPECT_GT(with_area, 50);  // the frames did exercise the opening and the labelling
}

TEST(VisionModel, OneModelSharedByManyVisions) {
  const auto model = std::make_shared<const VisionModel>(config::VisionSpec{}, pink_training_bgr());
  Vision a(model), b(model);
  const CameraImage disc = test::disc_image({{160, 120, 20}});
  const CameraImage none = test::disc_image({});
  EXPECT_GT(a.analyse(disc).area_px, 0);
  EXPECT_EQ(b.analyse(none).area_px, 0);
  EXPECT_EQ(a.analyse(disc).area_px, b.analyse(disc).area_px);
  EXPECT_EQ(&a.model(), &b.model());
}

// A copy (how a sweep's compiled model seeds each run) shares the model and
// has buffers of its own: one copy's mask is not overwritten by another's.
TEST(VisionModel, CopiesShareTheModelNotTheBuffers) {
  const Vision original(config::VisionSpec{}, pink_training_bgr());
  Vision a = original;
  Vision b(original);
  EXPECT_EQ(&a.model(), &original.model());
  EXPECT_EQ(&b.model(), &original.model());
  const cv::Mat& disc_mask = a.mask(test::disc_image({{160, 120, 20}}));
  const int disc_pixels = cv::countNonZero(disc_mask);
  EXPECT_GT(disc_pixels, 1000);
  EXPECT_EQ(cv::countNonZero(b.mask(test::disc_image({}))), 0);
  EXPECT_EQ(cv::countNonZero(disc_mask), disc_pixels);  // a's buffer kept its mask
  b = a;
  EXPECT_EQ(&b.model(), &original.model());
}

}  // namespace
}  // namespace dcabot::robot
