#pragma once
// The default pen (DESIGN.md section 2) as a ScenarioSpec built in code, and
// an analytic laser for it: ray against the walls' inner faces and the tall
// cylinder B (the short cylinder A is below the scan plane). Independent of
// the LaserMap raster, so tests can check the localiser against exact scans.
#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

#include "dcabot/common/rng.hpp"
#include "dcabot/config/scenario.hpp"
#include "dcabot/robot_io/device.hpp"

namespace dcabot::robot::test {

inline config::ScenarioSpec default_pen() {
  config::ScenarioSpec s;
  s.name = "pen";
  const double t = 0.05, h = t / 2;
  s.walls = {{"south", -t, -h, 3 + t, -h, t, 0.5, {}},
             {"north", -t, 3 + h, 3 + t, 3 + h, t, 0.5, {}},
             {"west", -h, -t, -h, 3 + t, t, 0.5, {}},
             {"east", 3 + h, -t, 3 + h, 3 + t, t, 0.5, {}}};
  s.cylinders = {{"A", 0.9, 2.1, 0.1, 0.25, {1, 0.41, 0.71}, true},
                 {"B", 2.1, 0.9, 0.1, 0.6, {1, 0.41, 0.71}, false}};
  s.start = {1.5, 0.4, 90};
  s.min_x_m = 0, s.min_y_m = 0, s.max_x_m = 3, s.max_y_m = 3;
  return s;
}

/// Distance along heading `a` from (x, y) inside the pen to the first wall face or cylinder B.
inline double pen_ray_m(double x, double y, double a) {
  const double dx = std::cos(a), dy = std::sin(a);
  double t = 1e9;
  if (dx > 1e-12) t = std::min(t, (3.0 - x) / dx);
  if (dx < -1e-12) t = std::min(t, -x / dx);
  if (dy > 1e-12) t = std::min(t, (3.0 - y) / dy);
  if (dy < -1e-12) t = std::min(t, -y / dy);
  const double ox = x - 2.1, oy = y - 0.9, b = ox * dx + oy * dy;
  const double disc = b * b - (ox * ox + oy * oy - 0.01);
  if (disc >= 0 && -b - std::sqrt(disc) > 0) t = std::min(t, -b - std::sqrt(disc));
  return t;
}

/// An LMS200-like scan (181 beams, -90..90 deg, 8 m) from a robot at (x, y, heading)
/// with the laser mount_x_m ahead of its centre; Gaussian noise if `noise`.
inline LaserScan pen_scan(double t_s, double x, double y, double heading_rad, double mount_x_m,
                          Rng* noise, double sigma_m = 0.005) {
  const double pi = std::numbers::pi;
  LaserScan scan{t_s, -pi / 2, pi / 180, 8.0, std::vector<float>(181)};
  const double ox = x + mount_x_m * std::cos(heading_rad),
               oy = y + mount_x_m * std::sin(heading_rad);
  for (int i = 0; i < 181; ++i) {
    double r = std::min(
        8.0, pen_ray_m(ox, oy, heading_rad + scan.angle_min_rad + i * scan.angle_increment_rad));
    if (noise && r < 8.0) r = std::clamp(r + noise->normal(0.0, sigma_m), 0.0, 8.0);
    scan.range_m[static_cast<std::size_t>(i)] = static_cast<float>(r);
  }
  return scan;
}

}  // namespace dcabot::robot::test
