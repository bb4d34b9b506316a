#include "camera.hpp"

#include <chrono>
#include <opencv2/imgproc.hpp>

#include "dcabot/p3dx/transport.hpp"

namespace dcabot::p3dx {

Camera::Camera(const std::string& source) {
  capture_ = media::open_frame_source(source, false);  // a number is a device index
  if (!capture_) throw LinkError("cannot open camera source " + source);
  worker_ = std::thread([this] { loop(); });
}

Camera::~Camera() {
  quit_ = true;
  if (worker_.joinable()) worker_.join();
}

void Camera::loop() {
  cv::Mat frame;
  while (!quit_) {
    if (!capture_->read(frame)) {
      std::this_thread::sleep_for(std::chrono::milliseconds(50));  // end of file or a dropout
      continue;
    }
    std::lock_guard lock(mutex_);
    cv::cvtColor(frame, latest_, frame.channels() == 1 ? cv::COLOR_GRAY2RGB : cv::COLOR_BGR2RGB);
    fresh_ = true;
  }
}

std::optional<robot::CameraImage> Camera::take(double stamp_s) {
  std::lock_guard lock(mutex_);
  if (!fresh_) return std::nullopt;
  fresh_ = false;
  robot::CameraImage image;
  image.stamp_s = stamp_s;
  image.width_px = latest_.cols;
  image.height_px = latest_.rows;
  const cv::Mat packed = latest_.isContinuous() ? latest_ : latest_.clone();
  image.rgb.assign(packed.data, packed.data + packed.total() * packed.elemSize());
  return image;
}

}  // namespace dcabot::p3dx
