#pragma once
// robot::Device for a real Pioneer 3-DX (or anything speaking ARCOS, such as
// `dcabot serve`). The only place in dcabot that reads a clock: read() is
// paced by the wall clock at the control period.
#include <atomic>
#include <chrono>
#include <memory>
#include <optional>
#include <stdexcept>

#include "dcabot/config/spec.hpp"
#include "dcabot/p3dx/arcos_client.hpp"
#include "dcabot/robot_io/device.hpp"

namespace dcabot::p3dx {

class Camera;
class Lms200Reader;

/// SIGINT or SIGTERM arrived; the device has already stopped the robot.
class StopRequested : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Installs SIGINT/SIGTERM handlers that only set a flag (async-signal-safe).
void install_stop_signal_handlers();
bool stop_signal_received();
/// For tests: raise or clear the flag as a signal would.
void set_stop_signal_for_test(bool raised);

struct P3dxDeviceOptions {
  ClientOptions client{};
  bool use_signal_flag{true};  ///< honour SIGINT/SIGTERM
};

class P3dxDevice : public robot::Device {
 public:
  /// Opens the links named in config.p3dx and connects. Throws LinkError.
  explicit P3dxDevice(const config::Config& config);
  /// Over an already open link (tests, or a caller-made stream).
  P3dxDevice(const config::Config& config, std::unique_ptr<ByteStream> link,
             P3dxDeviceOptions options);
  ~P3dxDevice() override;
  P3dxDevice(const P3dxDevice&) = delete;
  P3dxDevice& operator=(const P3dxDevice&) = delete;

  robot::SensorFrame read() override;
  void write(const robot::DriveCommand& command) override;
  void deactivate() noexcept override;
  const ArcosClient& client() const { return *client_; }

 private:
  using Clock = std::chrono::steady_clock;
  config::Config config_;
  P3dxDeviceOptions options_;
  std::unique_ptr<ArcosClient> client_;
  std::unique_ptr<Lms200Reader> lms_;
  std::unique_ptr<Camera> camera_;
  Clock::time_point start_;
  Clock::time_point next_tick_;
  bool stopped_{false};
  // Odometry unwrapped from the 15-bit SIP fields.
  std::optional<Sip> previous_sip_;
  double x_m_{0}, y_m_{0};

  double now_s() const;
  void fill_from_sips(robot::SensorFrame& frame);
  void fill_laser(robot::SensorFrame& frame);
  void safe_stop() noexcept;
};

}  // namespace dcabot::p3dx
