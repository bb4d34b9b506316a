#include "dcabot/serve/serve.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <optional>

#include "dcabot/robot_io/wheel_odometry.hpp"
#include "dcabot/sim/sim_device.hpp"
#include "mjpeg.hpp"

namespace dcabot::serve {
namespace {

/// Firmware-style dead reckoning from the simulated encoders (WheelOdometry,
/// started at the true start pose so the served odometry shares the pen frame).
void absorb(const robot::SensorFrame& frame, robot::WheelOdometry& odometer,
            p3dx::ServedState& state) {
  if (frame.encoders) {
    odometer.update(*frame.encoders);
    state.x_m = odometer.x_m();
    state.y_m = odometer.y_m();
    state.heading_rad = odometer.heading_rad();
    state.left_mps = odometer.left_mps();
    state.right_mps = odometer.right_mps();
  }
  state.stalled_left = state.stalled_right = frame.stalled;
  for (const robot::SonarEcho& echo : frame.sonar)
    state.sonar.push_back({echo.index, static_cast<int>(std::lround(echo.range_m * 1000.0))});
  if (frame.laser) {
    state.laser_mm.clear();
    for (float r : frame.laser->range_m)
      state.laser_mm.push_back(static_cast<int>(std::lround(r * 1000.0)));
  }
}

ServeStatus status_of(const sim::SimDevice& sim, const robot::DriveCommand& command,
                      const p3dx::ServedState& state, const p3dx::ArcosServer& server,
                      double wheel_base_m) {
  ServeStatus status;
  status.t_s = sim.time_s();
  status.true_pose = sim.true_pose();
  status.command = command;
  status.v_mps = (state.left_mps + state.right_mps) / 2.0;
  status.omega_radps = (state.right_mps - state.left_mps) / wheel_base_m;
  status.client = server.has_client();
  status.stats = server.stats();
  return status;
}

}  // namespace

p3dx::ServerStats serve(const config::Config& config, const ServeOptions& options,
                        const std::atomic<bool>& stop, const ServeCallbacks& callbacks) {
  using Clock = std::chrono::steady_clock;
  const double wheel_base_m = config.robot.body.wheel_base_m;
  sim::SimDevice sim(config, options.seed, sim::SimOptions{options.camera_port >= 0});
  robot::WheelOdometry odometer(config.robot.body, sim.true_pose());
  p3dx::ServedState pending;
  p3dx::ServerCallbacks server_callbacks;
  server_callbacks.state = [&pending] {
    p3dx::ServedState out = pending;
    pending.sonar.clear();     // a SIP carries only readings new since the last one
    pending.laser_mm.clear();  // and each scan is sent once
    return out;
  };
  // Every motion command goes to the simulated firmware (HEAD, MOVE, SETA, ...).
  server_callbacks.motion = [&sim](const motion::Command& c) { sim.arcos(c); };
  server_callbacks.processed = callbacks.on_command;
  server_callbacks.session_ended = callbacks.on_session_end;
  p3dx::ServerOptions server_options;
  server_options.port = options.arcos_port;
  server_options.wheel_base_m = wheel_base_m;
  server_options.model = options.model;
  server_options.ignore_laser_requests = options.ignore_laser_requests;
  p3dx::ArcosServer server(server_options, server_callbacks);
  std::optional<MjpegServer> camera;
  if (options.camera_port >= 0) camera.emplace(options.camera_port, options.camera_viewers);
  if (callbacks.on_ready) callbacks.on_ready(server.port(), camera ? camera->port() : -1);

  const double period_s = 1.0 / config.robot.controller.rate_hz;
  const auto period =
      std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(period_s));
  double next_status_s = options.status_period_s;
  auto next_step = Clock::now();
  while (!stop.load()) {
    const double until_step_s = std::chrono::duration<double>(next_step - Clock::now()).count();
    server.poll(std::clamp(until_step_s, 0.0, 0.02));
    if (Clock::now() < next_step) continue;
    next_step += period;
    if (Clock::now() > next_step + period * 5) next_step = Clock::now();  // never race to catch up
    const robot::SensorFrame frame = sim.read();
    absorb(frame, odometer, pending);
    if (camera && frame.camera) camera->publish(*frame.camera);
    if (camera) camera->accept();
    if (callbacks.on_status && sim.time_s() + 1e-9 >= next_status_s) {
      const motion::Drive drive = sim.firmware().drive();
      callbacks.on_status(
          status_of(sim, {drive.v_mps, drive.omega_radps}, pending, server, wheel_base_m));
      next_status_s += options.status_period_s;
    }
  }
  sim.deactivate();  // leave the served robot standing, as a real one would be left
  return server.stats();
}

}  // namespace dcabot::serve
