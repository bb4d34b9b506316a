#include "dcabot/serve/serve.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "dcabot/common/error.hpp"
#include "dcabot/common/rng.hpp"
#include "dcabot/robot_io/wheel_odometry.hpp"
#include "dcabot/sim/sim_fleet.hpp"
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

ServeStatus status_of(const sim::SimFleet& fleet, std::size_t robot, const p3dx::ServedState& state,
                      const p3dx::ArcosServer& server, double wheel_base_m) {
  ServeStatus status;
  status.robot = robot;
  status.t_s = fleet.time_s();
  status.true_pose = fleet.true_pose(robot);
  const motion::Drive drive = fleet.firmware(robot).drive();
  status.command = {drive.v_mps, drive.omega_radps};
  status.v_mps = (state.left_mps + state.right_mps) / 2.0;
  status.omega_radps = (state.right_mps - state.left_mps) / wheel_base_m;
  status.client = server.has_client();
  status.stats = server.stats();
  return status;
}

/// One served robot: its ARCOS server, camera stream, served odometry and state.
struct Link {
  Link(const config::BodySpec& body, const config::Pose2& start) : odometer(body, start) {}
  robot::WheelOdometry odometer;
  p3dx::ServedState pending;
  std::unique_ptr<p3dx::ArcosServer> server;
  std::optional<MjpegServer> camera;
};

std::vector<sim::Member> members_of(const config::Config& config, const ServeOptions& options,
                                    const std::vector<config::Pose2>& starts) {
  std::vector<sim::Member> members;
  for (std::size_t i = 0; i < starts.size(); ++i) {
    const std::string name = "robot" + std::to_string(i);
    // Robot 0 keeps the one-robot seed: `serve` alone serves what it always did.
    const std::uint64_t seed = i == 0 ? options.seed : derive_seed(options.seed, name);
    members.push_back({&config, seed, starts[i], name});
  }
  return members;
}

/// ARCOS servers on port + i; port 0: the first free port P for robot 0 such
/// that P + 1, ... are free too (a few tries).
void open_servers(std::vector<std::unique_ptr<Link>>& links, sim::SimFleet& fleet,
                  const ServeOptions& options, double wheel_base_m,
                  const ServeCallbacks& callbacks) {
  constexpr int kTries = 20;
  for (int attempt = 0;; ++attempt) {
    try {
      int base = options.arcos_port;
      for (std::size_t i = 0; i < links.size(); ++i) {
        Link& link = *links[i];
        p3dx::ServerCallbacks c;
        c.state = [&link] {
          p3dx::ServedState out = link.pending;
          link.pending.sonar.clear();     // a SIP carries only readings new since the last one
          link.pending.laser_mm.clear();  // and each scan is sent once
          return out;
        };
        // Every motion command goes to the simulated firmware (HEAD, MOVE, SETA, ...).
        c.motion = [&fleet, i](const motion::Command& command) { fleet.arcos(i, command); };
        if (callbacks.on_command)
          c.processed = [&callbacks, i](std::uint64_t session, const std::string& name, int arg) {
            callbacks.on_command(i, session, name, arg);
          };
        if (callbacks.on_session_end)
          c.session_ended = [&callbacks, i](const p3dx::SessionReport& r) {
            callbacks.on_session_end(i, r);
          };
        p3dx::ServerOptions o;
        o.port = i == 0 ? base : base + static_cast<int>(i);
        o.wheel_base_m = wheel_base_m;
        o.model = options.model;
        o.ignore_laser_requests = options.ignore_laser_requests;
        link.server = std::make_unique<p3dx::ArcosServer>(o, c);
        if (i == 0) base = link.server->port();
      }
      return;
    } catch (const p3dx::LinkError&) {
      for (auto& link : links) link->server.reset();
      if (options.arcos_port != 0 || attempt + 1 >= kTries) throw;
    }
  }
}

}  // namespace

void check_ports(const ServeOptions& options) {
  const int n = options.robots;
  if (n < 1) throw InputError("--robots: " + std::to_string(n) + " is not a number of robots");
  const auto last = [n](int first) { return first + n - 1; };
  if (options.arcos_port > 0 && last(options.arcos_port) > 65535)
    throw InputError("--port: " + std::to_string(options.arcos_port) + " + " + std::to_string(n) +
                     " robots passes port 65535");
  if (options.camera_port > 0 && last(options.camera_port) > 65535)
    throw InputError("--camera-port: " + std::to_string(options.camera_port) + " + " +
                     std::to_string(n) + " robots passes port 65535");
  if (options.arcos_port > 0 && options.camera_port > 0 &&
      options.arcos_port <= last(options.camera_port) &&
      options.camera_port <= last(options.arcos_port))
    throw InputError("--camera-port: the camera ports " + std::to_string(options.camera_port) +
                     ".." + std::to_string(last(options.camera_port)) +
                     " overlap the ARCOS ports " + std::to_string(options.arcos_port) + ".." +
                     std::to_string(last(options.arcos_port)) + " (robot i uses port + i)");
}

std::vector<p3dx::ServerStats> serve(const config::Config& config, const ServeOptions& options,
                                     const std::atomic<bool>& stop,
                                     const ServeCallbacks& callbacks) {
  using Clock = std::chrono::steady_clock;
  check_ports(options);
  const double wheel_base_m = config.robot.body.wheel_base_m;
  const std::size_t n = static_cast<std::size_t>(options.robots);
  const std::vector<config::Pose2> starts =
      sim::spread_starts(config.scenario, config.robot.body.radius_m, n);
  sim::SimFleet fleet(config, members_of(config, options, starts),
                      sim::SimOptions{options.camera_port >= 0});
  std::vector<std::unique_ptr<Link>> links;
  for (std::size_t i = 0; i < n; ++i)
    links.push_back(std::make_unique<Link>(config.robot.body, fleet.true_pose(i)));
  open_servers(links, fleet, options, wheel_base_m, callbacks);
  for (std::size_t i = 0; i < n; ++i) {
    Link& link = *links[i];
    if (options.camera_port >= 0) {
      const int port = options.camera_port == 0 ? 0 : options.camera_port + static_cast<int>(i);
      link.camera.emplace(port, options.camera_viewers);
    }
    if (callbacks.on_robot_ready)
      callbacks.on_robot_ready(i, link.server->port(), link.camera ? link.camera->port() : -1,
                               starts[i]);
  }
  if (callbacks.on_ready)
    callbacks.on_ready(links[0]->server->port(), links[0]->camera ? links[0]->camera->port() : -1);

  const double period_s = 1.0 / config.robot.controller.rate_hz;
  const auto period =
      std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(period_s));
  double next_status_s = options.status_period_s;
  auto next_step = Clock::now();
  while (!stop.load()) {
    const double until_step_s = std::chrono::duration<double>(next_step - Clock::now()).count();
    // Each server waits its share of the time left, so all are heard within 20 ms.
    const double wait_s = std::clamp(until_step_s, 0.0, 0.02) / double(n);
    for (auto& link : links) link->server->poll(wait_s);
    if (Clock::now() < next_step) continue;
    next_step += period;
    if (Clock::now() > next_step + period * 5) next_step = Clock::now();  // never race to catch up
    for (std::size_t i = 0; i < n; ++i) {  // one lockstep cycle: every robot's frame
      Link& link = *links[i];
      const robot::SensorFrame frame = fleet.read(i);
      absorb(frame, link.odometer, link.pending);
      if (link.camera && frame.camera) link.camera->publish(*frame.camera);
      if (link.camera) link.camera->accept();
    }
    if (callbacks.on_status && fleet.time_s() + 1e-9 >= next_status_s) {
      for (std::size_t i = 0; i < n; ++i)
        callbacks.on_status(
            status_of(fleet, i, links[i]->pending, *links[i]->server, wheel_base_m));
      next_status_s += options.status_period_s;
    }
  }
  // Leave the served robots standing, as real ones would be left.
  for (std::size_t i = 0; i < n; ++i) fleet.deactivate(i);
  std::vector<p3dx::ServerStats> stats;
  for (const auto& link : links) stats.push_back(link->server->stats());
  return stats;
}

}  // namespace dcabot::serve
