// The camera stream's viewers on real loopback sockets: at most max_viewers
// at once, the next answered 503 and closed, and a slot freed by a viewer
// that leaves is taken by the next (issue 24, class 9).
#include "mjpeg.hpp"

#include <gtest/gtest.h>

#include <chrono>
#include <string>
#include <thread>
#include <vector>

#include "dcabot/p3dx/transport.hpp"

namespace dcabot::serve {
namespace {

using namespace std::chrono_literals;

robot::CameraImage grey_image() {
  robot::CameraImage image;
  image.width_px = 16;
  image.height_px = 12;
  image.rgb.assign(16 * 12 * 3, 128);
  return image;
}

/// A viewer: connects and sends an HTTP request, as curl would.
std::unique_ptr<p3dx::ByteStream> viewer(int port) {
  auto link = p3dx::connect_tcp("127.0.0.1", port, 1.0);
  const std::string request = "GET / HTTP/1.0\r\n\r\n";
  link->write(p3dx::Bytes(request.begin(), request.end()));
  return link;
}

/// What arrives within wait_s, and whether the server closed the connection.
struct Received {
  std::string text;
  bool closed{false};
};
Received receive(p3dx::ByteStream& link, MjpegServer& server, double wait_s) {
  Received got;
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(wait_s);
  std::uint8_t buffer[4096];
  while (std::chrono::steady_clock::now() < deadline && !got.closed) {
    server.publish(grey_image());
    try {
      const std::size_t n = link.read(buffer, 0.01);
      got.text.append(reinterpret_cast<const char*>(buffer), n);
    } catch (const p3dx::LinkError&) {
      got.closed = true;
    }
  }
  return got;
}

TEST(MjpegServer, TheViewerAfterTheLimitIsAnswered503AndClosed) {
  MjpegServer server(0, 2);
  auto a = viewer(server.port()), b = viewer(server.port());
  std::this_thread::sleep_for(50ms);  // their requests are in before they are accepted
  server.accept();
  EXPECT_EQ(server.viewers(), 2U);
  auto c = viewer(server.port());
  std::this_thread::sleep_for(50ms);
  const Received refused = receive(*c, server, 3.0);  // the first JPEG takes a while
  EXPECT_TRUE(refused.closed);
  EXPECT_EQ(refused.text.rfind("HTTP/1.0 503 Service Unavailable\r\n", 0), 0U) << refused.text;
  EXPECT_NE(refused.text.find("2 camera viewers are connected already"), std::string::npos);
  EXPECT_EQ(server.refused(), 1U);
  EXPECT_EQ(server.viewers(), 2U);
  // The two admitted ones get the stream: the header and JPEG parts.
  const Received stream = receive(*a, server, 0.3);
  EXPECT_FALSE(stream.closed);
  EXPECT_EQ(stream.text.rfind("HTTP/1.0 200 OK\r\n", 0), 0U);
  EXPECT_NE(stream.text.find("Content-Type: image/jpeg"), std::string::npos);
}

TEST(MjpegServer, ASlotFreedByAViewerThatLeftIsTakenByTheNext) {
  MjpegServer server(0, 1);
  auto first = viewer(server.port());
  std::this_thread::sleep_for(50ms);
  server.accept();
  ASSERT_EQ(server.viewers(), 1U);
  first.reset();  // the viewer goes
  for (int i = 0; i < 100 && server.viewers() > 0; ++i) {
    std::this_thread::sleep_for(10ms);
    server.accept();
  }
  EXPECT_EQ(server.viewers(), 0U);
  auto next = viewer(server.port());
  std::this_thread::sleep_for(50ms);
  const Received got = receive(*next, server, 0.3);
  EXPECT_FALSE(got.closed);
  EXPECT_EQ(got.text.rfind("HTTP/1.0 200 OK\r\n", 0), 0U);
  EXPECT_EQ(server.refused(), 0U);
}

TEST(MjpegServer, ManyIdleViewersHoldAtMostTheLimit) {
  MjpegServer server(0, kMaxViewers);
  std::vector<std::unique_ptr<p3dx::ByteStream>> idle;
  for (std::size_t i = 0; i < 3 * kMaxViewers; ++i) {
    idle.push_back(viewer(server.port()));
    server.accept();  // the backlog is short: accept as they come
  }
  for (int i = 0; i < 20; ++i) {
    std::this_thread::sleep_for(5ms);
    server.accept();
  }
  EXPECT_EQ(server.viewers(), kMaxViewers);
  EXPECT_EQ(server.refused(), 2 * kMaxViewers);
}

}  // namespace
}  // namespace dcabot::serve
