#pragma once
// robot::Device for a real Pioneer (or anything speaking ARCOS, such as
// `dcabot serve`). The only place in dcabot that reads a clock: read() is
// paced by the wall clock at the control period.
//
// Lifecycle: the constructor connects and configures (camera, handshake,
// CONFIG, baud, sonar, laser; motors off); activate() turns the motors on and
// starts the sensor clocks; read()/write() once per cycle; deactivate() runs
// the stop sequence (ArcosClient::disconnect); the destructor closes the links.
#include <chrono>
#include <functional>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>

#include "dcabot/config/spec.hpp"
#include "dcabot/p3dx/arcos_client.hpp"
#include "dcabot/p3dx/robot_model.hpp"
#include "dcabot/robot_io/device.hpp"

namespace dcabot::p3dx {

class Camera;
class Lms200Reader;
class SensorWatch;
class StopSignals;

/// SIGINT or SIGTERM arrived; the device has already stopped the robot.
class StopRequested : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// The device cannot go on: a sensor fell silent, or the robot is a model
/// dcabot does not know. The robot has been stopped; the run fails (exit 1).
class DeviceError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Whether SIGINT or SIGTERM arrived while a device's handlers were installed.
bool stop_signal_received();
/// For tests: raise (as SIGTERM would) or clear the flag.
void set_stop_signal_for_test(bool raised);

struct P3dxDeviceOptions {
  ClientOptions client{};
  /// Honour SIGINT/SIGTERM: handlers from the constructor until the stop sequence.
  bool use_signal_flag{true};
  /// Receives the device's log lines (connection, model, stop); empty: "p3dx: ..." on stderr.
  std::function<void(const std::string& line)> log;
};

/// What the device checks in config.p3dx before it opens anything (today an
/// unknown p3dx.model): InputError at the key's file:line:column.
void check_p3dx_config(const config::Config& config);

class P3dxDevice : public robot::Device {
 public:
  /// Opens the links named in config.p3dx, connects and configures; motors
  /// stay off. Throws InputError (an unknown p3dx.model, before any link is
  /// opened), LinkError or DeviceError.
  explicit P3dxDevice(const config::Config& config);
  /// Over an already open link (tests, or a caller-made stream).
  P3dxDevice(const config::Config& config, std::unique_ptr<ByteStream> link,
             P3dxDeviceOptions options);
  ~P3dxDevice() override;
  P3dxDevice(const P3dxDevice&) = delete;
  P3dxDevice& operator=(const P3dxDevice&) = delete;

  /// Motors on; each sensor has p3dx.sensor_timeout_s from now to deliver.
  /// Throws StopRequested (a signal came during the set-up: motors stay off).
  void activate() override;
  /// Throws LinkError (link lost), DeviceError (a silent sensor) or
  /// StopRequested, each after the stop sequence has gone out.
  robot::SensorFrame read() override;
  void write(const robot::DriveCommand& command) override;
  /// The stop sequence; idempotent, never throws.
  void deactivate() noexcept override;

  /// The model whose units the SIPs are read in.
  const RobotModel& model() const { return *model_; }
  /// True if model() came from the robot's SYNC2 subclass (p3dx.model: auto).
  bool model_from_robot() const { return model_from_robot_; }
  const ArcosClient& client() const { return *client_; }

 private:
  using Clock = std::chrono::steady_clock;
  config::Config config_;
  P3dxDeviceOptions options_;
  std::unique_ptr<StopSignals> signals_;
  std::unique_ptr<Camera> camera_;
  std::unique_ptr<ArcosClient> client_;
  std::unique_ptr<Lms200Reader> lms_;
  std::unique_ptr<SensorWatch> watch_;
  const RobotModel* model_{nullptr};
  bool model_from_robot_{false};
  int laser_sensor_{-1}, sonar_sensor_{-1}, camera_sensor_{-1};
  bool active_{false};
  bool stopped_{false};
  Clock::time_point start_;
  Clock::time_point next_tick_;
  // Odometry unwrapped from the 15-bit SIP fields.
  std::optional<Sip> previous_sip_;
  double x_m_{0}, y_m_{0};

  void pick_model(const RobotModel* configured);
  void compare_geometry() const;
  void set_up_laser();
  double now_s() const;
  void service_until_tick();
  void fill_from_sips(robot::SensorFrame& frame);
  void fill_laser(robot::SensorFrame& frame);
  void check_sensors(const robot::SensorFrame& frame);
  void stop_robot(const std::string& why) noexcept;
  void log(const std::string& line) const;
};

}  // namespace dcabot::p3dx
