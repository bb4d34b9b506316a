#include "dcabot/p3dx/p3dx_device.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "camera.hpp"
#include "dcabot/common/error.hpp"
#include "dcabot/common/units.hpp"
#include "dcabot/config/locations.hpp"
#include "dcabot/motion/arcos_motion.hpp"
#include "lms200_reader.hpp"
#include "sensor_watch.hpp"
#include "stop_signals.hpp"

namespace dcabot::p3dx {
namespace {

constexpr int kMaxVelMmps = 2200;  // ARCOS absolute limits
constexpr int kMaxRotDegps = 500;

/// printf-style number for messages ("%g" by default: 0.485, 1).
std::string num(double value, const char* format = "%g") {
  char text[32];
  std::snprintf(text, sizeof text, format, value);
  return text;
}

/// p3dx.model's row, nullptr for "auto"; an unknown name is bad input.
const RobotModel* configured_model(const config::Config& c) {
  if (c.p3dx.model == "auto") return nullptr;
  if (const RobotModel* model = find_robot_model(c.p3dx.model)) return model;
  throw config::located_error(
      c, "p3dx.model",
      "unknown robot model '" + c.p3dx.model + "' (known: auto, " + robot_model_names() + ")");
}

}  // namespace

void check_p3dx_config(const config::Config& config) { configured_model(config); }

namespace {

std::unique_ptr<ByteStream> open_configured_link(const config::Config& c) {
  configured_model(c);  // bad input fails before anything is opened
  return open_link(c.p3dx.port, c.p3dx.baud);
}

P3dxDeviceOptions options_for(const config::Config& c) {
  P3dxDeviceOptions options;
  options.client.serial = !parse_tcp_url(c.p3dx.port).has_value();
  options.client.start_baud = c.p3dx.baud;
  options.client.max_baud = c.p3dx.max_baud;
  return options;
}

std::string describe(const CloseReport& r) {
  if (!r.sent) return "the link was gone before the stop sequence was written";
  std::string out = "STOP, VEL 0, RVEL 0, ENABLE 0 ";
  out += r.motors_off_s
             ? "(motors off in the robot's SIP after " + num(*r.motors_off_s, "%.2f") + " s)"
             : std::string("(no SIP confirmed motors off)");
  out += r.delivered ? ", CLOSE (delivered: the link drained in " + num(r.close_s, "%.2f") + " s)"
                     : ", CLOSE (not confirmed within " + num(r.close_s, "%.2f") + " s)";
  return out;
}

}  // namespace

P3dxDevice::P3dxDevice(const config::Config& config)
    : P3dxDevice(config, open_configured_link(config), options_for(config)) {}

P3dxDevice::P3dxDevice(const config::Config& config, std::unique_ptr<ByteStream> link,
                       P3dxDeviceOptions options)
    : config_(config), options_(std::move(options)) {
  const RobotModel* configured = configured_model(config_);
  if (options_.use_signal_flag) signals_ = std::make_unique<StopSignals>();
  watch_ = std::make_unique<SensorWatch>(config_.p3dx.sensor_timeout_s);
  // The camera before the robot: opening a stream can take seconds.
  if (!config_.p3dx.camera.empty()) {
    camera_ = std::make_unique<Camera>(config_.p3dx.camera);
    camera_sensor_ = watch_->expect({"camera", "frame",
                                     "the camera source " + config_.p3dx.camera + " was opened",
                                     "is the source still delivering (p3dx.camera)?"});
  }
  client_ = std::make_unique<ArcosClient>(std::move(link), options_.client);
  client_->connect();  // on a throw from here on, ~ArcosClient closes the session
  pick_model(configured);
  compare_geometry();
  set_up_laser();
  sonar_sensor_ = watch_->expect({"sonar", "reading", "SONAR 1 was sent",
                                  "do the robot's SIPs carry sonar readings (sonar arrays on)?"});
  const Sync2Reply& who = *client_->identity();
  log("connected to " + config_.p3dx.port + ": \"" + who.name + "\" " + who.robot_class + " " +
      who.subclass + (client_->simulator() ? " (a simulator: CONFIG serial SIM)" : "") +
      "; model " + std::string(model_->name) +
      (model_from_robot_ ? " (from its SYNC2 subclass; " : " (p3dx.model; ") +
      num(model_->dist_conv_mm) + " mm per position unit, " + num(model_->vel_conv_mmps) +
      " mm/s per velocity unit, " + num(model_->range_conv_mm) + " mm per sonar unit); laser " +
      (lms_ ? "LMS200 on " + config_.p3dx.laser_port : std::string("over ARCOS")) + "; camera " +
      (camera_ ? config_.p3dx.camera : std::string("none")) + "; motors off until the run starts");
}

P3dxDevice::~P3dxDevice() { stop_robot("closing the device"); }

void P3dxDevice::pick_model(const RobotModel* configured) {
  const std::string& subclass = client_->identity()->subclass;
  const RobotModel* reported = find_robot_model(subclass);
  model_from_robot_ = configured == nullptr;
  if (configured != nullptr) {
    model_ = configured;
    if (reported != configured)
      log("warning: the robot reports subclass '" + subclass + "', p3dx.model says " +
          std::string(configured->name) + ": its SIPs are read in " +
          std::string(configured->name) + " units");
    return;
  }
  if (reported == nullptr)
    throw DeviceError("p3dx.model is auto and the robot's SYNC2 subclass '" + subclass +
                      "' is not a model dcabot knows (known: " + robot_model_names() +
                      "); set p3dx.model to the model whose units it uses");
  model_ = reported;
}

void P3dxDevice::compare_geometry() const {
  // The controller plans with robot.body and sensors.*; say so when the robot is another shape.
  const RobotModel& m = *model_;
  const config::BodySpec& b = config_.robot.body;
  const auto off = [](double model_mm, double config_m, double tolerance_mm) {
    return std::abs(model_mm - config_m * 1000.0) > tolerance_mm;
  };
  if (off(m.radius_mm, b.radius_m, 5) || off(m.width_mm, b.width_m, 5) ||
      off(m.length_mm, b.length_m, 5))
    log("warning: a " + std::string(m.name) + " measures radius " + num(m.radius_mm) +
        " mm, width " + num(m.width_mm) + " mm, length " + num(m.length_mm) +
        " mm; robot.body says " + num(b.radius_m * 1000) + ", " + num(b.width_m * 1000) + ", " +
        num(b.length_m * 1000) + " mm, and the controller uses robot.body");
  const auto sonars = static_cast<int>(config_.sensors.sonar.transducers.size());
  if (m.sonar_count != sonars)
    log("warning: a " + std::string(m.name) + " has " + std::to_string(m.sonar_count) +
        " sonars; sensors.sonar.transducers lists " + std::to_string(sonars));
  if (off(m.laser_x_mm, config_.sensors.laser.mount_x_m, 10))
    log("warning: a " + std::string(m.name) + "'s laser sits " + num(m.laser_x_mm) +
        " mm ahead of the centre; sensors.laser.mount_x_m says " +
        num(config_.sensors.laser.mount_x_m * 1000) + " mm");
}

void P3dxDevice::set_up_laser() {
  const std::string& port = config_.p3dx.laser_port;
  const bool over_link = port.empty() || port == "arcos";
  if (client_->simulator()) {
    client_->request_laser();  // a simulator's laser always comes over the link
    laser_sensor_ = watch_->expect(
        {"laser", "scan", "the laser was requested over the ARCOS link (commands 35-38)",
         "is the simulator running with --no-srisim-laser-compat (AMRISim) or --no-laser "
         "(dcabot serve)?"});
  } else if (over_link) {
    const std::string serial =
        client_->config() ? "'" + client_->config()->serial + "'" : "missing: no CONFIG reply";
    throw DeviceError("laser: p3dx.laser_port is \"" + port +
                      "\" (the laser over the ARCOS link), but the robot is not a simulator (its "
                      "CONFIG serial is " +
                      serial + "); set p3dx.laser_port to the LMS200's serial port");
  } else {
    lms_ = std::make_unique<Lms200Reader>(open_serial(port, 9600), config_.p3dx.laser_baud);
    laser_sensor_ = watch_->expect({"laser", "scan",
                                    "continuous output was requested from the LMS200 on " + port +
                                        " at " + std::to_string(config_.p3dx.laser_baud) + " baud",
                                    "is it powered, and is p3dx.laser_baud a rate it accepts?"});
  }
}

double P3dxDevice::now_s() const {
  return std::chrono::duration<double>(Clock::now() - start_).count();
}

void P3dxDevice::log(const std::string& line) const {
  if (options_.log) {
    options_.log(line);
  } else {
    std::fprintf(stderr, "p3dx: %s\n", line.c_str());
  }
}

void P3dxDevice::stop_robot(const std::string& why) noexcept {
  if (stopped_ || !client_) return;
  stopped_ = true;
  const CloseReport& report = client_->disconnect();
  // The robot is stopped: a signal from now on is the caller's (by default it ends the process).
  signals_.reset();
  try {
    log("stopped (" + why + "): " + describe(report));
  } catch (...) {  // a log sink that throws must not turn a stop into a crash
  }
}

void P3dxDevice::activate() {
  if (active_) return;
  if (stopped_) throw LinkError("the P3-DX device has been stopped");
  if (options_.use_signal_flag && stop_signal() != 0) {
    stop_robot(std::string(stop_signal_name(stop_signal())) + " before the run started");
    throw StopRequested(std::string("stopped by ") + stop_signal_name(stop_signal()) +
                        " before the motors were enabled");
  }
  try {
    client_->service(0.0);  // what arrived during the set-up counts as heard
    client_->enable_motors();
  } catch (const LinkError& e) {
    stop_robot("link lost");
    throw LinkError("ARCOS link " + config_.p3dx.port + ": " + e.what());
  }
  start_ = Clock::now();
  next_tick_ = start_;
  watch_->start(0.0);
  active_ = true;
  log("motors on");
}

void P3dxDevice::deactivate() noexcept { stop_robot("the run ended"); }

void P3dxDevice::service_until_tick() {
  const double period_s = 1.0 / config_.robot.controller.rate_hz;
  next_tick_ +=
      std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(period_s));
  try {
    for (;;) {
      if (options_.use_signal_flag && stop_signal() != 0) {
        const char* name = stop_signal_name(stop_signal());
        stop_robot(name);
        throw StopRequested(std::string("stopped by ") + name + " at " + num(now_s(), "%.1f") +
                            " s: the robot was stopped and its ARCOS session closed");
      }
      const double left_s = std::chrono::duration<double>(next_tick_ - Clock::now()).count();
      client_->service(std::clamp(left_s, 0.0, 0.05));  // short slices: signals are seen quickly
      if (left_s <= 0.05) break;
    }
  } catch (const LinkError& e) {
    stop_robot("link lost");
    throw LinkError("ARCOS link " + config_.p3dx.port + ": " + e.what());
  }
  if (Clock::now() > next_tick_ + std::chrono::milliseconds(500)) next_tick_ = Clock::now();
}

robot::SensorFrame P3dxDevice::read() {
  if (stopped_) throw LinkError("the P3-DX device has been stopped");
  if (!active_) throw std::logic_error("P3dxDevice::read() before activate()");
  service_until_tick();
  robot::SensorFrame frame;
  frame.stamp_s = now_s();
  fill_from_sips(frame);
  fill_laser(frame);
  if (camera_) {
    if (auto image = camera_->take(frame.stamp_s)) frame.camera = std::move(*image);
  }
  check_sensors(frame);
  return frame;
}

void P3dxDevice::check_sensors(const robot::SensorFrame& frame) {
  if (frame.laser) watch_->heard(laser_sensor_, frame.stamp_s);
  if (!frame.sonar.empty()) watch_->heard(sonar_sensor_, frame.stamp_s);
  if (frame.camera) watch_->heard(camera_sensor_, frame.stamp_s);
  if (auto silent = watch_->silent(frame.stamp_s)) {
    stop_robot(silent->substr(0, silent->find(':')) + " silent");
    throw DeviceError(*silent);
  }
}

void P3dxDevice::fill_from_sips(robot::SensorFrame& frame) {
  const RobotModel& m = *model_;
  const double wheel_base_m = config_.robot.body.wheel_base_m;
  const double sonar_max_m = config_.sensors.sonar.range_max_m;
  for (const Sip& sip : client_->take_sips()) {
    if (previous_sip_) {
      x_m_ += m.position_delta_m(previous_sip_->x_raw, sip.x_raw);
      y_m_ += m.position_delta_m(previous_sip_->y_raw, sip.y_raw);
    } else {
      x_m_ = m.position_delta_m(0, sip.x_raw);  // the 15-bit field read as signed
      y_m_ = m.position_delta_m(0, sip.y_raw);
    }
    previous_sip_ = sip;
    robot::OdometryReading odo;
    odo.stamp_s = frame.stamp_s;
    odo.x_m = x_m_;
    odo.y_m = y_m_;
    odo.heading_rad = m.heading_rad(sip.th_raw);
    const double left_mps = m.velocity_mps(sip.left_vel_raw);
    const double right_mps = m.velocity_mps(sip.right_vel_raw);
    odo.v_mps = (left_mps + right_mps) / 2.0;
    odo.omega_radps = (right_mps - left_mps) / wheel_base_m;
    frame.odometry = odo;
    frame.stalled = (sip.stall_bumpers & (kStallLeft | kStallRight)) != 0;
    frame.front_bumpers = (sip.stall_bumpers >> 9) & 0x7FU;  // bits 9-15
    frame.rear_bumpers = (sip.stall_bumpers >> 1) & 0x7FU;   // bits 1-7
    for (const SonarReading& r : sip.sonar) {
      const double range_m = m.range_mm(r.range_raw) / 1000.0;
      const bool no_echo = r.range_raw == 0 || range_m >= sonar_max_m;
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
  scan.angle_min_rad = -deg_to_rad(90.0);
  scan.angle_increment_rad = deg_to_rad(180.0) / static_cast<double>(ranges->size() - 1);
  for (float& r : *ranges)
    if (r <= 0.0F || r > range_max_m) r = static_cast<float>(range_max_m);
  scan.range_m = std::move(*ranges);
  frame.laser = std::move(scan);
}

void P3dxDevice::write(const robot::DriveCommand& command) {
  if (stopped_ || !active_) return;
  const int v = static_cast<int>(std::lround(command.v_mps * 1000.0));
  const int w = static_cast<int>(std::lround(rad_to_deg(command.omega_radps)));
  const auto& sip = client_->latest_sip();
  if (command.firmware && command.heading_change_deg && sip) {
    // The firmware holds the heading: HEAD in the robot's own odometry frame (the SIP's).
    const double now_rad = model_->heading_rad(sip->th_raw);
    client_->set_motion_heading(std::clamp(v, -kMaxVelMmps, kMaxVelMmps),
                                motion::heading_setpoint_deg(now_rad, *command.heading_change_deg));
    return;
  }
  client_->set_motion(std::clamp(v, -kMaxVelMmps, kMaxVelMmps),
                      std::clamp(w, -kMaxRotDegps, kMaxRotDegps));
}

}  // namespace dcabot::p3dx
