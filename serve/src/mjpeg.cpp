#include "mjpeg.hpp"

#include <sys/socket.h>

#include <cerrno>
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>
#include <string>

#include "dcabot/media/media.hpp"

namespace dcabot::serve {
namespace {
constexpr const char* kBoundary = "dcabotframe";

void append(p3dx::Bytes& out, const std::string& text) {
  out.insert(out.end(), text.begin(), text.end());
}

/// Reads and discards what the viewer sent (its HTTP request); false once it has gone.
bool drain(int fd) {
  char sink[1024];
  for (;;) {
    const ssize_t n = ::recv(fd, sink, sizeof sink, MSG_DONTWAIT);
    if (n > 0) continue;
    if (n == 0) return false;
    return errno == EAGAIN || errno == EWOULDBLOCK || errno == EINTR;
  }
}

/// Sends as much of the queue as the socket takes now; false on a broken connection.
bool flush(int fd, const p3dx::Bytes& queued, std::size_t& sent) {
  while (sent < queued.size()) {
    const ssize_t n =
        ::send(fd, queued.data() + sent, queued.size() - sent, MSG_DONTWAIT | MSG_NOSIGNAL);
    if (n > 0) {
      sent += static_cast<std::size_t>(n);
      continue;
    }
    if (n < 0 && errno == EINTR) continue;
    return n < 0 && (errno == EAGAIN || errno == EWOULDBLOCK);
  }
  return true;
}

p3dx::Bytes encode_part(const robot::CameraImage& image) {
  cv::Mat rgb(image.height_px, image.width_px, CV_8UC3,
              const_cast<std::uint8_t*>(image.rgb.data()));
  cv::Mat bgr;
  cv::cvtColor(rgb, bgr, cv::COLOR_RGB2BGR);
  const std::vector<std::uint8_t> jpeg = media::encode_image(".jpg", bgr);
  p3dx::Bytes part;
  append(part, std::string("--") + kBoundary + "\r\nContent-Type: image/jpeg\r\nContent-Length: " +
                   std::to_string(jpeg.size()) + "\r\n\r\n");
  part.insert(part.end(), jpeg.begin(), jpeg.end());
  append(part, "\r\n");
  return part;
}

/// Answers a viewer over the limit and lets it go (best effort: never blocks).
void turn_away(int fd, std::size_t max_viewers) {
  drain(fd);  // unread request bytes would turn the close into a reset
  const std::string body = std::to_string(max_viewers) + " camera viewers are connected already\n";
  const std::string reply =
      "HTTP/1.0 503 Service Unavailable\r\nContent-Type: text/plain\r\n"
      "Content-Length: " +
      std::to_string(body.size()) + "\r\n\r\n" + body;
  p3dx::Bytes bytes;
  append(bytes, reply);
  std::size_t sent = 0;
  flush(fd, bytes, sent);
  ::shutdown(fd, SHUT_WR);
}

}  // namespace

MjpegServer::MjpegServer(int port, std::size_t max_viewers)
    : listener_("127.0.0.1", port), max_viewers_(max_viewers) {}

void MjpegServer::accept() {
  while (auto stream = listener_.accept(0.0)) {
    if (viewers_.size() >= max_viewers_) {
      turn_away(stream->fd(), max_viewers_);
      ++refused_;
      continue;
    }
    viewers_.push_back({std::move(stream), {}, 0, false});
  }
  std::erase_if(viewers_, [](Viewer& v) {
    const int fd = v.stream->fd();
    return !drain(fd) || !flush(fd, v.queued, v.sent);
  });
}

void MjpegServer::publish(const robot::CameraImage& image) {
  accept();
  if (viewers_.empty() || image.rgb.empty()) return;
  const p3dx::Bytes part = encode_part(image);
  for (Viewer& v : viewers_) {
    if (v.sent < v.queued.size()) continue;  // still sending the previous frame: skip this one
    v.queued.clear();
    v.sent = 0;
    if (!v.header_sent) {
      // The request itself is not parsed: every path gets the stream.
      append(v.queued, std::string("HTTP/1.0 200 OK\r\nCache-Control: no-cache\r\n"
                                   "Content-Type: multipart/x-mixed-replace; boundary=") +
                           kBoundary + "\r\n\r\n");
      v.header_sent = true;
    }
    v.queued.insert(v.queued.end(), part.begin(), part.end());
  }
  accept();  // sends what was just queued
}

}  // namespace dcabot::serve
