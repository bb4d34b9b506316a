#pragma once
// Dead reckoning (the paper's 4.3): the pose from the wheel encoders, the
// NOMINAL wheel geometry and the fixed start pose; the encoders' systematic
// and random errors make it drift, as the paper's did.
#include <optional>

#include "dcabot/config/scenario.hpp"
#include "dcabot/config/spec.hpp"
#include "dcabot/robot_io/device.hpp"
#include "dcabot/robot_io/wheel_odometry.hpp"

namespace dcabot::robot {

class DeadReckoning {
 public:
  DeadReckoning(const config::BodySpec& body, const config::Pose2& start);

  /// Integrates the frame's encoder ticks (WheelOdometry), or, when the frame
  /// carries the firmware's own OdometryReading, takes that pose instead. The
  /// first reading of either kind is the start pose (nothing moved before the
  /// controller's first command), so its ticks or pose are only the baseline.
  void update(const SensorFrame& frame);

  double x_m() const { return x_m_; }
  double y_m() const { return y_m_; }
  /// Heading in [0, 360) degrees, counter-clockwise from +x.
  double heading_deg() const;
  double heading_rad() const { return heading_rad_; }  ///< unwrapped
  /// Measured velocities over the last update (0 before two readings).
  double v_mps() const { return v_mps_; }
  double omega_radps() const { return omega_radps_; }

 private:
  void update_odometry(const OdometryReading& reading);

  WheelOdometry wheels_;
  config::Pose2 start_;
  double x_m_, y_m_, heading_rad_;
  double v_mps_{0}, omega_radps_{0};
  std::optional<OdometryReading> odometry_origin_;
};

}  // namespace dcabot::robot
