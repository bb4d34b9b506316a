#pragma once
// --record-sensors: the raw SensorFrames of a run (sensors.bin) and its camera
// images (camera.avi, FFV1: lossless), and a Device that plays them back.
#include <cstdint>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "dcabot/robot_io/device.hpp"

namespace cv {
class VideoWriter;
class VideoCapture;
}  // namespace cv

namespace dcabot::experiment {

inline constexpr const char* kSensorsFile = "sensors.bin";
inline constexpr const char* kCameraFile = "camera.avi";
inline constexpr std::uint32_t kSensorsVersion = 1;

/// Collects every frame of a run; finish() writes the files (whole, renamed).
class SensorRecorder {
 public:
  explicit SensorRecorder(std::filesystem::path dir);
  ~SensorRecorder();
  SensorRecorder(const SensorRecorder&) = delete;
  SensorRecorder& operator=(const SensorRecorder&) = delete;

  void frame(const robot::SensorFrame& frame);
  /// Writes sensors.bin (its header names `sensors_hash`) and closes camera.avi;
  /// returns `sensors_hash` for the stream's header.
  std::string finish(const std::string& sensors_hash);

 private:
  std::filesystem::path dir_;
  std::string records_;
  std::uint64_t frames_{0};
  std::uint64_t images_{0};
  std::unique_ptr<cv::VideoWriter> video_;
  int width_px_{0}, height_px_{0};
};

/// Plays a recorded run's frames back in order; commands are ignored (the
/// recorded path is fixed). read() past the end throws std::out_of_range.
class RecordedDevice : public robot::Device {
 public:
  /// InputError if sensors.bin is missing or malformed, or its hash is not `sensors_hash`.
  RecordedDevice(const std::filesystem::path& dir, const std::string& sensors_hash);
  ~RecordedDevice() override;

  robot::SensorFrame read() override;
  void write(const robot::DriveCommand&) override {}
  std::uint64_t frames() const { return frames_.size(); }

 private:
  std::filesystem::path dir_;
  std::vector<robot::SensorFrame> frames_;
  std::size_t next_{0};
  std::unique_ptr<cv::VideoCapture> video_;
};

}  // namespace dcabot::experiment
