#pragma once
// A minimal MJPEG-over-HTTP server: each client gets multipart/x-mixed-replace
// JPEG parts, one per published frame. Polled from the serve loop, no threads;
// writes never block: a viewer still busy with the last frame skips this one.
#include <cstddef>
#include <memory>
#include <vector>

#include "dcabot/p3dx/bytes.hpp"
#include "dcabot/p3dx/transport.hpp"
#include "dcabot/robot_io/device.hpp"

namespace dcabot::serve {

/// Camera viewers served at once; the next is answered 503 and closed.
inline constexpr std::size_t kMaxViewers = 8;

class MjpegServer {
 public:
  explicit MjpegServer(int port, std::size_t max_viewers = kMaxViewers);
  int port() const { return listener_.port(); }
  /// Accept new viewers and queue this frame (JPEG via OpenCV) for each.
  void publish(const robot::CameraImage& image);
  /// Accept new viewers, drop closed ones, send what is queued.
  void accept();
  std::size_t viewers() const { return viewers_.size(); }
  /// Viewers turned away because max_viewers were connected.
  std::size_t refused() const { return refused_; }

 private:
  struct Viewer {
    std::unique_ptr<p3dx::FdStream> stream;
    p3dx::Bytes queued;  ///< bytes not yet accepted by the socket
    std::size_t sent{0};
    bool header_sent{false};
  };
  p3dx::TcpListener listener_;
  std::size_t max_viewers_;
  std::vector<Viewer> viewers_;
  std::size_t refused_{0};
};

}  // namespace dcabot::serve
