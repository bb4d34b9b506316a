// camera.mjpeg (concatenated JPEGs) and its index camera_frames.csv.
#include "dcabot/stream/camera_jpeg.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <fstream>
#include <opencv2/imgproc.hpp>
#include <sstream>

#include "dcabot/common/error.hpp"
#include "dcabot/media/media.hpp"
#include "dcabot/stream/part_file.hpp"

namespace dcabot::experiment {
namespace fs = std::filesystem;
constexpr int kImwriteJpegQuality = 1;  // cv::IMWRITE_JPEG_QUALITY (imgcodecs is the plugin's)

JpegRecorder::JpegRecorder(const fs::path& dir)
    : data_(std::make_unique<PartFile>(dir / kJpegFile)),
      index_(std::make_unique<PartFile>(dir / kJpegIndexFile)) {
  index_->append(std::string(kJpegIndexHeader) + "\n");
}

JpegRecorder::~JpegRecorder() = default;

void JpegRecorder::image(const robot::CameraImage& image) {
  // The CameraImage is RGB; cv::Mat over its bytes without a copy, then BGR for the encoder.
  const cv::Mat rgb(image.height_px, image.width_px, CV_8UC3,
                    const_cast<std::uint8_t*>(image.rgb.data()));
  cv::cvtColor(rgb, bgr_, cv::COLOR_RGB2BGR);
  const std::vector<std::uint8_t> jpeg =
      media::encode_image(".jpg", bgr_, {kImwriteJpegQuality, kJpegQuality});
  const std::uint64_t offset = data_->size();
  data_->append({reinterpret_cast<const char*>(jpeg.data()), jpeg.size()});
  index_->append(fmt::format("{},{},{}\n", image.stamp_s, offset, jpeg.size()));
  ++images_;
  if (image.stamp_s >= next_flush_s_) {  // at least once a second of the run's time
    flush();
    next_flush_s_ = std::floor(image.stamp_s) + 1.0;
  }
}

void JpegRecorder::flush() {
  data_->flush();  // first: a flushed row's bytes are on disk
  index_->flush();
}

void JpegRecorder::finish() {
  data_->commit();
  index_->commit();
}

void JpegRecorder::abandon() noexcept {
  try {
    finish();
  } catch (...) {  // best effort: the run is failing already
  }
}

namespace {

template <class T>
T field(const std::string& file, int line, const std::string& text, std::size_t& at, int column,
        const char* key) {
  const std::size_t end = std::min(text.find(',', at), text.size());
  T value{};
  const auto [ptr, ec] = std::from_chars(text.data() + at, text.data() + end, value);
  if (ec != std::errc() || ptr != text.data() + end)
    throw InputError(
        located(file, line, column, key,
                fmt::format("expected a number, got '{}'", text.substr(at, end - at))));
  at = end + 1;
  return value;
}

}  // namespace

bool JpegFrames::present(const fs::path& dir) {
  return fs::is_regular_file(dir / kJpegFile) && fs::is_regular_file(dir / kJpegIndexFile);
}

JpegFrames::JpegFrames(const fs::path& dir) : data_(dir / kJpegFile) {
  const std::string file = (dir / kJpegIndexFile).string();
  std::ifstream in(file);
  if (!in) throw InputError(file + ": cannot open");
  std::string text;
  if (!std::getline(in, text) || text != kJpegIndexHeader)
    throw InputError(located(file, 1, 1, "header", fmt::format("expected {}", kJpegIndexHeader)));
  std::error_code ec;
  const std::uint64_t size = fs::file_size(data_, ec);
  if (ec) throw InputError(data_.string() + ": cannot read: " + ec.message());
  std::uint64_t next = 0;
  for (int line = 2; std::getline(in, text); ++line) {
    std::size_t at = 0;
    JpegFrame f;
    f.t_s = field<double>(file, line, text, at, 1, "t_s");
    const int offset_column = static_cast<int>(at) + 1;
    f.offset = field<std::uint64_t>(file, line, text, at, offset_column, "offset");
    f.bytes = field<std::uint64_t>(file, line, text, at, static_cast<int>(at) + 1, "bytes");
    if (!std::isfinite(f.t_s) || (!index_.empty() && f.t_s < index_.back().t_s))
      throw InputError(located(file, line, 1, "t_s", "not finite, or before the previous row's"));
    if (f.offset != next)
      throw InputError(located(file, line, offset_column, "offset",
                               fmt::format("expected {} (the previous frame's end)", next)));
    if (f.bytes == 0 || f.bytes > size - f.offset)
      throw InputError(located(file, line, 1, "bytes",
                               fmt::format("{} bytes at {} do not fit in {} ({} bytes)", f.bytes,
                                           f.offset, kJpegFile, size)));
    next = f.offset + f.bytes;
    index_.push_back(f);
  }
}

std::vector<std::uint8_t> JpegFrames::bytes(std::size_t i) const {
  const JpegFrame& f = index_.at(i);
  std::ifstream in(data_, std::ios::binary);
  std::vector<std::uint8_t> out(f.bytes);
  in.seekg(static_cast<std::streamoff>(f.offset));
  in.read(reinterpret_cast<char*>(out.data()), static_cast<std::streamsize>(out.size()));
  if (!in) throw InputError(data_.string() + ": cannot read frame " + std::to_string(i));
  return out;
}

long JpegFrames::at_or_before(double t_s) const {
  const auto after = std::upper_bound(index_.begin(), index_.end(), t_s,
                                      [](double t, const JpegFrame& f) { return t < f.t_s; });
  return static_cast<long>(after - index_.begin()) - 1;
}

}  // namespace dcabot::experiment
