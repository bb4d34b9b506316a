#include "dcabot/robot/odometry.hpp"

#include <cmath>
#include <numbers>
#include <stdexcept>

namespace dcabot::robot {
namespace {
constexpr double kPi = std::numbers::pi;
constexpr double deg_to_rad(double deg) { return deg * kPi / 180.0; }
}  // namespace

DeadReckoning::DeadReckoning(const config::BodySpec& body, const config::Pose2& start)
    : metres_per_tick_(kPi * body.wheel_diameter_m / body.ticks_per_rev),
      wheel_base_m_(body.wheel_base_m),
      start_(start),
      x_m_(start.x_m),
      y_m_(start.y_m),
      heading_rad_(deg_to_rad(start.heading_deg)) {
  if (body.ticks_per_rev <= 0 || body.wheel_diameter_m <= 0 || body.wheel_base_m <= 0)
    throw std::invalid_argument("DeadReckoning: body geometry must be positive");
}

double DeadReckoning::heading_deg() const {
  double deg = std::fmod(heading_rad_ * 180.0 / kPi, 360.0);
  if (deg < 0) deg += 360.0;
  return deg >= 360.0 ? 0.0 : deg;
}

void DeadReckoning::update(const SensorFrame& frame) {
  if (frame.odometry) {
    update_odometry(*frame.odometry);
  } else if (frame.encoders) {
    update_encoders(*frame.encoders);
  }
}

void DeadReckoning::update_encoders(const EncoderReading& reading) {
  if (!last_ticks_) {
    last_ticks_ = reading;
    return;
  }
  const auto left = static_cast<double>(reading.left_ticks - last_ticks_->left_ticks);
  const auto right = static_cast<double>(reading.right_ticks - last_ticks_->right_ticks);
  const double dt_s = reading.stamp_s - last_ticks_->stamp_s;
  last_ticks_ = reading;
  const double distance_m = 0.5 * (left + right) * metres_per_tick_;
  const double dtheta_rad = (right - left) * metres_per_tick_ / wheel_base_m_;
  // Midpoint rule: move along the mean heading of the step.
  const double mid = heading_rad_ + 0.5 * dtheta_rad;
  x_m_ += distance_m * std::cos(mid);
  y_m_ += distance_m * std::sin(mid);
  heading_rad_ += dtheta_rad;
  if (dt_s > 0) {
    v_mps_ = distance_m / dt_s;
    omega_radps_ = dtheta_rad / dt_s;
  }
}

void DeadReckoning::update_odometry(const OdometryReading& reading) {
  if (!odometry_origin_) odometry_origin_ = reading;
  const OdometryReading& o = *odometry_origin_;
  // Pose relative to the first reading, in the first reading's frame ...
  const double dx = reading.x_m - o.x_m;
  const double dy = reading.y_m - o.y_m;
  const double c0 = std::cos(-o.heading_rad), s0 = std::sin(-o.heading_rad);
  const double rel_x = c0 * dx - s0 * dy;
  const double rel_y = s0 * dx + c0 * dy;
  // ... then placed at the start pose in the pen frame.
  const double start_rad = deg_to_rad(start_.heading_deg);
  const double c = std::cos(start_rad), s = std::sin(start_rad);
  x_m_ = start_.x_m + c * rel_x - s * rel_y;
  y_m_ = start_.y_m + s * rel_x + c * rel_y;
  heading_rad_ = start_rad + (reading.heading_rad - o.heading_rad);
  v_mps_ = reading.v_mps;
  omega_radps_ = reading.omega_radps;
}

}  // namespace dcabot::robot
