#include "dcabot/robot/odometry.hpp"

#include <cmath>

#include "dcabot/common/units.hpp"

namespace dcabot::robot {

DeadReckoning::DeadReckoning(const config::BodySpec& body, const config::Pose2& start)
    : wheels_(body, start),
      start_(start),
      x_m_(start.x_m),
      y_m_(start.y_m),
      heading_rad_(deg_to_rad(start.heading_deg)) {}

double DeadReckoning::heading_deg() const { return wrap_deg_360(rad_to_deg(heading_rad_)); }

void DeadReckoning::update(const SensorFrame& frame) {
  if (frame.odometry) {
    update_odometry(*frame.odometry);
  } else if (frame.encoders) {
    wheels_.update(*frame.encoders);
    x_m_ = wheels_.x_m();
    y_m_ = wheels_.y_m();
    heading_rad_ = wheels_.heading_rad();
    v_mps_ = wheels_.v_mps();
    omega_radps_ = wheels_.omega_radps();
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
