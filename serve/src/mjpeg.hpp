#pragma once
// A minimal MJPEG-over-HTTP server: each client gets multipart/x-mixed-replace
// JPEG parts, one per published frame. Polled from the serve loop, no threads.
#include <memory>
#include <vector>

#include "dcabot/p3dx/transport.hpp"
#include "dcabot/robot/device.hpp"

namespace dcabot::serve {

class MjpegServer {
 public:
  explicit MjpegServer(int port);
  int port() const { return listener_.port(); }
  /// Accept new viewers and send them this frame (JPEG via OpenCV).
  void publish(const robot::CameraImage& image);
  void accept();

 private:
  struct Viewer {
    std::unique_ptr<p3dx::FdStream> stream;
    bool header_sent{false};
  };
  p3dx::TcpListener listener_;
  std::vector<Viewer> viewers_;
};

}  // namespace dcabot::serve
