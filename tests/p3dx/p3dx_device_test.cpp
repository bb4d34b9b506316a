// P3dxDevice against the ARCOS server on loopback: the lifecycle (motors off
// until activate), units per model, and the stop sequence on every ending.
#include "dcabot/p3dx/p3dx_device.hpp"

#include <gtest/gtest.h>

#include <chrono>
#include <csignal>
#include <mutex>
#include <numbers>
#include <thread>

#include "dcabot/common/error.hpp"
#include "dcabot/common/stop.hpp"
#include "served_robot.hpp"

namespace dcabot::p3dx {
namespace {

using testing::ServedRobot;

ServedState moving_state() {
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
}

ServerOptions served_model(const char* name) {
  ServerOptions o;
  o.model = *find_robot_model(name);
  return o;
}

/// Collects the device's log lines.
struct Log {
  std::mutex mutex;
  std::vector<std::string> lines;
  bool contains(const std::string& text) {
    std::lock_guard lock(mutex);
    for (const auto& l : lines)
      if (l.find(text) != std::string::npos) return true;
    return false;
  }
};

P3dxDeviceOptions options(bool signals, Log* log = nullptr) {
  P3dxDeviceOptions o;
  o.client.sync_timeout_s = 0.2;
  o.use_signal_flag = signals;
  if (log) {
    o.log = [log](const std::string& line) {
      std::lock_guard lock(log->mutex);
      log->lines.push_back(line);
    };
  } else {
    o.log = [](const std::string&) {};
  }
  return o;
}

config::Config test_config(const std::string& model = "auto") {
  config::Config c;
  c.p3dx.camera = "";
  c.p3dx.laser_port = "arcos";
  c.p3dx.model = model;
  return c;
}

std::unique_ptr<P3dxDevice> make(ServedRobot& robot, const config::Config& c, bool signals = false,
                                 Log* log = nullptr) {
  return std::make_unique<P3dxDevice>(c, connect_tcp("127.0.0.1", robot.port(), 1.0),
                                      options(signals, log));
}

robot::SensorFrame read_until_laser(P3dxDevice& device) {
  robot::SensorFrame frame;
  for (int i = 0; i < 5 && !(frame.odometry && frame.laser); ++i) frame = device.read();
  return frame;
}

TEST(P3dxDevice, MotorsStayOffUntilActivate) {
  ServedRobot robot(ServerOptions{}, moving_state());
  auto device = make(robot, test_config());
  std::this_thread::sleep_for(std::chrono::milliseconds(300));
  EXPECT_FALSE(robot.last().motors_enabled);
  EXPECT_THROW(device->read(), std::logic_error);
  device->activate();
  EXPECT_TRUE(robot.wait_last([](const ServedCommand& c) { return c.motors_enabled; }));
}

TEST(P3dxDevice, FramesCarryOdometrySonarStallAndLaser) {
  ServedRobot robot(ServerOptions{}, moving_state());
  auto device = make(robot, test_config());
  device->activate();
  const robot::SensorFrame frame = read_until_laser(*device);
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
  EXPECT_EQ(device->model().name, "p3dx-sh");
  EXPECT_TRUE(device->model_from_robot());
}

TEST(P3dxDevice, UnitsFollowTheSync2Subclass) {
  // A p3dx reports 0.485 mm per position unit: read as mm, 0.5 m would be 1.03 m.
  for (const char* name : {"p3dx", "p2at", "amigo", "p2dx"}) {
    SCOPED_TRACE(name);
    ServedRobot robot(served_model(name), moving_state());
    auto device = make(robot, test_config());
    device->activate();
    const robot::SensorFrame frame = read_until_laser(*device);
    EXPECT_EQ(device->model().name, name);
    ASSERT_TRUE(frame.odometry.has_value());
    const double unit_m = device->model().dist_conv_mm / 1000;  // one unit of rounding
    EXPECT_NEAR(frame.odometry->x_m, 0.5, unit_m);
    EXPECT_NEAR(frame.odometry->y_m, 0.25, unit_m);
    EXPECT_NEAR(frame.odometry->v_mps, 0.2, device->model().vel_conv_mmps / 1000);
    ASSERT_GE(frame.sonar.size(), 2U);
    EXPECT_NEAR(frame.sonar[1].range_m, 0.8, device->model().range_conv_mm / 1000);
  }
}

TEST(P3dxDevice, ANamedModelOverridesTheSubclass) {
  ServedRobot robot(served_model("p3dx"), moving_state());  // sends 0.5 m as 1031 units
  Log log;
  auto device = make(robot, test_config("p3dx-sh"), false, &log);
  device->activate();
  const robot::SensorFrame frame = read_until_laser(*device);
  EXPECT_EQ(device->model().name, "p3dx-sh");
  EXPECT_FALSE(device->model_from_robot());
  ASSERT_TRUE(frame.odometry.has_value());
  EXPECT_NEAR(frame.odometry->x_m, 1.031, 1e-9);  // read as mm, as configured
  EXPECT_TRUE(log.contains("warning: the robot reports subclass 'p3dx', p3dx.model says p3dx-sh"));
}

TEST(P3dxDevice, ARobotOfAnotherShapeIsNamedInTheLog) {
  {
    ServedRobot robot(served_model("p3at"), moving_state());
    Log log;
    auto device = make(robot, test_config(), false, &log);
    EXPECT_TRUE(
        log.contains("warning: a p3at measures radius 500 mm, width 505 mm, length 626 "
                     "mm; robot.body says 250, 425, 511 mm"));
    EXPECT_TRUE(
        log.contains("warning: a p3at's laser sits 160 mm ahead of the centre; "
                     "sensors.laser.mount_x_m says 20 mm"));
  }
  ServedRobot robot(served_model("p3dx"), moving_state());
  Log log;
  auto device = make(robot, test_config(), false, &log);
  EXPECT_FALSE(log.contains("warning"));  // the default body is a P3-DX's
  EXPECT_TRUE(
      log.contains("model p3dx (from its SYNC2 subclass; 0.485 mm per position unit, 1 "
                   "mm/s per velocity unit, 1 mm per sonar unit)"));
}

TEST(P3dxDevice, AnUnknownSubclassWithAutoIsAnError) {
  ServerOptions options;
  options.model.name = "seekur";  // what a robot outside the table would say
  ServedRobot robot(options, moving_state());
  try {
    auto device = make(robot, test_config());
    FAIL() << "no error";
  } catch (const DeviceError& e) {
    EXPECT_EQ(std::string(e.what()),
              "p3dx.model is auto and the robot's SYNC2 subclass 'seekur' is not a model dcabot "
              "knows (known: p3dx, p3dx-sh, p3at, p3at-sh, p2dx, p2de, p2at, peoplebot-sh, "
              "amigo, amigo-sh, powerbot); set p3dx.model to the model whose units it uses");
  }
  ASSERT_TRUE(robot.wait_sessions(1));
  EXPECT_EQ(robot.sessions()[0].commands.count("ENABLE1"), 0U);
  EXPECT_EQ(robot.sessions()[0].commands.at("CLOSE"), 1U);  // the session was closed
}

TEST(P3dxDevice, AnUnknownConfiguredModelIsBadInputBeforeAnyLink) {
  config::Config c = test_config("p3dz");
  c.source_file = "/x/e.yaml";
  c.p3dx.port = "tcp://127.0.0.1:1";  // never reached: nothing listens there
  try {
    P3dxDevice device(c);
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()),
              "/x/e.yaml: p3dx.model: unknown robot model 'p3dz' (known: auto, p3dx, p3dx-sh, "
              "p3at, p3at-sh, p2dx, p2de, p2at, peoplebot-sh, amigo, amigo-sh, powerbot)");
  }
}

TEST(P3dxDevice, WriteDrivesAndDeactivateStops) {
  ServedRobot robot(ServerOptions{}, moving_state());
  Log log;
  auto device = make(robot, test_config(), false, &log);
  device->activate();
  device->write({0.2, 0.5});
  device->read();
  device->read();
  const ServedCommand moving = robot.last();
  EXPECT_TRUE(moving.motors_enabled);
  EXPECT_NEAR(moving.v_mps, 0.2, 1e-9);
  EXPECT_NEAR(moving.omega_radps, 29 * std::numbers::pi / 180, 1e-9);  // 0.5 rad/s = 28.6 deg/s
  device->deactivate();
  EXPECT_EQ(robot.last(), ServedCommand{});  // before deactivate() returned
  EXPECT_TRUE(device->client().close_report().delivered);
  EXPECT_TRUE(log.contains("stopped (the run ended): STOP, VEL 0, RVEL 0, ENABLE 0 (motors off"));
  device->deactivate();  // idempotent
  EXPECT_THROW(device->read(), LinkError);
}

TEST(P3dxDevice, EverySessionDeliversEnableZeroAndClose) {
  // 20 short runs; the server's own count shows each stop sequence processed.
  // SIPs every 10 ms keep the client's input busy: closing at once then resets
  // the link, and the server, failing its next SIP write, drops the session
  // before reading ENABLE 0 and CLOSE (1 to 5 sessions of 20 in 4 of 5 tries).
  ServerOptions fast_sips;
  fast_sips.sip_period_s = 0.01;
  ServedRobot robot(fast_sips, moving_state());
  constexpr std::size_t kSessions = 20;
  for (std::size_t i = 0; i < kSessions; ++i) {
    auto device = make(robot, test_config());
    device->activate();
    device->write({0.3, 0.2});
    device->read();
    device->read();
    device.reset();  // the destructor's stop is deactivate()'s
    ASSERT_TRUE(robot.wait_sessions(i + 1));
  }
  ASSERT_TRUE(robot.wait_sessions(kSessions));
  for (const SessionReport& s : robot.sessions()) {
    SCOPED_TRACE(s.session);
    EXPECT_EQ(s.commands.count("ENABLE0") ? s.commands.at("ENABLE0") : 0U, 1U);
    EXPECT_EQ(s.commands.count("CLOSE") ? s.commands.at("CLOSE") : 0U, 1U);
    EXPECT_GT(s.sips_sent, 0U);
  }
}

TEST(P3dxDevice, StopSignalEndsTheRunAndStopsTheRobot) {
  ServedRobot robot(ServerOptions{}, moving_state());
  auto device = make(robot, test_config(), true);
  device->activate();
  device->write({0.3, 0});
  device->read();
  set_stop_signal_for_test(true);
  const auto start = std::chrono::steady_clock::now();
  try {
    device->read();
    FAIL() << "no StopRequested";
  } catch (const StopRequested& e) {
    EXPECT_NE(std::string(e.what()).find("stopped by SIGTERM"), std::string::npos) << e.what();
  }
  const double stop_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  set_stop_signal_for_test(false);
  EXPECT_LT(stop_s, 1.0);  // the sequence is confirmed, not waited out
  EXPECT_FALSE(robot.last().motors_enabled);
  EXPECT_EQ(robot.last().v_mps, 0.0);
  ASSERT_TRUE(robot.wait_sessions(1));
  EXPECT_EQ(robot.sessions()[0].commands.at("CLOSE"), 1U);
}

// main's one handler (common/stop.hpp) records a signal only inside a scope:
// the device holds one from its set-up to its stop sequence.
TEST(P3dxDevice, SignalsAreTheDevicesFromConnectToDeactivate) {
  ASSERT_FALSE(stop_scope_open());
  ServedRobot robot(ServerOptions{}, moving_state());
  auto device = make(robot, test_config(), true);
  EXPECT_TRUE(stop_scope_open());  // a signal during the set-up is seen by activate()
  device->activate();
  device->deactivate();
  EXPECT_FALSE(stop_scope_open());  // after the stop, SIGTERM ends the process again
}

TEST(P3dxDevice, ASignalBeforeActivateKeepsTheMotorsOff) {
  ServedRobot robot(ServerOptions{}, moving_state());
  auto device = make(robot, test_config(), true);
  set_stop_signal_for_test(true);
  EXPECT_THROW(device->activate(), StopRequested);
  set_stop_signal_for_test(false);
  ASSERT_TRUE(robot.wait_sessions(1));
  EXPECT_EQ(robot.sessions()[0].commands.count("ENABLE1"), 0U);
}

TEST(P3dxDevice, LinkLossStopsAndNamesTheLink) {
  auto robot = std::make_unique<ServedRobot>(ServerOptions{}, moving_state());
  config::Config c = test_config();
  c.p3dx.port = "tcp://127.0.0.1:" + std::to_string(robot->port());
  auto device = make(*robot, c);
  device->activate();
  device->read();
  robot.reset();  // the server goes away mid-run
  try {
    for (int i = 0; i < 30; ++i) device->read();
    FAIL() << "no LinkError";
  } catch (const LinkError& e) {
    EXPECT_EQ(std::string(e.what()).rfind("ARCOS link " + c.p3dx.port + ": ", 0), 0U) << e.what();
  }
}

}  // namespace
}  // namespace dcabot::p3dx
