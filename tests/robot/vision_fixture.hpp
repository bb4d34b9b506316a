#pragma once
// Synthetic camera images for the robot tests: pink discs on a grey floor.
#include <cstdint>
#include <vector>

#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include "dcabot/common/rng.hpp"
#include "dcabot/robot_io/device.hpp"

namespace dcabot::robot::test {

struct Disc {
  int cx_px, cy_px, radius_px;
};

/// A close-up of the pink object (BGR, as cv::imread gives): shaded pink with
/// a little seeded noise, on a grey border that the histogram must ignore.
inline cv::Mat pink_training_bgr() {
  cv::Mat image(64, 64, CV_8UC3, cv::Scalar(120, 120, 120));
  Rng rng(7);
  for (int y = 8; y < 56; ++y) {
    for (int x = 8; x < 56; ++x) {
      const double shade = 0.55 + 0.45 * (x - 8) / 47.0 + rng.uniform(-0.03, 0.03);
      image.at<cv::Vec3b>(y, x) = cv::Vec3b(cv::saturate_cast<std::uint8_t>(180 * shade),
                                            cv::saturate_cast<std::uint8_t>(105 * shade),
                                            cv::saturate_cast<std::uint8_t>(255 * shade));
    }
  }
  return image;
}

/// 320 x 240 RGB camera frame, grey floor, with discs of `rgb` colour, the
/// lower half of each disc darker (a lit cylinder's shaded side).
inline CameraImage disc_image(const std::vector<Disc>& discs,
                              const cv::Vec3b& rgb = cv::Vec3b(255, 105, 180)) {
  cv::Mat image(240, 320, CV_8UC3, cv::Scalar(110, 110, 110));
  for (const Disc& d : discs) {
    cv::circle(image, {d.cx_px, d.cy_px}, d.radius_px, cv::Scalar(rgb[0], rgb[1], rgb[2]),
               cv::FILLED, cv::LINE_8);
    for (int y = d.cy_px + 1; y <= d.cy_px + d.radius_px && y < 240; ++y) {
      for (int x = d.cx_px - d.radius_px; x <= d.cx_px + d.radius_px; ++x) {
        if (x < 0 || x >= 320) continue;
        auto& px = image.at<cv::Vec3b>(y, x);
        if (px == rgb) px = cv::Vec3b(rgb[0] * 7 / 10, rgb[1] * 7 / 10, rgb[2] * 7 / 10);
      }
    }
  }
  CameraImage out{0.0, 320, 240, {}};
  out.rgb.assign(image.data, image.data + image.total() * 3);
  return out;
}

}  // namespace dcabot::robot::test
