#include "dcabot/serve/serve.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <numbers>
#include <optional>

#include "dcabot/p3dx/arcos_server.hpp"
#include "dcabot/sim/sim_device.hpp"
#include "mjpeg.hpp"

namespace dcabot::serve {
namespace {

/// Firmware-style dead reckoning from the simulated encoders, starting at the
/// true start pose so the served odometry shares the pen frame.
class Odometer {
 public:
  Odometer(const config::BodySpec& body, const config::Pose2& start)
      : metres_per_tick_(std::numbers::pi * body.wheel_diameter_m / body.ticks_per_rev),
        wheel_base_m_(body.wheel_base_m),
        x_m_(start.x_m),
        y_m_(start.y_m),
        heading_rad_(start.heading_deg * std::numbers::pi / 180.0) {}

  void update(const robot::EncoderReading& enc, p3dx::ServedState& state) {
    if (previous_) {
      const double left_m =
          static_cast<double>(enc.left_ticks - previous_->left_ticks) * metres_per_tick_;
      const double right_m =
          static_cast<double>(enc.right_ticks - previous_->right_ticks) * metres_per_tick_;
      const double dt_s = enc.stamp_s - previous_->stamp_s;
      const double dth = (right_m - left_m) / wheel_base_m_;
      const double ds = (left_m + right_m) / 2.0;
      x_m_ += ds * std::cos(heading_rad_ + dth / 2.0);
      y_m_ += ds * std::sin(heading_rad_ + dth / 2.0);
      heading_rad_ += dth;
      if (dt_s > 0) {
        state.left_mps = left_m / dt_s;
        state.right_mps = right_m / dt_s;
      }
    }
    previous_ = enc;
    state.x_m = x_m_;
    state.y_m = y_m_;
    state.heading_rad = heading_rad_;
  }

 private:
  double metres_per_tick_, wheel_base_m_;
  double x_m_, y_m_, heading_rad_;
  std::optional<robot::EncoderReading> previous_;
};

void absorb(const robot::SensorFrame& frame, Odometer& odometer, p3dx::ServedState& state) {
  if (frame.encoders) odometer.update(*frame.encoders, state);
  state.stalled_left = state.stalled_right = frame.stalled;
  for (const robot::SonarEcho& echo : frame.sonar)
    state.sonar.push_back({echo.index, static_cast<int>(std::lround(echo.range_m * 1000.0))});
  if (frame.laser) {
    state.laser_mm.clear();
    for (float r : frame.laser->range_m)
      state.laser_mm.push_back(static_cast<int>(std::lround(r * 1000.0)));
  }
}

}  // namespace

void serve(const config::Config& config, const ServeOptions& options, const std::atomic<bool>& stop,
           const std::function<void(int, int)>& on_ready) {
  using Clock = std::chrono::steady_clock;
  sim::SimDevice sim(config, options.seed, sim::SimOptions{options.camera_port >= 0});
  Odometer odometer(config.robot.body, sim.true_pose());
  p3dx::ServedState pending;
  robot::DriveCommand command;
  p3dx::ServerCallbacks callbacks;
  callbacks.state = [&pending] {
    p3dx::ServedState out = pending;
    pending.sonar.clear();     // a SIP carries only readings new since the last one
    pending.laser_mm.clear();  // and each scan is sent once
    return out;
  };
  callbacks.command = [&command](const p3dx::ServedCommand& c) {
    command = {c.v_mps, c.omega_radps};
  };
  p3dx::ServerOptions server_options;
  server_options.port = options.arcos_port;
  server_options.wheel_base_m = config.robot.body.wheel_base_m;
  p3dx::ArcosServer server(server_options, callbacks);
  std::optional<MjpegServer> camera;
  if (options.camera_port >= 0) camera.emplace(options.camera_port);
  if (on_ready) on_ready(server.port(), camera ? camera->port() : -1);

  const auto period = std::chrono::duration_cast<Clock::duration>(
      std::chrono::duration<double>(1.0 / config.robot.controller.rate_hz));
  auto next_step = Clock::now();
  while (!stop.load()) {
    const double until_step_s = std::chrono::duration<double>(next_step - Clock::now()).count();
    server.poll(std::clamp(until_step_s, 0.0, 0.02));
    if (Clock::now() < next_step) continue;
    next_step += period;
    if (Clock::now() > next_step + period * 5) next_step = Clock::now();  // never race to catch up
    sim.write(command);
    const robot::SensorFrame frame = sim.read();
    absorb(frame, odometer, pending);
    if (camera && frame.camera) camera->publish(*frame.camera);
    if (camera) camera->accept();
  }
  sim.stop();
}

}  // namespace dcabot::serve
