#pragma once
#include <filesystem>
#include <opencv2/core/mat.hpp>
#include <optional>

namespace dcabot::media {

/// An 8-bit RGB or grey PNG without transparency, as BGR; nothing for any
/// other file (another format, 16 bits, a palette, alpha), which the caller
/// hands to OpenCV so that every image reads exactly as cv::imread reads it.
std::optional<cv::Mat> read_plain_png_bgr(const std::filesystem::path& path);

}  // namespace dcabot::media
