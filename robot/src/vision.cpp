#include "dcabot/robot/vision.hpp"

#include <algorithm>
#include <string>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "dcabot/common/error.hpp"

namespace dcabot::robot {
namespace {

// OpenCV's 8-bit HSV: hue 0..179, saturation and value 0..255.
constexpr float kHueRange[] = {0.0F, 180.0F};
constexpr float kSaturationRange[] = {0.0F, 256.0F};
// Training pixels below these are background (grey or shadow), not the object.
constexpr int kTrainMinSaturation = 40;
constexpr int kTrainMinValue = 30;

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

double pamp_from_area(double area_px, double pamp_scale) {
  return std::clamp(area_px * pamp_scale, 0.0, 100.0);
}

Vision::Vision(const config::VisionSpec& spec, const cv::Mat& training_bgr) : spec_(spec) {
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
  histogram_ = histogram_of(hsv, mask, spec.hue_bins, spec.saturation_bins);
}

Vision Vision::from_file(const config::VisionSpec& spec) {
  const cv::Mat image = cv::imread(spec.training_image, cv::IMREAD_COLOR);
  if (image.empty()) throw InputError(spec.training_image + ": cannot read training image");
  return Vision(spec, image);
}

cv::Mat Vision::mask(const CameraImage& image) const {
  const auto expected =
      static_cast<std::size_t>(image.width_px) * static_cast<std::size_t>(image.height_px) * 3U;
  if (image.width_px <= 0 || image.height_px <= 0 || image.rgb.size() != expected)
    return cv::Mat::zeros(std::max(image.height_px, 1), std::max(image.width_px, 1), CV_8U);
  // The device owns the buffer; wrap it read-only, cvtColor writes a new image.
  const cv::Mat rgb(image.height_px, image.width_px, CV_8UC3,
                    const_cast<std::uint8_t*>(image.rgb.data()));
  cv::Mat hsv;
  cv::cvtColor(rgb, hsv, cv::COLOR_RGB2HSV);
  const int channels[] = {0, 1};
  const float* ranges[] = {kHueRange, kSaturationRange};
  cv::Mat back;
  cv::calcBackProject(&hsv, 1, channels, histogram_, back, ranges, 1.0, true);
  cv::Mat binary;
  cv::threshold(back, binary, spec_.threshold, 255, cv::THRESH_BINARY);
  // A 3x3 opening removes isolated pixels and one-pixel bridges, keeps blob areas.
  const cv::Mat kernel = cv::getStructuringElement(cv::MORPH_RECT, cv::Size(3, 3));
  cv::morphologyEx(binary, binary, cv::MORPH_OPEN, kernel);
  return binary;
}

double Vision::largest_region_px(const cv::Mat& mask) {
  cv::Mat labels, stats, centroids;
  const int count = cv::connectedComponentsWithStats(mask, labels, stats, centroids, 8, CV_32S);
  int largest = 0;
  for (int label = 1; label < count; ++label)  // label 0 is the background
    largest = std::max(largest, stats.at<int>(label, cv::CC_STAT_AREA));
  return static_cast<double>(largest);
}

VisionResult Vision::analyse(const CameraImage& image) const {
  double area = largest_region_px(mask(image));
  if (area < spec_.min_region_px) area = 0.0;
  return {area, pamp_from_area(area, spec_.pamp_scale)};
}

}  // namespace dcabot::robot
