#include "png_read.hpp"

#include <png.h>

#include <cstdio>
#include <memory>
#include <utility>

namespace dcabot::media {
namespace {

struct FileCloser {
  void operator()(std::FILE* f) const { std::fclose(f); }
};

struct PngReader {
  png_structp png{nullptr};
  png_infop info{nullptr};
  ~PngReader() { png_destroy_read_struct(&png, info ? &info : nullptr, nullptr); }
};

}  // namespace

std::optional<std::pair<long, long>> png_size(const std::filesystem::path& path) {
  const std::unique_ptr<std::FILE, FileCloser> file(std::fopen(path.c_str(), "rb"));
  if (!file) return std::nullopt;
  png_byte signature[8];
  if (std::fread(signature, 1, sizeof signature, file.get()) != sizeof signature ||
      png_sig_cmp(signature, 0, sizeof signature) != 0)
    return std::nullopt;
  PngReader r;
  r.png = png_create_read_struct(PNG_LIBPNG_VER_STRING, nullptr, nullptr, nullptr);
  if (!r.png) return std::nullopt;
  r.info = png_create_info_struct(r.png);
  if (!r.info) return std::nullopt;
  if (setjmp(png_jmpbuf(r.png))) return std::nullopt;  // corrupt: the decoder says what it can
  png_set_user_limits(r.png, 0x7fffffff, 0x7fffffff);  // read any size: the caller judges it
  png_init_io(r.png, file.get());
  png_set_sig_bytes(r.png, sizeof signature);
  png_read_info(r.png, r.info);  // the chunks before the pixels: nothing is decoded
  return std::pair<long, long>(png_get_image_width(r.png, r.info),
                               png_get_image_height(r.png, r.info));
}

std::optional<cv::Mat> read_plain_png_bgr(const std::filesystem::path& path) {
  const std::unique_ptr<std::FILE, FileCloser> file(std::fopen(path.c_str(), "rb"));
  if (!file) return std::nullopt;
  png_byte signature[8];
  if (std::fread(signature, 1, sizeof signature, file.get()) != sizeof signature ||
      png_sig_cmp(signature, 0, sizeof signature) != 0) {
    return std::nullopt;
  }
  PngReader r;
  r.png = png_create_read_struct(PNG_LIBPNG_VER_STRING, nullptr, nullptr, nullptr);
  if (!r.png) return std::nullopt;
  r.info = png_create_info_struct(r.png);
  if (!r.info) return std::nullopt;
  cv::Mat image;  // before setjmp: nothing with a destructor is made between it and a longjmp
  std::vector<png_bytep> rows;
  if (setjmp(png_jmpbuf(r.png))) return std::nullopt;  // corrupt: OpenCV says what it can
  png_init_io(r.png, file.get());
  png_set_sig_bytes(r.png, sizeof signature);
  png_read_info(r.png, r.info);
  const int depth = png_get_bit_depth(r.png, r.info);
  const int colour = png_get_color_type(r.png, r.info);
  const bool plain =
      depth == 8 && (colour == PNG_COLOR_TYPE_RGB || colour == PNG_COLOR_TYPE_GRAY) &&
      !png_get_valid(r.png, r.info, PNG_INFO_tRNS) &&
      !png_get_valid(r.png, r.info, PNG_INFO_gAMA) && !png_get_valid(r.png, r.info, PNG_INFO_sBIT);
  if (!plain) return std::nullopt;
  if (colour == PNG_COLOR_TYPE_GRAY) png_set_gray_to_rgb(r.png);
  png_set_bgr(r.png);
  png_set_interlace_handling(r.png);
  png_read_update_info(r.png, r.info);
  const auto width = static_cast<int>(png_get_image_width(r.png, r.info));
  const auto height = static_cast<int>(png_get_image_height(r.png, r.info));
  image.create(height, width, CV_8UC3);
  rows.resize(static_cast<std::size_t>(height));
  for (int y = 0; y < height; ++y) rows[static_cast<std::size_t>(y)] = image.ptr<png_byte>(y);
  png_read_image(r.png, rows.data());
  png_read_end(r.png, nullptr);
  return image;
}

}  // namespace dcabot::media
