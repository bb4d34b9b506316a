// The ARCOS server's one slot after the handshake, on real loopback sockets:
// a client that goes silent (synced, open, or half-way through a packet) is
// closed after idle_timeout_s and the next client is served; one that keeps
// talking is not. And a listener out of descriptors backs off instead of
// spinning (issue 24, class 9).
#include <sys/resource.h>
#include <unistd.h>

#include <gtest/gtest.h>

#include <chrono>
#include <thread>

#include "dcabot/p3dx/arcos_server.hpp"
#include "served_robot.hpp"

namespace dcabot::p3dx {
namespace {

using testing::ServedRobot;
using namespace std::chrono_literals;
using Clock = std::chrono::steady_clock;

double since_s(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

ServerOptions idle_after(double idle_s) {
  ServerOptions options;
  options.watchdog_s = 0.2;
  options.idle_timeout_s = idle_s;
  return options;
}

/// Reads until the server closes the link (true) or wait_s passes (false).
bool closed_within(ByteStream& link, double wait_s) {
  const auto start = Clock::now();
  std::uint8_t buffer[512];
  while (since_s(start) < wait_s) {
    try {
      link.read(buffer, 0.02);
    } catch (const LinkError&) {
      return true;
    }
  }
  return false;
}

void handshake(ByteStream& link) {
  link.write(build::sync0());
  link.write(build::sync1());
  link.write(build::sync2());
}

/// The slot is free: a new client's SYNC0 is echoed.
bool answers_next_client(ServedRobot& robot) {
  auto link = robot.connect();
  link->write(build::sync0());
  Decoder decoder(is_robot_packet_id);
  std::uint8_t buffer[256];
  const auto start = Clock::now();
  while (since_s(start) < 1.0) {
    decoder.feed(std::span(buffer, link->read(buffer, 0.02)));
    if (auto p = decoder.next()) return p->id == cmd::sync0;
  }
  return false;
}

void expect_freed_after_silence(const std::function<void(ByteStream&)>& then_silent) {
  ServedRobot robot(idle_after(0.4));
  auto link = robot.connect();
  handshake(*link);
  then_silent(*link);
  const auto start = Clock::now();
  EXPECT_TRUE(closed_within(*link, 3.0));
  EXPECT_GT(since_s(start), 0.3);
  EXPECT_TRUE(answers_next_client(robot));
  ASSERT_TRUE(robot.wait_sessions(1));
  EXPECT_EQ(robot.sessions()[0].ended, "no packet for 0.4 s");
  EXPECT_EQ(robot.stats().idle_timeouts, 1U);
}

TEST(ArcosIdle, ASyncedClientThatGoesSilentIsClosed) {
  expect_freed_after_silence([](ByteStream&) {});
}

TEST(ArcosIdle, AnOpenClientThatGoesSilentIsClosedAfterTheWatchdogStop) {
  expect_freed_after_silence([](ByteStream& link) {
    link.write(build::open());
    link.write(build::enable(true));
    link.write(build::vel(200));
  });
}

TEST(ArcosIdle, HalfAPacketDoesNotHoldTheSlot) {
  expect_freed_after_silence([](ByteStream& link) {
    const Bytes vel = build::vel(200);
    link.write(Bytes(vel.begin(), vel.begin() + 3));  // header and length, no body
  });
}

TEST(ArcosIdle, GarbageThatNeverMakesAPacketDoesNotHoldTheSlot) {
  ServedRobot robot(idle_after(0.4));
  auto link = robot.connect();
  handshake(*link);
  link->write(build::open());
  const auto start = Clock::now();
  bool closed = false;
  while (!closed && since_s(start) < 3.0) {
    try {
      link->write(Bytes{0x55});  // a byte every 50 ms, never a frame
    } catch (const LinkError&) {
      closed = true;
    }
    closed = closed || closed_within(*link, 0.05);
  }
  EXPECT_TRUE(closed);
  EXPECT_TRUE(answers_next_client(robot));
}

TEST(ArcosIdle, AClientThatKeepsPulsingKeepsItsSession) {
  ServedRobot robot(idle_after(0.3));
  auto link = robot.connect();
  handshake(*link);
  link->write(build::open());
  for (int i = 0; i < 12; ++i) {  // 1.2 s, four times the idle timeout
    link->write(build::pulse());
    EXPECT_FALSE(closed_within(*link, 0.1));
  }
  EXPECT_TRUE(robot.sessions().empty());
  EXPECT_EQ(robot.stats().idle_timeouts, 0U);
}

TEST(TcpListener, OutOfDescriptorsItBacksOffAndAcceptsOnceThereAreSome) {
  TcpListener listener("127.0.0.1", 0);
  auto pending = connect_tcp("127.0.0.1", listener.port(), 1.0);
  rlimit saved{};
  ASSERT_EQ(getrlimit(RLIMIT_NOFILE, &saved), 0);
  const int lowest_free = dup(0);
  ASSERT_GE(lowest_free, 0);
  close(lowest_free);
  rlimit tight = saved;
  tight.rlim_cur = static_cast<rlim_t>(lowest_free);  // every descriptor below is taken
  ASSERT_EQ(setrlimit(RLIMIT_NOFILE, &tight), 0);
  int calls = 0;
  const auto start = Clock::now();
  while (since_s(start) < 0.3) {
    EXPECT_EQ(listener.accept(0.02), nullptr);
    ++calls;
  }
  setrlimit(RLIMIT_NOFILE, &saved);
  // Without the back-off each call returns at once (the listener stays
  // readable): thousands of failed accepts. With it: one per back-off step.
  EXPECT_GE(listener.accept_failures(), 1U);
  EXPECT_LE(listener.accept_failures(), 4U);
  EXPECT_LE(calls, 30);
  std::unique_ptr<FdStream> accepted;
  for (int i = 0; i < 100 && !accepted; ++i) accepted = listener.accept(0.02);
  EXPECT_NE(accepted, nullptr);  // the pending client, once descriptors are there
}

}  // namespace
}  // namespace dcabot::p3dx
