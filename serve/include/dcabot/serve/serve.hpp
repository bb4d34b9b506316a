#pragma once
// Simulated P3-DX robots served in real time, one world (a sim::SimFleet):
// robot i's ArcosServer on arcos_port + i, as MobileSim does, and its camera
// as an MJPEG stream over HTTP on camera_port + i. 127.0.0.1 only. Robot 0
// starts at the scenario's start, the others where sim::spread_starts puts them.
#include <atomic>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "dcabot/common/schema.hpp"
#include "dcabot/config/spec.hpp"
#include "dcabot/p3dx/arcos_server.hpp"
#include "dcabot/robot_io/device.hpp"

namespace dcabot::serve {

/// The defaults here, the ranges in visit() (`dcabot serve`'s options come from them).
struct ServeOptions {
  int robots{1};                  ///< robots served in one world
  int arcos_port{8101};           ///< robot i on arcos_port + i; 0: a free run of ports
  int camera_port{8200};          ///< robot i's camera on camera_port + i; 0: free ports; -1: none
  std::size_t camera_viewers{8};  ///< MJPEG viewers at once; the next gets 503 and is closed
  /// World seed (sensor noise): robot 0's; robot i's is derive_seed(seed, "robot<i>").
  std::uint64_t seed{config::ExperimentSpec{}.seed};
  double status_period_s{1.0};  ///< simulated seconds between on_status calls
  /// The Pioneer model emulated (SYNC2 subclass, units of every SIP field).
  p3dx::RobotModel model{*p3dx::find_robot_model(p3dx::kDefaultServedModel)};
  bool ignore_laser_requests{false};  ///< --no-laser: a simulator whose laser never answers
};

template <class Archive>
void visit(Archive& a, ServeOptions& o) {
  a(o.arcos_port, "port",
    {.range = {0, 65535}, .help = "ARCOS TCP port on 127.0.0.1; robot i: port + i (0: any free)"});
  a(o.camera_port, "camera_port",
    {.range = {-1, 65535}, .help = "MJPEG camera port; robot i: port + i (0: any free; -1: none)"});
  a(o.robots, "robots", {.range = {1, 64}, .help = "robots served in one world"});
}

/// What the served world is doing, for logs and tests (the client never sees it).
struct ServeStatus {
  std::size_t robot{0};           ///< which robot (0 .. robots - 1)
  double t_s{0};                  ///< simulated time since the server started
  config::Pose2 true_pose{};      ///< ground truth in the pen frame
  robot::DriveCommand command{};  ///< the firmware's ramped drive (v, omega) now
  double v_mps{0};                ///< measured by the simulated encoders
  double omega_radps{0};          ///< measured by the simulated encoders
  bool client{false};             ///< an ARCOS client is connected
  p3dx::ServerStats stats{};
};

struct ServeCallbacks {
  /// Called once every robot listens, with robot 0's bound ports (camera -1 if none).
  std::function<void(int arcos_port, int camera_port)> on_ready;
  /// Called just before on_ready for each robot, in order, with its ports and start pose.
  std::function<void(std::size_t robot, int arcos_port, int camera_port, const config::Pose2&)>
      on_robot_ready;
  /// Called every status_period_s of simulated time, for each robot in order.
  std::function<void(const ServeStatus&)> on_status;
  /// Each ARCOS command as it is processed, and each session as it ends.
  std::function<void(std::size_t robot, std::uint64_t session, const std::string& name,
                     int argument)>
      on_command;
  std::function<void(std::size_t robot, const p3dx::SessionReport&)> on_session_end;
};

/// Throws InputError (`--port`, `--camera-port`, `--robots`) when the ARCOS
/// ports port .. port + robots - 1 and the camera ports overlap or pass 65535.
void check_ports(const ServeOptions& options);

/// Runs until `stop` is set; every robot is stopped first. Returns each
/// robot's final counters.
std::vector<p3dx::ServerStats> serve(const config::Config& config, const ServeOptions& options,
                                     const std::atomic<bool>& stop,
                                     const ServeCallbacks& callbacks);

}  // namespace dcabot::serve
