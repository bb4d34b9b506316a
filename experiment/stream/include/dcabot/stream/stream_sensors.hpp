#pragma once
// --record-sensors: the raw SensorFrames of a run (sensors.bin) and its camera
// images (camera.avi, FFV1: lossless), and a Device that plays them back.
#include <cstdint>
#include <filesystem>
#include <memory>
#include <opencv2/core/mat.hpp>
#include <string>

#include "dcabot/media/media.hpp"
#include "dcabot/robot_io/device.hpp"
#include "dcabot/stream/blocks.hpp"

namespace dcabot::experiment {

class PartFile;

inline constexpr const char* kSensorsFile = "sensors.bin";
inline constexpr const char* kCameraFile = "camera.avi";
inline constexpr std::uint32_t kSensorsVersion = 2;

/// Writes every frame of a run as it comes (sensors.bin.part, camera.part.avi;
/// renamed by finish()), flushing at least once a second of the frames' time.
class SensorRecorder {
 public:
  /// The header names `sensors_hash` (stream_config_hash at the sensors level).
  SensorRecorder(std::filesystem::path dir, const std::string& sensors_hash);
  ~SensorRecorder();
  SensorRecorder(const SensorRecorder&) = delete;
  SensorRecorder& operator=(const SensorRecorder&) = delete;

  void frame(const robot::SensorFrame& frame);
  /// The end block, camera.avi closed, both renamed; returns the sensors hash
  /// for the stream's header.
  std::string finish();
  /// An interrupted run: what was recorded, renamed, without an end block.
  void abandon() noexcept;

 private:
  void close_video();

  std::filesystem::path dir_;
  std::unique_ptr<PartFile> part_;
  std::unique_ptr<BlockWriter> blocks_;
  std::string sensors_hash_;
  std::string record_;
  double next_flush_s_{1.0};
  std::uint64_t frames_{0};
  std::uint64_t images_{0};
  std::unique_ptr<media::FrameSink> video_;
  cv::Mat bgr_;
  int width_px_{0}, height_px_{0};
};

/// Plays a recorded run's frames back in order, a block at a time; commands
/// are ignored (the recorded path is fixed). read() past the end throws
/// std::out_of_range.
class RecordedDevice : public robot::Device {
 public:
  /// InputError if sensors.bin is missing, damaged, cut short, or its hash is
  /// not `sensors_hash` (every block is checked before the first frame).
  RecordedDevice(const std::filesystem::path& dir, const std::string& sensors_hash);
  ~RecordedDevice() override;

  robot::SensorFrame read() override;
  void write(const robot::DriveCommand&) override {}
  std::uint64_t frames() const { return frames_; }

 private:
  robot::SensorFrame next_frame();

  std::filesystem::path dir_;
  std::unique_ptr<BlockReader> reader_;
  Block block_;
  std::uint32_t in_block_{0};
  std::size_t at_{0};
  std::uint64_t frames_{0};
  std::uint64_t images_{0};
  std::unique_ptr<media::FrameSource> video_;
};

}  // namespace dcabot::experiment
