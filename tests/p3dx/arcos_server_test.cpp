// ArcosServer on its own: the emulated model's units in every SIP field, the
// sync timeout, the count of every command processed, ignored laser requests.
#include "dcabot/p3dx/arcos_server.hpp"

#include <gtest/gtest.h>

#include <chrono>
#include <numbers>
#include <thread>

#include "served_robot.hpp"

namespace dcabot::p3dx {
namespace {

using testing::ServedRobot;
using namespace std::chrono_literals;

/// A raw client that does the handshake by hand and collects what comes back.
class RawClient {
 public:
  explicit RawClient(ServedRobot& robot) : link_(robot.connect()) {}
  void send(const Bytes& bytes) { link_->write(bytes); }
  void handshake() {
    send(build::sync0());
    send(build::sync1());
    send(build::sync2());
  }
  /// Packets received within wait_s (stops early at EOF).
  std::vector<Packet> receive(double wait_s) {
    const auto deadline = std::chrono::steady_clock::now() +
                          std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                              std::chrono::duration<double>(wait_s));
    std::uint8_t buffer[512];
    while (std::chrono::steady_clock::now() < deadline) {
      try {
        decoder_.feed(std::span(buffer, link_->read(buffer, 0.02)));
      } catch (const LinkError&) {
        closed_ = true;
        break;
      }
    }
    std::vector<Packet> packets;
    while (auto p = decoder_.next()) packets.push_back(*p);
    return packets;
  }
  bool closed() const { return closed_; }

 private:
  std::unique_ptr<ByteStream> link_;
  Decoder decoder_{is_robot_packet_id};
  bool closed_{false};
};

ServerOptions model_options(const char* model) {
  ServerOptions options;
  options.model = *find_robot_model(model);
  return options;
}

TEST(ArcosServer, SipFieldsAreInTheEmulatedModelsUnits) {
  ServedState state;
  state.x_m = 1.0;
  state.y_m = -0.5;
  state.heading_rad = std::numbers::pi / 2;
  state.left_mps = 0.3;
  state.right_mps = 0.6154;
  state.sonar = {{2, 268}};
  ServedRobot robot(model_options("amigo"), state);  // 0.5083 mm, 0.6154 mm/s per unit
  RawClient client(robot);
  client.handshake();
  client.send(build::open());
  std::optional<Sync2Reply> who;
  std::optional<Sip> sip;
  for (const Packet& p : client.receive(0.35)) {
    if (auto r = decode_sync2_reply(p)) who = r;
    if (auto s = decode_sip(p); s && !sip) sip = s;
  }
  ASSERT_TRUE(who.has_value());
  EXPECT_EQ(who->subclass, "amigo");
  ASSERT_TRUE(sip.has_value());
  EXPECT_EQ(sip->x_raw, 1967);          // 1000 / 0.5083 = 1967.3
  EXPECT_EQ(sip->y_raw, 0x8000 - 984);  // -500 / 0.5083 = -983.7, wrapped to 15 bits
  EXPECT_EQ(sip->th_raw, 1024);
  EXPECT_EQ(sip->left_vel_raw, 487);  // 300 / 0.6154 = 487.49
  EXPECT_EQ(sip->right_vel_raw, 1000);
  ASSERT_EQ(sip->sonar.size(), 1U);
  EXPECT_EQ(sip->sonar[0], (SonarReading{2, 268}));  // amigo sonar: 1 mm per unit
}

TEST(ArcosServer, SonarRangesUseRangeConvFactor) {
  ServedState state;
  state.sonar = {{5, 268}, {6, 0}};
  ServedRobot robot(model_options("p2dx"), state);  // 0.268 mm per sonar unit
  RawClient client(robot);
  client.handshake();
  client.send(build::open());
  std::optional<Sip> sip;
  for (const Packet& p : client.receive(0.25))
    if (auto s = decode_sip(p); s && !sip) sip = s;
  ASSERT_TRUE(sip.has_value());
  ASSERT_EQ(sip->sonar.size(), 2U);
  EXPECT_EQ(sip->sonar[0], (SonarReading{5, 1000}));
  EXPECT_EQ(sip->sonar[1], (SonarReading{6, 0}));  // no echo stays 0
}

TEST(ArcosServer, Vel2UsesTheModelsDivisor) {
  ServerOptions options = model_options("p3dx-sh");
  options.model.vel2_divisor_mmps = 10;  // a made-up model, to see the divisor used
  ServedRobot robot(options);
  RawClient client(robot);
  client.handshake();
  client.send(build::open());
  client.send(build::enable(true));
  client.send(build::vel2(-100, 200, 10));
  EXPECT_TRUE(robot.wait_last([](const ServedCommand& c) {
    return std::abs(c.v_mps - 0.05) < 1e-9 && std::abs(c.omega_radps - 0.3 / 0.357) < 1e-9;
  }));
}

TEST(ArcosServer, ASilentConnectionIsClosedAfterTheSyncTimeout) {
  ServerOptions options;
  options.sync_timeout_s = 0.3;
  ServedRobot robot(options);
  RawClient silent(robot);
  const auto start = std::chrono::steady_clock::now();
  EXPECT_TRUE(silent.receive(2.0).empty());
  EXPECT_TRUE(silent.closed());
  const double held_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  EXPECT_GT(held_s, 0.25);
  EXPECT_LT(held_s, 1.9);  // closed by the timeout, not held until receive() gave up
  // The slot is free again: a real client gets its handshake answered.
  RawClient next(robot);
  next.handshake();
  bool answered = false;
  for (const Packet& p : next.receive(0.2)) answered = answered || decode_sync2_reply(p);
  EXPECT_TRUE(answered);
  ASSERT_TRUE(robot.wait_sessions(1));
  EXPECT_EQ(robot.sessions()[0].ended, "no sync within 0.3 s");
  const ServerStats stats = robot.stats();
  EXPECT_EQ(stats.sync_timeouts, 1U);
  EXPECT_EQ(stats.sessions, 2U);
}

TEST(ArcosServer, CountsEveryCommandPerSessionAndInTotal) {
  ServedRobot robot;
  for (int session = 0; session < 2; ++session) {
    RawClient client(robot);
    client.handshake();
    client.send(build::open());
    client.send(build::enable(true));
    for (int i = 0; i < 3; ++i) client.send(build::vel(100 * i));
    client.send(build::enable(false));
    client.send(build::close());
    client.receive(0.1);
  }
  ASSERT_TRUE(robot.wait_sessions(2));
  const SessionReport first = robot.sessions()[0];
  EXPECT_EQ(first.session, 1U);
  const CommandCounts expected{{"SYNC0", 1}, {"SYNC1", 1},   {"SYNC2", 1},   {"OPEN", 1},
                               {"VEL", 3},   {"ENABLE1", 1}, {"ENABLE0", 1}, {"CLOSE", 1}};
  EXPECT_EQ(first.commands, expected);
  const ServerStats stats = robot.stats();
  for (const auto& [name, n] : expected) EXPECT_EQ(stats.commands.at(name), 2 * n) << name;
}

TEST(ArcosServer, IgnoresLaserRequestsWhenToldTo) {
  ServedState state;
  state.laser_mm.assign(181, 1500);
  for (bool ignore : {false, true}) {
    ServerOptions options;
    options.ignore_laser_requests = ignore;
    ServedRobot robot(options, state);
    RawClient client(robot);
    client.handshake();
    client.send(build::open());
    client.send(build::laser_enable_old(1));
    int laser_packets = 0;
    for (const Packet& p : client.receive(0.35)) laser_packets += decode_laser(p) ? 1 : 0;
    EXPECT_EQ(laser_packets > 0, !ignore) << "ignore " << ignore;
    client.send(build::close());
    client.receive(0.05);
    EXPECT_EQ(robot.stats().commands.at("SIM_LASER_ENABLE"), 1U);  // processed either way
  }
}

}  // namespace
}  // namespace dcabot::p3dx
