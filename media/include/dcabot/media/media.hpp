#pragma once
// Images and video files through OpenCV's imgcodecs and videoio, loaded only
// when they are used. Those two libraries pull in about 240 shared libraries
// (GDAL, GStreamer, FFmpeg...), and loading them cost every dcabot process
// about 0.4 s of CPU, a tenth of a 600 s run. They live in a plugin
// (libdcabot_media_plugin.so, dlopen()ed on first use); the training image, an
// 8-bit PNG read by every run, is decoded with libpng directly.
#include <cstdint>
#include <filesystem>
#include <memory>
#include <opencv2/core/mat.hpp>
#include <string>
#include <vector>

namespace dcabot::media {

/// The image as cv::imread(path, cv::IMREAD_COLOR) gives it (8-bit BGR), or
/// an empty Mat if it cannot be read. 8-bit RGB and grey PNGs without
/// transparency are decoded by libpng (lossless, so the same pixels); any
/// other file goes to OpenCV in the plugin.
/// A PNG larger than kMaxImageSidePx a side or kMaxImagePixels in all is
/// refused by its header before anything is decoded (an empty Mat).
cv::Mat read_image_bgr(const std::filesystem::path& path);

/// The largest PNG read_image_bgr decodes: 16384 pixels a side, 2^24 pixels
/// (48 MiB as BGR; a 1.1 MB file of 20000 x 20000 would decode to 1.2 GB).
inline constexpr long kMaxImageSidePx = 16384;
inline constexpr double kMaxImagePixels = 16777216;

/// Why read_image_bgr refuses `path` by its size ("the PNG is W x H pixels:
/// ..."), or "" (a PNG within the bounds, or not a PNG).
std::string image_size_problem(const std::filesystem::path& path);

/// cv::imencode(extension, image, params): ".png", ".jpg"...; `params` are
/// cv::ImwriteFlags pairs (e.g. {cv::IMWRITE_JPEG_QUALITY, 100}, whose value is 1);
/// std::runtime_error if it fails.
std::vector<std::uint8_t> encode_image(const std::string& extension, const cv::Mat& image,
                                       const std::vector<int>& params = {});

/// cv::imdecode(bytes, cv::IMREAD_COLOR): 8-bit BGR, or an empty Mat if the
/// bytes are not an image.
cv::Mat decode_image(const std::vector<std::uint8_t>& bytes);

/// Frames from a cv::VideoCapture: a device index ("0"), a file or a URL.
class FrameSource {
 public:
  virtual ~FrameSource() = default;
  /// The next frame (BGR or grey), false at the end or on a dropout.
  virtual bool read(cv::Mat& frame) = 0;
};

/// Frames to a cv::VideoWriter.
class FrameSink {
 public:
  virtual ~FrameSink() = default;
  virtual void write(const cv::Mat& bgr) = 0;
  virtual void release() = 0;  ///< finishes the file
};

/// `source` opened by cv::VideoCapture (with FFmpeg when `ffmpeg`; a number
/// is a device index otherwise); nullptr if it does not open.
std::unique_ptr<FrameSource> open_frame_source(const std::string& source, bool ffmpeg);

/// An FFV1 file written with FFmpeg; nullptr if it does not open.
std::unique_ptr<FrameSink> open_ffv1_sink(const std::filesystem::path& file, double fps,
                                          int width_px, int height_px);

/// An MP4 file of H.264 (fourcc avc1: libx264 through FFmpeg's libavcodec);
/// nullptr if it does not open. Even sizes only (4:2:0 chroma).
std::unique_ptr<FrameSink> open_mp4_sink(const std::filesystem::path& file, double fps,
                                         int width_px, int height_px);

}  // namespace dcabot::media
