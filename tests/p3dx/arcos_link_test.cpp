// Client <-> server over loopback TCP and socketpairs: handshake, motor
// safety, motion, watchdog, refusal of a second client, link loss, and the
// stop sequence.
#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <mutex>
#include <numbers>
#include <thread>

#include "dcabot/p3dx/arcos_client.hpp"
#include "dcabot/p3dx/arcos_server.hpp"
#include "served_robot.hpp"

namespace dcabot::p3dx {
namespace {

using namespace std::chrono_literals;

ClientOptions fast_client() {
  ClientOptions options;
  options.sync_timeout_s = 0.2;
  options.sync_attempts = 2;
  options.config_timeout_s = 0.5;
  options.motors_off_wait_s = 0.3;
  options.close_drain_s = 0.5;
  return options;
}

using testing::ServedRobot;

ServerOptions with_watchdog(double watchdog_s) {
  ServerOptions options;
  options.watchdog_s = watchdog_s;
  return options;
}

/// Every packet the far end of a socketpair has received so far.
std::vector<Packet> drain(ByteStream& far, double wait_s) {
  Decoder decoder(is_client_command_id);
  std::uint8_t buffer[512];
  for (;;) {
    std::size_t n = 0;
    try {
      n = far.read(buffer, wait_s);
    } catch (const LinkError&) {
      break;
    }
    if (n == 0) break;
    decoder.feed(std::span(buffer, n));
  }
  std::vector<Packet> packets;
  while (auto p = decoder.next()) packets.push_back(*p);
  return packets;
}

TEST(ArcosLink, HandshakeIdentifiesASimulatorAndLeavesTheMotorsOff) {
  ServedRobot robot;
  ArcosClient client(robot.connect(), fast_client());
  client.connect();
  ASSERT_TRUE(client.identity().has_value());
  EXPECT_EQ(client.identity()->robot_class, "Pioneer");
  EXPECT_EQ(client.identity()->subclass, "p3dx-sh");
  EXPECT_TRUE(client.simulator());
  client.service(0.35);  // SIPs arrive every 100 ms
  ASSERT_TRUE(client.latest_sip().has_value());
  EXPECT_FALSE(client.latest_sip()->flags & kFlagMotorsOn);
  EXPECT_TRUE(robot.commands().empty());  // nothing the robot would act on
  client.enable_motors();
  EXPECT_TRUE(robot.wait_last([](const ServedCommand& c) { return c.motors_enabled; }));
  client.service(0.25);
  EXPECT_TRUE(client.latest_sip()->flags & kFlagMotorsOn);
}

TEST(ArcosLink, MotorsStayOffWhenTheHandshakeFails) {
  auto [near, far] = stream_pair();
  std::thread robot([&far = *far] {
    // Echo SYNC0 and SYNC1 but never answer SYNC2.
    Decoder decoder(is_client_command_id);
    std::uint8_t buffer[256];
    for (int i = 0; i < 15; ++i) {
      const std::size_t n = far.read(buffer, 0.05);
      decoder.feed(std::span(buffer, n));
      while (auto p = decoder.next()) {
        if (p->id == cmd::sync0 || p->id == cmd::sync1) far.write(encode_packet(p->id));
        if (p->id == cmd::enable) ADD_FAILURE() << "ENABLE sent without a handshake";
      }
    }
  });
  ArcosClient client(std::move(near), fast_client());
  EXPECT_THROW(client.connect(), LinkError);
  robot.join();
  EXPECT_FALSE(client.connected());
}

TEST(ArcosLink, VelocityAndTurnRateReachTheServer) {
  ServedRobot robot;
  ArcosClient client(robot.connect(), fast_client());
  client.connect();
  client.enable_motors();
  client.set_motion(250, -20);
  client.service(0.2);
  EXPECT_TRUE(robot.wait_last([](const ServedCommand& c) {
    return std::abs(c.v_mps - 0.25) < 1e-9 &&
           std::abs(c.omega_radps + 20 * std::numbers::pi / 180) < 1e-9;
  }));
}

TEST(ArcosLink, SipsCarryPoseSonarAndLaser) {
  ServedRobot robot;
  ServedState state;
  state.x_m = 1.0;
  state.y_m = 2.0;
  state.heading_rad = std::numbers::pi / 2;
  state.left_mps = 0.1;
  state.right_mps = 0.2;
  state.sonar = {{3, 1234}};
  state.laser_mm.assign(181, 4000);
  state.laser_mm[90] = 777;
  robot.set_state(state);
  ArcosClient client(robot.connect(), fast_client());
  client.connect();
  client.request_laser();
  client.service(0.35);
  const auto sips = client.take_sips();
  ASSERT_FALSE(sips.empty());
  EXPECT_EQ(sips.front().x_raw, 1000);  // p3dx-sh: 1 mm per unit
  EXPECT_EQ(sips.front().y_raw, 2000);
  EXPECT_EQ(sips.front().th_raw, 1024);
  EXPECT_EQ(sips.front().right_vel_raw, 200);
  bool saw_sonar = false;
  for (const Sip& s : sips)
    saw_sonar = saw_sonar || (!s.sonar.empty() && s.sonar[0] == SonarReading{3, 1234});
  EXPECT_TRUE(saw_sonar);
  const auto scans = client.take_laser();
  ASSERT_FALSE(scans.empty());
  ASSERT_EQ(scans[0].range_mm.size(), 181U);
  EXPECT_EQ(scans[0].range_mm[90], 777);
}

TEST(ArcosLink, WatchdogStopsARobotThatHearsNothing) {
  ServedRobot robot(with_watchdog(0.3));
  {
    ArcosClient client(robot.connect(), fast_client());
    client.connect();
    client.enable_motors();
    client.set_motion(300, 0);
    client.service(0.1);
    ASSERT_TRUE(robot.wait_last([](const ServedCommand& c) { return c.v_mps > 0.29; }));
    std::this_thread::sleep_for(600ms);  // the client goes quiet but stays connected
    EXPECT_TRUE(
        robot.wait_last([](const ServedCommand& c) { return c.v_mps == 0 && c.motors_enabled; }));
  }
  EXPECT_EQ(robot.stats().watchdog_stops, 1U);
}

TEST(ArcosLink, ClientDestructorStopsDisablesAndCloses) {
  auto [near, far] = stream_pair();
  {
    ArcosClient client(std::move(near), fast_client());
    std::thread robot([&far = *far] {
      Decoder decoder(is_client_command_id);
      std::uint8_t buffer[256];
      for (int step = 0; step < 3;) {
        decoder.feed(std::span(buffer, far.read(buffer, 1.0)));
        while (auto p = decoder.next()) {
          if (p->id == step && step < 2) far.write(encode_packet(p->id));
          if (p->id == 2 && step == 2) far.write(encode_packet(encode_sync2_reply({})));
          if (p->id == step) ++step;
        }
      }
    });
    client.connect();  // no CONFIG reply: a real robot as far as it knows
    robot.join();
    EXPECT_FALSE(client.simulator());
    drain(*far, 0.05);
    client.set_motion(200, 0);
    client.service(0.05);
  }
  const auto packets = drain(*far, 0.2);
  ASSERT_GE(packets.size(), 5U);
  const auto tail = std::vector<Packet>(packets.end() - 5, packets.end());
  EXPECT_EQ(tail[0].id, cmd::stop);
  EXPECT_EQ(tail[1], (Packet{cmd::vel, {kArgPositive, 0, 0}}));
  EXPECT_EQ(tail[2], (Packet{cmd::rvel, {kArgPositive, 0, 0}}));
  EXPECT_EQ(encode_packet(tail[3]), build::enable(false));
  EXPECT_EQ(tail[4].id, cmd::close);
}

TEST(ArcosLink, StopSequenceIsConfirmedByTheRobot) {
  ServedRobot robot;
  ArcosClient client(robot.connect(), fast_client());
  client.connect();
  client.enable_motors();
  client.set_motion(300, 10);
  client.service(0.3);
  ASSERT_TRUE(robot.wait_last([](const ServedCommand& c) { return c.v_mps > 0.29; }));
  const CloseReport report = client.disconnect();
  EXPECT_TRUE(report.sent);
  // The server's SIPs come every 100 ms: one says motors off within the 0.3 s wait.
  EXPECT_TRUE(report.motors_off_s.has_value());
  // The server closes once it has read our FIN, after everything before it.
  EXPECT_TRUE(report.delivered);
  EXPECT_EQ(robot.last(), ServedCommand{});
  ASSERT_TRUE(robot.wait_sessions(1));
  const SessionReport session = robot.sessions().at(0);
  EXPECT_EQ(session.commands.at("ENABLE1"), 1U);
  EXPECT_EQ(session.commands.at("ENABLE0"), 1U);
  EXPECT_EQ(session.commands.at("STOP"), 1U);
  EXPECT_EQ(session.commands.at("CLOSE"), 1U);
  EXPECT_EQ(session.ended, "the client closed the link");
  EXPECT_EQ(&client.disconnect(), &client.close_report());  // idempotent
}

TEST(ArcosLink, StopSequenceOnASilentLinkIsBounded) {
  // A robot that went quiet but keeps the line open: no SIP can confirm
  // motors off and nobody closes; the sequence must still end promptly.
  auto [near, far] = stream_pair();
  ArcosClient client(std::move(near), fast_client());
  std::thread robot([&far = *far] {
    Decoder decoder(is_client_command_id);
    std::uint8_t buffer[256];
    for (int step = 0; step < 3;) {
      decoder.feed(std::span(buffer, far.read(buffer, 1.0)));
      while (auto p = decoder.next()) {
        if (p->id == step && step < 2) far.write(encode_packet(p->id));
        if (p->id == 2 && step == 2) far.write(encode_packet(encode_sync2_reply({})));
        if (p->id == step) ++step;
      }
    }
  });
  client.connect();
  robot.join();
  EXPECT_THROW(
      {
        for (int i = 0; i < 30; ++i) client.service(0.1);
      },
      LinkError);
  const auto start = std::chrono::steady_clock::now();
  const CloseReport report = client.disconnect();
  const double elapsed_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  EXPECT_TRUE(report.sent);
  EXPECT_FALSE(report.motors_off_s.has_value());
  EXPECT_FALSE(report.delivered);
  EXPECT_LT(elapsed_s, 0.6);  // 0.2 s drain; no 0.3 s wait for a SIP from a silent robot
  const auto packets = drain(*far, 0.1);
  ASSERT_GE(packets.size(), 2U);
  EXPECT_EQ(encode_packet(packets[packets.size() - 2]), build::enable(false));
  EXPECT_EQ(packets.back().id, cmd::close);
}

TEST(ArcosLink, ServerStopsTheRobotWhenTheClientGoes) {
  ServedRobot robot;
  {
    ArcosClient client(robot.connect(), fast_client());
    client.connect();
    client.enable_motors();
    client.set_motion(300, 10);
    client.service(0.1);
    ASSERT_TRUE(robot.wait_last([](const ServedCommand& c) { return c.v_mps > 0.29; }));
  }
  EXPECT_TRUE(robot.wait_last([](const ServedCommand& c) { return c == ServedCommand{}; }));
}

TEST(ArcosLink, SecondClientIsRefused) {
  ServedRobot robot;
  ArcosClient first(robot.connect(), fast_client());
  first.connect();
  auto second = robot.connect();
  std::uint8_t byte[8];
  EXPECT_THROW(second->read(byte, 1.0), LinkError);  // closed at once, no data
  first.service(0.15);
  EXPECT_TRUE(first.latest_sip().has_value());
  EXPECT_EQ(robot.stats().refused, 1U);
}

TEST(ArcosLink, LinkLossIsDetectedWithinASecond) {
  auto [near, far] = stream_pair();
  ArcosClient client(std::move(near), fast_client());
  std::thread robot([&far = *far] {
    Decoder decoder(is_client_command_id);
    std::uint8_t buffer[256];
    for (int step = 0; step < 3;) {
      decoder.feed(std::span(buffer, far.read(buffer, 1.0)));
      while (auto p = decoder.next()) {
        if (p->id == step && step < 2) far.write(encode_packet(p->id));
        if (p->id == 2 && step == 2) far.write(encode_packet(encode_sync2_reply({})));
        if (p->id == step) ++step;
      }
    }
  });
  client.connect();
  robot.join();
  // The robot now says nothing but keeps the line open.
  const auto start = std::chrono::steady_clock::now();
  EXPECT_THROW(
      {
        for (int i = 0; i < 30; ++i) client.service(0.1);
      },
      LinkError);
  const double elapsed_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  EXPECT_TRUE(client.link_lost());
  EXPECT_LT(elapsed_s, 1.5);
}

TEST(ArcosLink, ABusyCallerIsNotALostLink) {
  // SIPs that arrived while the caller was away (here 1.5 s, beyond the 1 s
  // link timeout) prove the robot is alive: service() must take them first.
  ServedRobot robot;
  ArcosClient client(robot.connect(), fast_client());
  client.connect();
  std::this_thread::sleep_for(1500ms);
  EXPECT_NO_THROW(client.service(0.05));
  EXPECT_FALSE(client.link_lost());
  EXPECT_FALSE(client.take_sips().empty());
}

TEST(ArcosLink, ServerCountsAndSkipsMalformedPackets) {
  ServedRobot robot;
  auto raw = robot.connect();
  Bytes junk{0x01, 0x02, 0xFA, 0xFB, 0x01};
  Bytes bad = build::vel(100);
  bad.back() ^= 0x5A;
  junk.insert(junk.end(), bad.begin(), bad.end());
  const Bytes unknown = encode_packet(0x99);
  junk.insert(junk.end(), unknown.begin(), unknown.end());
  raw->write(junk);
  raw->write(build::sync0());
  std::uint8_t buffer[16];
  std::size_t got = 0;
  for (int i = 0; i < 20 && got < 6; ++i) got += raw->read(std::span(buffer + got, 16 - got), 0.1);
  EXPECT_EQ(Bytes(buffer, buffer + 6), build::sync0());  // still answers after the junk
  raw.reset();
  std::this_thread::sleep_for(100ms);
  const ServerStats stats = robot.stats();
  EXPECT_EQ(stats.decode.bad_checksum, 1U);
  EXPECT_EQ(stats.decode.bad_length, 1U);
  EXPECT_EQ(stats.decode.unknown_id, 1U);
}

}  // namespace
}  // namespace dcabot::p3dx

namespace dcabot::p3dx {
namespace {

// Aria-style steering (behaviour aria_wander on a real robot): VEL and HEAD
// go out together, on change and refreshed, and the server hands both to the
// firmware's motion control as they arrived; RVEL replaces HEAD again.
TEST(ArcosLinkHeading, SetMotionHeadingSendsVelAndHeadToTheFirmware) {
  std::mutex mutex;
  std::vector<motion::Command> got;
  ServerOptions options;
  options.port = 0;
  ServerCallbacks callbacks;
  callbacks.motion = [&](const motion::Command& c) {
    std::lock_guard lock(mutex);
    got.push_back(c);
  };
  ArcosServer server(options, callbacks);
  std::atomic<bool> stop{false};
  std::thread thread([&] { server.run(stop); });
  {
    ArcosClient client(connect_tcp("127.0.0.1", server.port(), 1.0), ClientOptions{});
    client.connect();
    client.enable_motors();
    client.set_motion_heading(200, -30);
    client.service(0.7);  // once on change, once refreshed after 0.5 s
    client.set_motion(0, 0);
    client.service(0.1);
    client.disconnect();
  }
  stop = true;
  thread.join();
  std::lock_guard lock(mutex);
  const auto count = [&](motion::Command c) { return std::count(got.begin(), got.end(), c); };
  EXPECT_GE(count({motion::Op::vel, 200}), 2);
  EXPECT_GE(count({motion::Op::head, -30}), 2);
  EXPECT_GE(count({motion::Op::rvel, 0}), 1);
}

}  // namespace
}  // namespace dcabot::p3dx
