#include "mjpeg.hpp"

#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <string>

namespace dcabot::serve {
namespace {
constexpr const char* kBoundary = "dcabotframe";

void write_text(p3dx::FdStream& stream, const std::string& text) {
  stream.write({reinterpret_cast<const std::uint8_t*>(text.data()), text.size()});
}
}  // namespace

MjpegServer::MjpegServer(int port) : listener_("127.0.0.1", port) {}

void MjpegServer::accept() {
  while (auto stream = listener_.accept(0.0)) viewers_.push_back({std::move(stream), false});
}

void MjpegServer::publish(const robot::CameraImage& image) {
  accept();
  if (viewers_.empty() || image.rgb.empty()) return;
  cv::Mat rgb(image.height_px, image.width_px, CV_8UC3,
              const_cast<std::uint8_t*>(image.rgb.data()));
  cv::Mat bgr;
  cv::cvtColor(rgb, bgr, cv::COLOR_RGB2BGR);
  std::vector<std::uint8_t> jpeg;
  cv::imencode(".jpg", bgr, jpeg);
  const std::string part =
      std::string("--") + kBoundary +
      "\r\nContent-Type: image/jpeg\r\nContent-Length: " + std::to_string(jpeg.size()) + "\r\n\r\n";
  for (auto it = viewers_.begin(); it != viewers_.end();) {
    try {
      if (!it->header_sent) {
        // The request itself is not parsed: every path gets the stream.
        write_text(*it->stream, std::string("HTTP/1.0 200 OK\r\nCache-Control: no-cache\r\n"
                                            "Content-Type: multipart/x-mixed-replace; boundary=") +
                                    kBoundary + "\r\n\r\n");
        it->header_sent = true;
      }
      write_text(*it->stream, part);
      it->stream->write(jpeg);
      write_text(*it->stream, "\r\n");
      ++it;
    } catch (const p3dx::LinkError&) {
      it = viewers_.erase(it);
    }
  }
}

}  // namespace dcabot::serve
