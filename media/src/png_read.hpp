#pragma once
#include <filesystem>
#include <opencv2/core/mat.hpp>
#include <optional>
#include <utility>

namespace dcabot::media {

/// An 8-bit RGB or grey PNG without transparency, as BGR; nothing for any
/// other file (another format, 16 bits, a palette, alpha), which the caller
/// hands to OpenCV so that every image reads exactly as cv::imread reads it.
std::optional<cv::Mat> read_plain_png_bgr(const std::filesystem::path& path);

/// A PNG's width and height from its header (libpng's png_read_info: the
/// chunks before the pixels), nothing decoded; nothing for a file that is not
/// a readable PNG.
std::optional<std::pair<long, long>> png_size(const std::filesystem::path& path);

}  // namespace dcabot::media
