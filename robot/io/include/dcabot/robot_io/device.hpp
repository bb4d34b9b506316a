#pragma once
// The boundary between the controller and a robot (simulated or real). Only
// plain, timestamped value structs cross it: no Bullet, OpenGL or protocol
// type. Time comes from the frame; only a real backend reads a clock.
#include <cstdint>
#include <optional>
#include <vector>

#include "dcabot/config/scenario.hpp"

namespace dcabot::robot {

/// Cumulative wheel encoder counts since the device started.
struct EncoderReading {
  double stamp_s{0};
  std::int64_t left_ticks{0};
  std::int64_t right_ticks{0};
};

/// Pose integrated by the robot's own firmware (the P3-DX's SIP), device frame.
struct OdometryReading {
  double stamp_s{0};
  double x_m{0};
  double y_m{0};
  double heading_rad{0};
  double v_mps{0};        ///< measured translational velocity
  double omega_radps{0};  ///< measured rotational velocity
};

/// One planar laser scan; beam i points at angle_min_rad + i * angle_increment_rad
/// (robot frame, counter-clockwise positive). A beam with no echo reads range_max_m.
struct LaserScan {
  double stamp_s{0};
  double angle_min_rad{0};
  double angle_increment_rad{0};
  double range_max_m{0};
  std::vector<float> range_m;
};

/// One sonar echo; transducer geometry is in the configuration (SonarSpec).
/// A transducer that heard nothing reports range_max.
struct SonarEcho {
  double stamp_s{0};
  int index{0};
  double range_m{0};
};

/// RGB8, row-major, top row first.
struct CameraImage {
  double stamp_s{0};
  int width_px{0};
  int height_px{0};
  std::vector<std::uint8_t> rgb;
};

/// Everything the device produced since the previous read(). Sensors run at
/// different rates, so each part is optional and carries its own stamp.
struct SensorFrame {
  double stamp_s{0};  ///< device time of this frame
  std::optional<EncoderReading> encoders;
  std::optional<OdometryReading> odometry;
  std::optional<LaserScan> laser;
  std::vector<SonarEcho> sonar;  ///< echoes new since the last frame
  std::optional<CameraImage> camera;
  bool stalled{false};  ///< a wheel is pushing against something
  /// Bumper segments pressed (bit i: segment i; the P3-DX's SIP carries them). The
  /// simulated robot has no bumper ring: always 0 there.
  unsigned front_bumpers{0};
  unsigned rear_bumpers{0};
  /// Ground truth of a simulator at stamp_s (pen frame), for the recorder and
  /// the analysis only: the controller never reads it. Empty on a real robot.
  std::optional<config::Pose2> true_pose;
};

struct DriveCommand {
  double v_mps{0};        ///< translational velocity, forward positive
  double omega_radps{0};  ///< rotational velocity, counter-clockwise positive
  /// Steering as Aria's clients steer (the aria_wander behaviour): the robot's
  /// own firmware executes the command (VEL v_mps; HEAD to the robot's heading
  /// now plus heading_change_deg if set, else RVEL omega_radps), with its
  /// acceleration ramps and heading controller. False (dcabot's behaviour):
  /// the wheels take v_mps and omega_radps at once.
  bool firmware{false};
  std::optional<double> heading_change_deg{};  ///< with firmware: turn to (heading now + this)
  bool operator==(const DriveCommand&) const = default;
};

/// A robot, with the lifecycle of ros2_control's hardware interface: the
/// constructor connects and configures (a real robot's motors stay off);
/// activate() when the control loop starts (motors on); then read() and
/// write() once per control cycle; deactivate() when the loop ends, however it
/// ends (motors off, the robot stopped); the destructor closes the links.
/// read() blocks until the next control cycle's frame is ready (a simulator
/// advances its world by one control period; a real robot waits).
class Device {
 public:
  virtual ~Device() = default;
  virtual void activate() {}
  virtual SensorFrame read() = 0;
  virtual void write(const DriveCommand& command) = 0;
  /// Stops the robot (motors off on a real robot). Idempotent; never throws.
  virtual void deactivate() noexcept {}
};

}  // namespace dcabot::robot
