// P3dxDevice end to end against the ARCOS server on loopback.
#include "dcabot/p3dx/p3dx_device.hpp"

#include <gtest/gtest.h>

#include <atomic>
#include <mutex>
#include <numbers>
#include <thread>

#include "dcabot/p3dx/arcos_server.hpp"

namespace dcabot::p3dx {
namespace {

struct Served {
  std::mutex mutex;
  std::vector<ServedCommand> commands;
  std::atomic<bool> stop{false};
  std::unique_ptr<ArcosServer> server;
  std::thread thread;
  Served() {
    ServerOptions options;
    options.port = 0;
    ServerCallbacks callbacks;
    callbacks.state = [] {
      ServedState s;
      s.x_m = 0.5;
      s.y_m = 0.25;
      s.heading_rad = std::numbers::pi / 4;
      s.left_mps = 0.1;
      s.right_mps = 0.3;
      s.stalled_right = true;
      s.sonar = {{4, 0}, {3, 800}};  // 0 = no echo
      s.laser_mm.assign(181, 2500);
      return s;
    };
    callbacks.command = [this](const ServedCommand& c) {
      std::lock_guard lock(mutex);
      commands.push_back(c);
    };
    server = std::make_unique<ArcosServer>(options, callbacks);
    thread = std::thread([this] { server->run(stop); });
  }
  ~Served() {
    stop = true;
    thread.join();
  }
  ServedCommand last() {
    std::lock_guard lock(mutex);
    return commands.empty() ? ServedCommand{} : commands.back();
  }
};

P3dxDeviceOptions options(bool signals) {
  P3dxDeviceOptions o;
  o.client.sync_timeout_s = 0.2;
  o.use_signal_flag = signals;
  return o;
}

config::Config test_config() {
  config::Config c;
  c.p3dx.camera = "";
  c.p3dx.laser_port = "arcos";
  return c;
}

TEST(P3dxDevice, FramesCarryOdometrySonarStallAndLaser) {
  Served robot;
  P3dxDevice device(test_config(), connect_tcp("127.0.0.1", robot.server->port(), 1.0),
                    options(false));
  robot::SensorFrame frame;
  for (int i = 0; i < 4 && !(frame.odometry && frame.laser); ++i) frame = device.read();
  ASSERT_TRUE(frame.odometry.has_value());
  EXPECT_NEAR(frame.odometry->x_m, 0.5, 1e-9);
  EXPECT_NEAR(frame.odometry->y_m, 0.25, 1e-9);
  EXPECT_NEAR(frame.odometry->heading_rad, std::numbers::pi / 4, 1e-9);
  EXPECT_NEAR(frame.odometry->v_mps, 0.2, 1e-9);
  EXPECT_NEAR(frame.odometry->omega_radps, 0.2 / 0.357, 1e-9);
  EXPECT_TRUE(frame.stalled);
  ASSERT_GE(frame.sonar.size(), 2U);
  EXPECT_DOUBLE_EQ(frame.sonar[0].range_m, 5.0);  // no echo reads range_max
  EXPECT_DOUBLE_EQ(frame.sonar[1].range_m, 0.8);
  ASSERT_TRUE(frame.laser.has_value());
  EXPECT_EQ(frame.laser->range_m.size(), 181U);
  EXPECT_NEAR(frame.laser->angle_min_rad, -std::numbers::pi / 2, 1e-12);
  EXPECT_NEAR(frame.laser->angle_increment_rad, std::numbers::pi / 180, 1e-12);
  EXPECT_FLOAT_EQ(frame.laser->range_m[0], 2.5F);
}

TEST(P3dxDevice, WriteDrivesAndDestructionStops) {
  Served robot;
  {
    P3dxDevice device(test_config(), connect_tcp("127.0.0.1", robot.server->port(), 1.0),
                      options(false));
    device.write({0.2, 0.5});
    device.read();
    device.read();
    const ServedCommand moving = robot.last();
    EXPECT_TRUE(moving.motors_enabled);
    EXPECT_NEAR(moving.v_mps, 0.2, 1e-9);
    EXPECT_NEAR(moving.omega_radps, 29 * std::numbers::pi / 180, 1e-9);  // 0.5 rad/s = 28.6 deg/s
  }
  for (int i = 0; i < 100 && !(robot.last() == ServedCommand{}); ++i)
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  EXPECT_EQ(robot.last(), ServedCommand{});
}

TEST(P3dxDevice, StopSignalEndsTheRunAndStopsTheRobot) {
  Served robot;
  P3dxDevice device(test_config(), connect_tcp("127.0.0.1", robot.server->port(), 1.0),
                    options(true));
  device.write({0.3, 0});
  device.read();
  set_stop_signal_for_test(true);
  EXPECT_THROW(device.read(), StopRequested);
  set_stop_signal_for_test(false);
  for (int i = 0; i < 100 && robot.last().motors_enabled; ++i)
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  EXPECT_FALSE(robot.last().motors_enabled);
  EXPECT_EQ(robot.last().v_mps, 0.0);
}

}  // namespace
}  // namespace dcabot::p3dx
