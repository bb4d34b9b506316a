// The media plugin: OpenCV's imgcodecs and videoio behind the C names of
// plugin_api.hpp. Only this module links them.
#include <opencv2/imgcodecs.hpp>
#include <opencv2/videoio.hpp>

#include "plugin_api.hpp"

namespace {

class Capture final : public dcabot::media::FrameSource {
 public:
  bool open(const std::string& source, bool ffmpeg) {
    if (ffmpeg) return capture_.open(source, cv::CAP_FFMPEG);
    const bool index =
        !source.empty() && source.find_first_not_of("0123456789") == std::string::npos;
    return index ? capture_.open(std::stoi(source)) : capture_.open(source);
  }
  bool read(cv::Mat& frame) override { return capture_.read(frame) && !frame.empty(); }

 private:
  cv::VideoCapture capture_;
};

class Writer final : public dcabot::media::FrameSink {
 public:
  bool open(const char* file, int fourcc, double fps, int width_px, int height_px) {
    return writer_.open(file, cv::CAP_FFMPEG, fourcc, fps, cv::Size(width_px, height_px), true);
  }
  void write(const cv::Mat& bgr) override { writer_.write(bgr); }
  void release() override { writer_.release(); }

 private:
  cv::VideoWriter writer_;
};

}  // namespace

extern "C" {

__attribute__((visibility("default"))) bool dcabot_media_read_image(const char* path,
                                                                    cv::Mat& out) {
  out = cv::imread(path, cv::IMREAD_COLOR);
  return !out.empty();
}

__attribute__((visibility("default"))) bool dcabot_media_encode_image(
    const char* extension, const cv::Mat& image, const std::vector<int>& params,
    std::vector<std::uint8_t>& out) {
  return cv::imencode(extension, image, out, params);
}

__attribute__((visibility("default"))) bool dcabot_media_decode_image(
    const std::vector<std::uint8_t>& bytes, cv::Mat& out) {
  out = cv::imdecode(bytes, cv::IMREAD_COLOR);
  return !out.empty();
}

__attribute__((visibility("default"))) dcabot::media::FrameSource* dcabot_media_open_source(
    const char* source, bool ffmpeg) {
  auto capture = std::make_unique<Capture>();
  if (!capture->open(source, ffmpeg)) return nullptr;
  return capture.release();
}

__attribute__((visibility("default"))) dcabot::media::FrameSink* dcabot_media_open_ffv1_sink(
    const char* file, double fps, int width_px, int height_px) {
  auto writer = std::make_unique<Writer>();
  if (!writer->open(file, cv::VideoWriter::fourcc('F', 'F', 'V', '1'), fps, width_px, height_px))
    return nullptr;
  return writer.release();
}

// avc1: H.264 in MP4 (Debian 12's FFmpeg encodes it with libx264, which gives
// the same bytes for the same frames).
__attribute__((visibility("default"))) dcabot::media::FrameSink* dcabot_media_open_mp4_sink(
    const char* file, double fps, int width_px, int height_px) {
  auto writer = std::make_unique<Writer>();
  if (!writer->open(file, cv::VideoWriter::fourcc('a', 'v', 'c', '1'), fps, width_px, height_px))
    return nullptr;
  return writer.release();
}
}
