#pragma once
// The simulated P3-DX served in real time: an ArcosServer fed by a SimDevice,
// and the simulated camera as an MJPEG stream over HTTP. 127.0.0.1 only.
#include <atomic>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <string>

#include "dcabot/common/schema.hpp"
#include "dcabot/config/spec.hpp"
#include "dcabot/p3dx/arcos_server.hpp"
#include "dcabot/robot_io/device.hpp"

namespace dcabot::serve {

/// The defaults here, the ranges in visit() (`dcabot serve`'s options come from them).
struct ServeOptions {
  int arcos_port{8101};           ///< 0 picks a free port
  int camera_port{8102};          ///< 0 picks a free port; -1 = no camera stream
  std::size_t camera_viewers{8};  ///< MJPEG viewers at once; the next gets 503 and is closed
  std::uint64_t seed{config::ExperimentSpec{}.seed};  ///< world seed (sensor noise)
  double status_period_s{1.0};  ///< simulated seconds between on_status calls
  /// The Pioneer model emulated (SYNC2 subclass, units of every SIP field).
  p3dx::RobotModel model{*p3dx::find_robot_model(p3dx::kDefaultServedModel)};
  bool ignore_laser_requests{false};  ///< --no-laser: a simulator whose laser never answers
};

template <class Archive>
void visit(Archive& a, ServeOptions& o) {
  a(o.arcos_port, "port",
    {.range = {0, 65535}, .help = "ARCOS TCP port on 127.0.0.1 (0: any free)"});
  a(o.camera_port, "camera_port",
    {.range = {-1, 65535}, .help = "MJPEG camera port (0: any free; -1: none)"});
}

/// What the served world is doing, for logs and tests (the client never sees it).
struct ServeStatus {
  double t_s{0};                  ///< simulated time since the server started
  config::Pose2 true_pose{};      ///< ground truth in the pen frame
  robot::DriveCommand command{};  ///< the firmware's ramped drive (v, omega) now
  double v_mps{0};                ///< measured by the simulated encoders
  double omega_radps{0};          ///< measured by the simulated encoders
  bool client{false};             ///< an ARCOS client is connected
  p3dx::ServerStats stats{};
};

struct ServeCallbacks {
  /// Called once listening, with the bound ports (camera -1 if none).
  std::function<void(int arcos_port, int camera_port)> on_ready;
  /// Called every status_period_s of simulated time.
  std::function<void(const ServeStatus&)> on_status;
  /// Each ARCOS command as it is processed, and each session as it ends.
  std::function<void(std::uint64_t session, const std::string& name, int argument)> on_command;
  std::function<void(const p3dx::SessionReport&)> on_session_end;
};

/// Runs until `stop` is set; the robot is stopped first. Returns the final counters.
p3dx::ServerStats serve(const config::Config& config, const ServeOptions& options,
                        const std::atomic<bool>& stop, const ServeCallbacks& callbacks);

}  // namespace dcabot::serve
