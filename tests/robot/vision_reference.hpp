#pragma once
// The vision pipeline written the direct way, on the whole image, as it was
// before the colour table and the bounding box: the independent answer the
// fast Vision must give exactly.
#include <algorithm>

#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include "dcabot/robot_io/device.hpp"
#include "dcabot/robot/vision_model.hpp"

namespace dcabot::robot::test {

/// HSV, back-projection, threshold, 3x3 opening over the whole frame.
inline cv::Mat reference_mask(const VisionModel& model, const CameraImage& image) {
  const cv::Mat rgb(image.height_px, image.width_px, CV_8UC3,
                    const_cast<std::uint8_t*>(image.rgb.data()));
  cv::Mat hsv;
  cv::cvtColor(rgb, hsv, cv::COLOR_RGB2HSV);
  const int channels[] = {0, 1};
  const float hue[] = {0.0F, 180.0F}, saturation[] = {0.0F, 256.0F};
  const float* ranges[] = {hue, saturation};
  cv::Mat back;
  cv::calcBackProject(&hsv, 1, channels, model.histogram(), back, ranges, 1.0, true);
  cv::Mat binary;
  cv::threshold(back, binary, model.spec().threshold, 255, cv::THRESH_BINARY);
  cv::morphologyEx(binary, binary, cv::MORPH_OPEN,
                   cv::getStructuringElement(cv::MORPH_RECT, cv::Size(3, 3)));
  return binary;
}

/// Pixels of the largest 8-connected region of the whole opened mask, 0 below min_region_px.
inline double reference_area_px(const VisionModel& model, const CameraImage& image) {
  cv::Mat labels, stats, centroids;
  const int count = cv::connectedComponentsWithStats(reference_mask(model, image), labels, stats,
                                                     centroids, 8, CV_32S);
  int largest = 0;
  for (int label = 1; label < count; ++label)
    largest = std::max(largest, stats.at<int>(label, cv::CC_STAT_AREA));
  const double area = largest;
  return area < model.spec().min_region_px ? 0.0 : area;
}

}  // namespace dcabot::robot::test
