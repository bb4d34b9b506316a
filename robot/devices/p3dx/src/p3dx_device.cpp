#include "dcabot/p3dx/p3dx_device.hpp"

#include <algorithm>
#include <cmath>
#include <csignal>
#include <numbers>
#include <thread>

#include "camera.hpp"
#include "lms200_reader.hpp"

namespace dcabot::p3dx {
namespace {

// The one piece of global state: a signal handler can reach nothing else.
volatile std::sig_atomic_t g_stop_signal = 0;

extern "C" void on_stop_signal(int /*signal*/) { g_stop_signal = 1; }

constexpr double kRadToDeg = 180.0 / std::numbers::pi;
constexpr int kMaxVelMmps = 2200;  // ARCOS absolute limits
constexpr int kMaxRotDegps = 500;

}  // namespace

void install_stop_signal_handlers() {
  struct sigaction action {};
  action.sa_handler = on_stop_signal;
  sigemptyset(&action.sa_mask);
  sigaction(SIGINT, &action, nullptr);
  sigaction(SIGTERM, &action, nullptr);
}

bool stop_signal_received() { return g_stop_signal != 0; }
void set_stop_signal_for_test(bool raised) { g_stop_signal = raised ? 1 : 0; }

P3dxDevice::P3dxDevice(const config::Config& config)
    : P3dxDevice(config, open_link(config.p3dx.port, config.p3dx.baud), [&config] {
        P3dxDeviceOptions options;
        options.client.serial = !parse_tcp_url(config.p3dx.port).has_value();
        options.client.start_baud = config.p3dx.baud;
        options.client.max_baud = config.p3dx.max_baud;
        return options;
      }()) {}

P3dxDevice::P3dxDevice(const config::Config& config, std::unique_ptr<ByteStream> link,
                       P3dxDeviceOptions options)
    : config_(config), options_(options) {
  if (options_.use_signal_flag) install_stop_signal_handlers();
  // The camera before the robot: opening a stream can take seconds, and the
  // motors must not be on while nobody services the link.
  if (!config_.p3dx.camera.empty()) camera_ = std::make_unique<Camera>(config_.p3dx.camera);
  client_ = std::make_unique<ArcosClient>(std::move(link), options_.client);
  client_->connect();
  try {
    const std::string& laser_port = config_.p3dx.laser_port;
    if (!client_->simulator() && !laser_port.empty() && laser_port != "arcos")
      lms_ = std::make_unique<Lms200Reader>(open_serial(laser_port, 9600), config_.p3dx.laser_baud);
  } catch (...) {
    safe_stop();  // motors are on by now: never leave them on after a failed start
    throw;
  }
  start_ = Clock::now();
  next_tick_ = start_;
}

P3dxDevice::~P3dxDevice() { safe_stop(); }

double P3dxDevice::now_s() const {
  return std::chrono::duration<double>(Clock::now() - start_).count();
}

void P3dxDevice::safe_stop() noexcept {
  stopped_ = true;
  if (client_) client_->disconnect();
}

void P3dxDevice::deactivate() noexcept { safe_stop(); }

robot::SensorFrame P3dxDevice::read() {
  if (stopped_) throw LinkError("the P3-DX device has been stopped");
  const double period_s = 1.0 / config_.robot.controller.rate_hz;
  next_tick_ +=
      std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(period_s));
  try {
    for (;;) {
      if (options_.use_signal_flag && stop_signal_received()) {
        safe_stop();
        throw StopRequested("stopped by signal");
      }
      const double left_s = std::chrono::duration<double>(next_tick_ - Clock::now()).count();
      client_->service(std::clamp(left_s, 0.0, 0.05));  // short slices: signals are seen quickly
      if (left_s <= 0.05) break;
    }
  } catch (const LinkError&) {
    safe_stop();
    throw;
  }
  if (Clock::now() > next_tick_ + std::chrono::milliseconds(500)) next_tick_ = Clock::now();
  robot::SensorFrame frame;
  frame.stamp_s = now_s();
  fill_from_sips(frame);
  fill_laser(frame);
  if (camera_) {
    if (auto image = camera_->take(frame.stamp_s)) frame.camera = std::move(*image);
  }
  return frame;
}

void P3dxDevice::fill_from_sips(robot::SensorFrame& frame) {
  const double wheel_base_m = config_.robot.body.wheel_base_m;
  const double sonar_max_m = config_.sensors.sonar.range_max_m;
  for (const Sip& sip : client_->take_sips()) {
    if (previous_sip_) {
      x_m_ += position_delta_mm(previous_sip_->x_mm, sip.x_mm) / 1000.0;
      y_m_ += position_delta_mm(previous_sip_->y_mm, sip.y_mm) / 1000.0;
    } else {
      x_m_ = sip.x_mm / 1000.0;
      y_m_ = sip.y_mm / 1000.0;
    }
    previous_sip_ = sip;
    robot::OdometryReading odo;
    odo.stamp_s = frame.stamp_s;
    odo.x_m = x_m_;
    odo.y_m = y_m_;
    odo.heading_rad = th_to_rad(sip.th);
    odo.v_mps = (sip.left_mmps + sip.right_mmps) / 2000.0;
    odo.omega_radps = (sip.right_mmps - sip.left_mmps) / 1000.0 / wheel_base_m;
    frame.odometry = odo;
    frame.stalled = (sip.stall_bumpers & (kStallLeft | kStallRight)) != 0;
    for (const SonarReading& r : sip.sonar) {
      const double range_m = r.range_mm / 1000.0;
      const bool no_echo = r.range_mm == 0 || range_m >= sonar_max_m;
      frame.sonar.push_back({frame.stamp_s, r.index, no_echo ? sonar_max_m : range_m});
    }
  }
}

void P3dxDevice::fill_laser(robot::SensorFrame& frame) {
  const double range_max_m = config_.sensors.laser.range_max_m;
  std::optional<std::vector<float>> ranges;
  if (lms_) ranges = lms_->poll();
  auto link_scans = client_->take_laser();
  if (!link_scans.empty()) {
    std::vector<float> metres;
    for (int mm : link_scans.back().range_mm) metres.push_back(static_cast<float>(mm / 1000.0));
    ranges = std::move(metres);
  }
  if (!ranges || ranges->size() < 2) return;
  robot::LaserScan scan;
  scan.stamp_s = frame.stamp_s;
  scan.range_max_m = range_max_m;
  scan.angle_min_rad = -std::numbers::pi / 2;
  scan.angle_increment_rad = std::numbers::pi / static_cast<double>(ranges->size() - 1);
  for (float& r : *ranges)
    if (r <= 0.0F || r > range_max_m) r = static_cast<float>(range_max_m);
  scan.range_m = std::move(*ranges);
  frame.laser = std::move(scan);
}

void P3dxDevice::write(const robot::DriveCommand& command) {
  if (stopped_) return;
  const int v = static_cast<int>(std::lround(command.v_mps * 1000.0));
  const int w = static_cast<int>(std::lround(command.omega_radps * kRadToDeg));
  client_->set_motion(std::clamp(v, -kMaxVelMmps, kMaxVelMmps),
                      std::clamp(w, -kMaxRotDegps, kMaxRotDegps));
}

}  // namespace dcabot::p3dx
