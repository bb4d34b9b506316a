#pragma once
// The immutable half of the vision (the paper's 4.2): the spec, the
// hue-saturation histogram of the single training image and, built from them
// once, a table of every 8-bit RGB colour that survives HSV conversion,
// back-projection and threshold. Build it once per sweep and share it read-only
// (const reference or shared_ptr<const VisionModel>) between runs and threads;
// robot::Vision holds the per-run buffers.
#include <cstdint>
#include <memory>
#include <vector>

#include "dcabot/config/spec.hpp"

// Only named here: the training image and the reference pipeline take OpenCV
// images, but no header of robot's includes OpenCV (callers that pass one do).
namespace cv {
class Mat;
}

namespace dcabot::robot {

class VisionModel {
 public:
  /// `training_bgr` is an 8-bit, 3-channel image of the object (as cv::imread
  /// gives it). Pixels that are nearly grey or nearly black do not enter the
  /// histogram, so a close-up with some background still trains on the object.
  /// Throws InputError if the image is empty or has no coloured pixel.
  VisionModel(const config::VisionSpec& spec, const cv::Mat& training_bgr);

  /// Reads spec.training_image (PNG or anything cv::imread knows); InputError if unreadable.
  static VisionModel from_file(const config::VisionSpec& spec);

  /// The per-pixel pipeline the colour table is built from, on an 8-bit RGB
  /// image: cv::cvtColor to HSV, cv::calcBackProject of the histogram,
  /// cv::threshold. CV_8U, 255 = matches the training colour (no opening yet).
  cv::Mat threshold_mask(const cv::Mat& rgb) const;

  /// What threshold_mask gives for a pixel of this colour, from the table.
  bool matches(std::uint8_t r, std::uint8_t g, std::uint8_t b) const {
    const std::uint32_t index = colour_index(r, g, b);
    return ((colour_bits_[index >> 6] >> (index & 63U)) & 1U) != 0;
  }

  /// matches() for `count` packed RGB pixels: writes 255 (match) or 0 to
  /// `mask` and returns how many matched.
  int classify_row(const std::uint8_t* rgb, std::uint8_t* mask, int count) const;

  const config::VisionSpec& spec() const { return spec_; }
  /// CV_32F hue x saturation, normalised to 0..255.
  const cv::Mat& histogram() const { return *histogram_; }

 private:
  /// Bit of a colour in the table: the three bytes as a little-endian number.
  static std::uint32_t colour_index(std::uint8_t r, std::uint8_t g, std::uint8_t b) {
    return std::uint32_t{r} | (std::uint32_t{g} << 8) | (std::uint32_t{b} << 16);
  }
  /// Back-projection and threshold of an 8-bit HSV image (threshold_mask's second half).
  cv::Mat threshold_hsv(const cv::Mat& hsv) const;
  void build_colour_table();

  config::VisionSpec spec_;
  std::shared_ptr<const cv::Mat> histogram_;  ///< immutable: copies share it
  /// 2^24 bits, by colour_index: set = the colour matches.
  std::vector<std::uint64_t> colour_bits_;
  /// 2^16 bits, by colour_index >> 8 (green and blue): set = some red matches.
  /// A first test that fits in the L1 cache, where the full table does not.
  std::vector<std::uint64_t> green_blue_bits_;
};

}  // namespace dcabot::robot
