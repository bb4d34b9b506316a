// SensorWatch on its own (times given by hand), then P3dxDevice runs whose
// laser, sonar or camera stays silent: each fails with a message naming it,
// after the robot was stopped.
#include "sensor_watch.hpp"

#include <gtest/gtest.h>

#include <chrono>
#include <filesystem>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <thread>

#include "dcabot/p3dx/p3dx_device.hpp"
#include "served_robot.hpp"

namespace dcabot::p3dx {
namespace {

using testing::ServedRobot;

TEST(SensorWatch, NamesTheFirstSensorSilentBeyondTheTimeout) {
  SensorWatch watch(2.0);
  const int laser = watch.expect({"laser", "scan", "the laser was requested", "check it"});
  const int sonar = watch.expect({"sonar", "reading", "SONAR 1 was sent", ""});
  watch.start(10.0);
  watch.heard(sonar, 11.0);
  EXPECT_FALSE(watch.silent(12.0).has_value());  // exactly the timeout is still in time
  EXPECT_EQ(watch.silent(12.01),
            "laser: no scan for 2.0 s after the laser was requested; check it");
  watch.heard(laser, 12.5);
  EXPECT_FALSE(watch.silent(13.0).has_value());
  EXPECT_EQ(watch.silent(13.5),
            "sonar: no reading for 2.0 s (the last came 1.0 s after the start); SONAR 1 was sent");
  watch.heard(sonar, 13.5);
  EXPECT_EQ(watch.silent(14.6),
            "laser: no scan for 2.0 s (the last came 2.5 s after the start); the laser was "
            "requested; check it");
  watch.start(20.0);  // a new start forgets the old deliveries
  EXPECT_FALSE(watch.silent(21.9).has_value());
  EXPECT_TRUE(watch.silent(22.1).has_value());
}

ServedState talking_state() {
  ServedState s;
  s.sonar = {{3, 800}};
  s.laser_mm.assign(181, 2500);
  return s;
}

config::Config quick_config() {
  config::Config c;
  c.p3dx.camera = "";
  c.p3dx.laser_port = "arcos";
  c.p3dx.sensor_timeout_s = 0.5;
  return c;
}

P3dxDeviceOptions quiet() {
  P3dxDeviceOptions o;
  o.client.sync_timeout_s = 0.2;
  o.use_signal_flag = false;
  o.log = [](const std::string&) {};
  return o;
}

/// Reads until the device throws; returns the message and the seconds it took.
std::pair<std::string, double> run_until_error(P3dxDevice& device) {
  const auto start = std::chrono::steady_clock::now();
  device.activate();
  device.write({0.2, 0});
  try {
    for (int i = 0; i < 50; ++i) device.read();
  } catch (const DeviceError& e) {
    return {e.what(),
            std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count()};
  }
  return {"no DeviceError", 0};
}

void expect_stopped_and_closed(ServedRobot& robot) {
  EXPECT_FALSE(robot.last().motors_enabled);
  EXPECT_EQ(robot.last().v_mps, 0.0);
  ASSERT_TRUE(robot.wait_sessions(1));
  EXPECT_EQ(robot.sessions()[0].commands.at("ENABLE0"), 1U);
  EXPECT_EQ(robot.sessions()[0].commands.at("CLOSE"), 1U);
}

TEST(SilentSensor, ALaserThatNeverAnswersFailsTheRun) {
  ServerOptions options;
  options.ignore_laser_requests = true;
  ServedRobot robot(options, talking_state());
  P3dxDevice device(quick_config(), robot.connect(), quiet());
  const auto [message, took_s] = run_until_error(device);
  EXPECT_EQ(message,
            "laser: no scan for 0.5 s after the laser was requested over the ARCOS link (commands "
            "35-38); is the simulator running with --no-srisim-laser-compat (AMRISim) or "
            "--no-laser (dcabot serve)?");
  EXPECT_GT(took_s, 0.5);
  EXPECT_LT(took_s, 3.0);  // the timeout, not the 50-cycle loop, ended it
  expect_stopped_and_closed(robot);
}

TEST(SilentSensor, ALaserThatStopsMidRunFailsTheRun) {
  ServedRobot robot(ServerOptions{}, talking_state());
  P3dxDevice device(quick_config(), robot.connect(), quiet());
  device.activate();
  for (int i = 0; i < 4; ++i) device.read();
  ServedState no_laser = talking_state();
  no_laser.laser_mm.clear();
  robot.set_state(no_laser);
  std::string message = "no DeviceError";
  try {
    for (int i = 0; i < 30; ++i) device.read();
  } catch (const DeviceError& e) {
    message = e.what();
  }
  EXPECT_EQ(message.rfind("laser: no scan for 0.5 s (the last came ", 0), 0U) << message;
  EXPECT_NE(message.find("s after the start); the laser was requested over the ARCOS link"),
            std::string::npos)
      << message;
  expect_stopped_and_closed(robot);
}

TEST(SilentSensor, SipsWithoutSonarReadingsFailTheRun) {
  ServedState state = talking_state();
  state.sonar.clear();
  ServedRobot robot(ServerOptions{}, state);
  P3dxDevice device(quick_config(), robot.connect(), quiet());
  const auto [message, took_s] = run_until_error(device);
  EXPECT_EQ(message,
            "sonar: no reading for 0.5 s after SONAR 1 was sent; do the robot's SIPs carry sonar "
            "readings (sonar arrays on)?");
  expect_stopped_and_closed(robot);
}

TEST(SilentSensor, ACameraThatStopsDeliveringFailsTheRun) {
  // A three-frame image sequence: the camera delivers, then falls silent.
  const auto dir =
      std::filesystem::temp_directory_path() /
      ("dcabot_silent_camera_" + std::to_string(::testing::UnitTest::GetInstance()->random_seed()));
  std::filesystem::create_directories(dir);
  for (int i = 0; i < 3; ++i)
    cv::imwrite((dir / ("frame_0" + std::to_string(i) + ".png")).string(),
                cv::Mat(24, 32, CV_8UC3, cv::Scalar(10, 20, 30 * i)));
  config::Config c = quick_config();
  c.p3dx.camera = (dir / "frame_%02d.png").string();
  ServedRobot robot(ServerOptions{}, talking_state());
  P3dxDevice device(c, robot.connect(), quiet());
  const auto [message, took_s] = run_until_error(device);
  EXPECT_EQ(message.rfind("camera: no frame for 0.5 s (the last came ", 0), 0U) << message;
  EXPECT_NE(message.find("; the camera source " + c.p3dx.camera + " was opened"), std::string::npos)
      << message;
  expect_stopped_and_closed(robot);
  std::filesystem::remove_all(dir);
}

TEST(SilentSensor, ARealRobotCannotGiveTheLaserOverTheLink) {
  ServerOptions options;
  options.config.serial = "R1234";  // not a simulator
  ServedRobot robot(options, talking_state());
  try {
    P3dxDevice device(quick_config(), robot.connect(), quiet());
    FAIL() << "no DeviceError";
  } catch (const DeviceError& e) {
    EXPECT_EQ(std::string(e.what()),
              "laser: p3dx.laser_port is \"arcos\" (the laser over the ARCOS link), but the robot "
              "is not a simulator (its CONFIG serial is 'R1234'); set p3dx.laser_port to the "
              "LMS200's serial port");
  }
  ASSERT_TRUE(robot.wait_sessions(1));
  EXPECT_EQ(robot.sessions()[0].commands.count("ENABLE1"), 0U);
}

}  // namespace
}  // namespace dcabot::p3dx
