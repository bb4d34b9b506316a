#pragma once
// Latest frame from any OpenCV VideoCapture source, grabbed on its own thread
// so a slow or live source never stalls the control loop.
#include <atomic>
#include <mutex>
#include <optional>
#include <string>
#include <thread>

#include <memory>
#include <opencv2/core/mat.hpp>

#include "dcabot/media/media.hpp"
#include "dcabot/robot_io/device.hpp"

namespace dcabot::p3dx {

class Camera {
 public:
  explicit Camera(const std::string& source);
  ~Camera();
  Camera(const Camera&) = delete;
  Camera& operator=(const Camera&) = delete;
  /// The newest frame not yet taken (RGB8), stamped by the caller.
  std::optional<robot::CameraImage> take(double stamp_s);

 private:
  std::unique_ptr<media::FrameSource> capture_;
  std::mutex mutex_;
  cv::Mat latest_;
  bool fresh_{false};
  std::atomic<bool> quit_{false};
  std::thread worker_;
  void loop();
};

}  // namespace dcabot::p3dx
