#include "dcabot/robot_io/wheel_odometry.hpp"

#include <cmath>
#include <numbers>
#include <stdexcept>

#include "dcabot/common/units.hpp"

namespace dcabot::robot {

WheelOdometry::WheelOdometry(const config::BodySpec& body, const config::Pose2& start)
    : metres_per_tick_(std::numbers::pi * body.wheel_diameter_m / body.ticks_per_rev),
      wheel_base_m_(body.wheel_base_m),
      x_m_(start.x_m),
      y_m_(start.y_m),
      heading_rad_(deg_to_rad(start.heading_deg)) {
  if (!(body.ticks_per_rev > 0 && body.wheel_diameter_m > 0 && body.wheel_base_m > 0))
    throw std::invalid_argument("WheelOdometry: body geometry must be positive");
}

void WheelOdometry::update(const EncoderReading& reading) {
  if (!last_) {
    last_ = reading;
    return;
  }
  const auto left = static_cast<double>(reading.left_ticks - last_->left_ticks);
  const auto right = static_cast<double>(reading.right_ticks - last_->right_ticks);
  const double dt_s = reading.stamp_s - last_->stamp_s;
  last_ = reading;
  const double distance_m = 0.5 * (left + right) * metres_per_tick_;
  const double dtheta_rad = (right - left) * metres_per_tick_ / wheel_base_m_;
  // Midpoint rule: move along the mean heading of the step.
  const double mid = heading_rad_ + 0.5 * dtheta_rad;
  x_m_ += distance_m * std::cos(mid);
  y_m_ += distance_m * std::sin(mid);
  heading_rad_ += dtheta_rad;
  travel_m_ += distance_m;
  if (dt_s > 0) {
    v_mps_ = distance_m / dt_s;
    omega_radps_ = dtheta_rad / dt_s;
    left_mps_ = left * metres_per_tick_ / dt_s;
    right_mps_ = right * metres_per_tick_ / dt_s;
  }
}

}  // namespace dcabot::robot
