#include "dcabot/media/media.hpp"

#include <dlfcn.h>

#include <cstdlib>
#include <mutex>
#include <stdexcept>

#include "plugin_api.hpp"
#include "png_read.hpp"

namespace dcabot::media {
namespace {

/// The plugin's functions, loaded once (thread-safe) on first use.
struct Plugin {
  DcabotReadImage read_image{nullptr};
  DcabotEncodeImage encode_image{nullptr};
  DcabotDecodeImage decode_image{nullptr};
  DcabotOpenSource open_source{nullptr};
  DcabotOpenFfv1Sink open_ffv1_sink{nullptr};
  DcabotOpenMp4Sink open_mp4_sink{nullptr};
};

template <class F>
F symbol(void* handle, const char* name, const std::string& path) {
  void* address = ::dlsym(handle, name);
  if (!address) throw std::runtime_error(path + ": the media plugin lacks " + name);
  return reinterpret_cast<F>(address);
}

Plugin load_plugin() {
  // DCABOT_MEDIA_PLUGIN overrides the path the build wrote in (an installed copy).
  const char* override_path = std::getenv("DCABOT_MEDIA_PLUGIN");
  const std::string path = override_path && *override_path ? override_path : DCABOT_MEDIA_PLUGIN;
  void* handle = ::dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);
  if (!handle) {
    throw std::runtime_error(std::string("cannot load the media plugin (OpenCV imgcodecs and "
                                         "videoio): ") +
                             ::dlerror() +
                             "; build the target dcabot_media_plugin, or set "
                             "DCABOT_MEDIA_PLUGIN to its path");
  }
  return {symbol<DcabotReadImage>(handle, "dcabot_media_read_image", path),
          symbol<DcabotEncodeImage>(handle, "dcabot_media_encode_image", path),
          symbol<DcabotDecodeImage>(handle, "dcabot_media_decode_image", path),
          symbol<DcabotOpenSource>(handle, "dcabot_media_open_source", path),
          symbol<DcabotOpenFfv1Sink>(handle, "dcabot_media_open_ffv1_sink", path),
          symbol<DcabotOpenMp4Sink>(handle, "dcabot_media_open_mp4_sink", path)};
}

const Plugin& plugin() {
  static const Plugin loaded = load_plugin();  // never unloaded: its objects may outlive us
  return loaded;
}

}  // namespace

std::string image_size_problem(const std::filesystem::path& path) {
  const auto size = png_size(path);
  if (!size) return {};
  const auto [width, height] = *size;
  if (width <= kMaxImageSidePx && height <= kMaxImageSidePx &&
      static_cast<double>(width) * static_cast<double>(height) <= kMaxImagePixels)
    return {};
  return "the PNG is " + std::to_string(width) + " x " + std::to_string(height) +
         " pixels: at most " + std::to_string(kMaxImageSidePx) + " a side and " +
         std::to_string(static_cast<long>(kMaxImagePixels)) + " pixels are decoded";
}

cv::Mat read_image_bgr(const std::filesystem::path& path) {
  if (!image_size_problem(path).empty()) return {};  // never decoded
  if (auto png = read_plain_png_bgr(path)) return std::move(*png);
  cv::Mat image;
  plugin().read_image(path.c_str(), image);
  return image;
}

std::vector<std::uint8_t> encode_image(const std::string& extension, const cv::Mat& image,
                                       const std::vector<int>& params) {
  std::vector<std::uint8_t> out;
  if (!plugin().encode_image(extension.c_str(), image, params, out))
    throw std::runtime_error(extension + " encoding failed");
  return out;
}

cv::Mat decode_image(const std::vector<std::uint8_t>& bytes) {
  cv::Mat image;
  if (bytes.empty()) return image;
  plugin().decode_image(bytes, image);
  return image;
}

std::unique_ptr<FrameSource> open_frame_source(const std::string& source, bool ffmpeg) {
  return std::unique_ptr<FrameSource>(plugin().open_source(source.c_str(), ffmpeg));
}

std::unique_ptr<FrameSink> open_ffv1_sink(const std::filesystem::path& file, double fps,
                                          int width_px, int height_px) {
  return std::unique_ptr<FrameSink>(
      plugin().open_ffv1_sink(file.c_str(), fps, width_px, height_px));
}

std::unique_ptr<FrameSink> open_mp4_sink(const std::filesystem::path& file, double fps,
                                         int width_px, int height_px) {
  return std::unique_ptr<FrameSink>(plugin().open_mp4_sink(file.c_str(), fps, width_px, height_px));
}

}  // namespace dcabot::media
