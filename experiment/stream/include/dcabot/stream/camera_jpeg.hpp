#pragma once
// --record-camera: every camera image of a run as a JPEG, all of them
// concatenated in one file (camera.mjpeg) with an index (camera_frames.csv:
// t_s,offset,bytes), written as the run goes, so a run folder keeps two files
// and not one per frame. A simulated or a real device alike.
#include <cstdint>
#include <filesystem>
#include <memory>
#include <opencv2/core/mat.hpp>
#include <vector>

#include "dcabot/robot_io/device.hpp"

namespace dcabot::experiment {

class PartFile;

inline constexpr const char* kJpegFile = "camera.mjpeg";
inline constexpr const char* kJpegIndexFile = "camera_frames.csv";
inline constexpr const char* kJpegIndexHeader = "t_s,offset,bytes";
/// libjpeg's quality (4:2:0 chroma, OpenCV's encoder). Lossy: vision's colour
/// table, trained on exact colours, finds much less pink in a decoded JPEG than
/// in the image the run analysed (README, "Seeing a run").
inline constexpr int kJpegQuality = 95;

/// Appends each image to camera.mjpeg.part and its row to camera_frames.csv.part
/// (renamed by finish() or abandon()), flushing at least once a second of the
/// images' time, the JPEGs before their rows (a row never names missing bytes).
class JpegRecorder {
 public:
  explicit JpegRecorder(const std::filesystem::path& dir);
  ~JpegRecorder();
  JpegRecorder(const JpegRecorder&) = delete;
  JpegRecorder& operator=(const JpegRecorder&) = delete;

  /// An RGB8 image, JPEG-encoded at kJpegQuality.
  void image(const robot::CameraImage& image);
  void finish();
  /// An interrupted run: what was recorded, flushed and renamed. Never throws.
  void abandon() noexcept;
  std::uint64_t images() const { return images_; }

 private:
  void flush();

  std::unique_ptr<PartFile> data_;
  std::unique_ptr<PartFile> index_;
  cv::Mat bgr_;
  double next_flush_s_{1.0};
  std::uint64_t images_{0};
};

/// One row of camera_frames.csv: the image's stamp and where its JPEG is.
struct JpegFrame {
  double t_s{0};
  std::uint64_t offset{0};
  std::uint64_t bytes{0};
};

/// A run folder's recorded JPEGs.
class JpegFrames {
 public:
  /// InputError (file:line:column: key: reason) if the index is malformed,
  /// its offsets are not contiguous from 0, times go back, or it names bytes
  /// past the end of camera.mjpeg.
  explicit JpegFrames(const std::filesystem::path& dir);
  /// Whether `dir` holds both files.
  static bool present(const std::filesystem::path& dir);
  const std::vector<JpegFrame>& index() const { return index_; }
  /// The JPEG bytes of frame i, as recorded.
  std::vector<std::uint8_t> bytes(std::size_t i) const;
  /// The latest frame at or before t_s, or -1 if none.
  long at_or_before(double t_s) const;

 private:
  std::filesystem::path data_;
  std::vector<JpegFrame> index_;
};

}  // namespace dcabot::experiment
