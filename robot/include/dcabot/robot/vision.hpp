#pragma once
// PAMP from the camera (the paper's 4.2): HSV conversion, back-projection of
// the hue-saturation histogram of one training image, threshold, a small
// morphological opening, and the area of the largest region.
//
// "Area" here is the pixel count of the largest 8-connected region of the
// thresholded mask (not cv::contourArea, which undercounts small blobs by
// about half a pixel per boundary pixel and is 0 for one-pixel-wide regions).
#include <filesystem>

#include <opencv2/core.hpp>

#include "dcabot/config/spec.hpp"
#include "dcabot/robot_io/device.hpp"

namespace dcabot::robot {

struct VisionResult {
  double area_px{0};  ///< pixels in the largest matching region (0 below min_region_px)
  double pamp{0};     ///< area_px * pamp_scale, clipped to 0..100
};

class Vision {
 public:
  /// `training_bgr` is an 8-bit, 3-channel image of the object (as cv::imread
  /// gives it). Pixels that are nearly grey or nearly black do not enter the
  /// histogram, so a close-up with some background still trains on the object.
  /// Throws InputError if the image is empty or has no coloured pixel.
  Vision(const config::VisionSpec& spec, const cv::Mat& training_bgr);

  /// Reads spec.training_image (PNG or anything cv::imread knows); InputError if unreadable.
  static Vision from_file(const config::VisionSpec& spec);

  /// The thresholded, cleaned mask (CV_8U, 255 = matches the training colour).
  cv::Mat mask(const CameraImage& image) const;

  VisionResult analyse(const CameraImage& image) const;

  /// Largest 8-connected region of a mask, in pixels.
  static double largest_region_px(const cv::Mat& mask);

  const config::VisionSpec& spec() const { return spec_; }

 private:
  config::VisionSpec spec_;
  cv::Mat histogram_;  ///< CV_32F hue x saturation, normalised to 0..255
};

/// PAMP from an area: area_px * scale, clipped to 0..100.
double pamp_from_area(double area_px, double pamp_scale);

}  // namespace dcabot::robot
