#pragma once
// Differential-drive odometry from cumulative wheel ticks (midpoint rule):
// what the controller's dead reckoning integrates, and what a robot's
// firmware reports. The first reading is only the baseline.
#include <optional>

#include "dcabot/config/scenario.hpp"
#include "dcabot/config/spec.hpp"
#include "dcabot/robot_io/device.hpp"

namespace dcabot::robot {

class WheelOdometry {
 public:
  /// The NOMINAL geometry of `body`; the pose starts at `start` (pen frame).
  WheelOdometry(const config::BodySpec& body, const config::Pose2& start);

  /// Integrates the ticks since the previous reading.
  void update(const EncoderReading& reading);

  double x_m() const { return x_m_; }
  double y_m() const { return y_m_; }
  double heading_rad() const { return heading_rad_; }  ///< unwrapped
  /// Distance the centre has travelled since the start, forward positive.
  double travel_m() const { return travel_m_; }
  /// Measured over the last update (0 before two readings).
  double v_mps() const { return v_mps_; }
  double omega_radps() const { return omega_radps_; }
  double left_mps() const { return left_mps_; }
  double right_mps() const { return right_mps_; }

 private:
  double metres_per_tick_;
  double wheel_base_m_;
  double x_m_, y_m_, heading_rad_;
  double travel_m_{0};
  double v_mps_{0}, omega_radps_{0}, left_mps_{0}, right_mps_{0};
  std::optional<EncoderReading> last_;
};

}  // namespace dcabot::robot
