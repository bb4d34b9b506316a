#include "dcabot/robot/vision_model.hpp"

#include <cstring>
#include <memory>

#include <opencv2/imgproc.hpp>

#include "dcabot/common/error.hpp"
#include "dcabot/media/media.hpp"

namespace dcabot::robot {
namespace {

// OpenCV's 8-bit HSV: hue 0..179, saturation and value 0..255.
constexpr float kHueRange[] = {0.0F, 180.0F};
constexpr float kSaturationRange[] = {0.0F, 256.0F};
// Training pixels below these are background (grey or shadow), not the object.
constexpr int kTrainMinSaturation = 40;
constexpr int kTrainMinValue = 30;
constexpr int kColours = 1 << 24;

cv::Mat histogram_of(const cv::Mat& hsv, const cv::Mat& mask, int hue_bins, int sat_bins) {
  const int channels[] = {0, 1};
  const int sizes[] = {hue_bins, sat_bins};
  const float* ranges[] = {kHueRange, kSaturationRange};
  cv::Mat hist;
  cv::calcHist(&hsv, 1, channels, mask, hist, 2, sizes, ranges, true, false);
  cv::normalize(hist, hist, 0, 255, cv::NORM_MINMAX);
  return hist;
}

}  // namespace

VisionModel::VisionModel(const config::VisionSpec& spec, const cv::Mat& training_bgr)
    : spec_(spec) {
  if (training_bgr.empty() || training_bgr.type() != CV_8UC3)
    throw InputError(spec.training_image + ": training image must be 8-bit colour");
  if (spec.hue_bins < 1 || spec.saturation_bins < 1)
    throw InputError("robot.vision: hue_bins and saturation_bins must be >= 1");
  cv::Mat hsv;
  cv::cvtColor(training_bgr, hsv, cv::COLOR_BGR2HSV);
  cv::Mat mask;
  cv::inRange(hsv, cv::Scalar(0, kTrainMinSaturation, kTrainMinValue), cv::Scalar(180, 256, 256),
              mask);
  if (cv::countNonZero(mask) == 0)
    throw InputError(spec.training_image + ": training image has no coloured pixel");
  histogram_ =
      std::make_shared<const cv::Mat>(histogram_of(hsv, mask, spec.hue_bins, spec.saturation_bins));
  build_colour_table();
}

VisionModel VisionModel::from_file(const config::VisionSpec& spec) {
  if (const std::string problem = media::image_size_problem(spec.training_image); !problem.empty())
    throw InputError(spec.training_image + ": " + problem);
  const cv::Mat image = media::read_image_bgr(spec.training_image);
  if (image.empty()) throw InputError(spec.training_image + ": cannot read training image");
  return VisionModel(spec, image);
}

cv::Mat VisionModel::threshold_mask(const cv::Mat& rgb) const {
  cv::Mat hsv;
  cv::cvtColor(rgb, hsv, cv::COLOR_RGB2HSV);
  return threshold_hsv(hsv);
}

cv::Mat VisionModel::threshold_hsv(const cv::Mat& hsv) const {
  const int channels[] = {0, 1};
  const float* ranges[] = {kHueRange, kSaturationRange};
  cv::Mat back;
  cv::calcBackProject(&hsv, 1, channels, *histogram_, back, ranges, 1.0, true);
  cv::Mat binary;
  cv::threshold(back, binary, spec_.threshold, 255, cv::THRESH_BINARY);
  return binary;
}

namespace {

/// Whether the five pixels at `rgb` repeat the one before them: bytes
/// rgb - 3 .. rgb + 14 have period 3 exactly when two pairs of overlapping
/// 8-byte words (3 bytes apart) are equal. Reads rgb - 3 .. rgb + 14.
bool five_repeat_the_last(const std::uint8_t* rgb) {
  std::uint64_t a = 0, b = 0, c = 0, d = 0;
  std::memcpy(&a, rgb - 3, 8);
  std::memcpy(&b, rgb, 8);
  std::memcpy(&c, rgb + 4, 8);
  std::memcpy(&d, rgb + 7, 8);
  return a == b && c == d;
}

}  // namespace

// Rendered rows are mostly runs of one colour (96% of a run's pixels repeat
// their left neighbour), so the last colour's answer is kept, and five pixels
// at a time that repeat it cost four 8-byte loads and two compares.
int VisionModel::classify_row(const std::uint8_t* rgb, std::uint8_t* mask, int count) const {
  // Locals, because the `mask` writes could alias the vectors' pointers.
  const std::uint64_t* bits = colour_bits_.data();
  const std::uint64_t* any = green_blue_bits_.data();
  std::uint32_t last_index = 1U << 24;  // no colour yet
  std::uint8_t last_mask = 0;
  int matched = 0;
  for (int x = 0; x < count;) {
    if (x > 0 && x + 5 <= count && five_repeat_the_last(rgb)) {  // a run of the last colour
      const int start = x;
      do {
        std::memset(mask + x, last_mask, 5);
        x += 5;
        rgb += 15;
      } while (x + 5 <= count && five_repeat_the_last(rgb));
      matched += last_mask != 0 ? x - start : 0;
      continue;
    }
    const std::uint32_t index = colour_index(rgb[0], rgb[1], rgb[2]);
    if (index != last_index) {
      last_index = index;
      const std::uint32_t green_blue = index >> 8;
      const bool hit = ((any[green_blue >> 6] >> (green_blue & 63U)) & 1U) != 0 &&
                       ((bits[index >> 6] >> (index & 63U)) & 1U) != 0;
      last_mask = hit ? 255 : 0;
    }
    mask[x] = last_mask;
    matched += last_mask != 0 ? 1 : 0;
    ++x;
    rgb += 3;
  }
  return matched;
}

// Every pixel of the pipeline depends on its own colour only, so running it
// once over all 2^24 colours gives its answer for any image, exactly. Past
// the HSV conversion a pixel's answer depends on its hue and saturation
// only, so back-projection and threshold run once over all 256 x 256 pairs.
void VisionModel::build_colour_table() {
  cv::Mat pairs(256, 256, CV_8UC3);  // row = hue, column = saturation
  for (int h = 0; h < 256; ++h) {
    auto* px = pairs.ptr<cv::Vec3b>(h);
    for (int sat = 0; sat < 256; ++sat)
      px[sat] = cv::Vec3b(std::uint8_t(h), std::uint8_t(sat), 255);
  }
  const cv::Mat pass = threshold_hsv(pairs);  // CV_8U, 256 x 256, continuous

  colour_bits_.assign(kColours / 64, 0);
  green_blue_bits_.assign(65536 / 64, 0);
  cv::Mat plane(256, 256, CV_8UC3);  // one blue level: row = green, column = red
  for (int g = 0; g < 256; ++g) {
    auto* px = plane.ptr<cv::Vec3b>(g);
    for (int r = 0; r < 256; ++r) px[r] = cv::Vec3b(std::uint8_t(r), std::uint8_t(g), 0);
  }
  cv::Mat hsv;
  for (int b = 0; b < 256; ++b) {
    auto* byte = plane.ptr<std::uint8_t>(0);  // continuous: 65536 pixels
    for (int i = 0; i < 65536; ++i) byte[3 * i + 2] = std::uint8_t(b);
    cv::cvtColor(plane, hsv, cv::COLOR_RGB2HSV);
    const std::uint8_t* answer = pass.ptr<std::uint8_t>(0);  // continuous, 256 per hue
    for (int g = 0; g < 256; ++g) {
      const std::uint8_t* row = hsv.ptr<std::uint8_t>(g);
      for (int r = 0; r < 256; ++r) {
        if (answer[row[3 * r] * 256 + row[3 * r + 1]] == 0) continue;
        const std::uint32_t index = colour_index(std::uint8_t(r), std::uint8_t(g), std::uint8_t(b));
        colour_bits_[index >> 6] |= std::uint64_t{1} << (index & 63U);
        green_blue_bits_[index >> 14] |= std::uint64_t{1} << ((index >> 8) & 63U);
      }
    }
  }
}

}  // namespace dcabot::robot
