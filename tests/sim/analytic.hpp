#pragma once
// Test-only truth: closed-form ray casts against the scenario's geometry
// (oriented boxes for walls and boxes, finite vertical cylinders), written
// independently of Bullet, and the default pen of DESIGN.md section 2.
#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <optional>

#include "dcabot/config/scenario.hpp"

namespace dcabot::sim::test {

constexpr double kDeg = std::numbers::pi / 180.0;
constexpr double kNoHit = std::numeric_limits<double>::infinity();

/// Slab test in the box's own frame; the box stands on z = 0.
inline double ray_box(const Eigen::Vector3d& p, const Eigen::Vector3d& d, double cx, double cy,
                      double sx, double sy, double sz, double yaw_rad) {
  const double c = std::cos(-yaw_rad), s = std::sin(-yaw_rad);
  const double o[3] = {c * (p.x() - cx) - s * (p.y() - cy), s * (p.x() - cx) + c * (p.y() - cy),
                       p.z() - sz / 2};
  const double v[3] = {c * d.x() - s * d.y(), s * d.x() + c * d.y(), d.z()};
  const double half[3] = {sx / 2, sy / 2, sz / 2};
  double t0 = 0, t1 = kNoHit;
  for (int k = 0; k < 3; ++k) {
    if (std::abs(v[k]) < 1e-15) {
      if (std::abs(o[k]) > half[k]) return kNoHit;
      continue;
    }
    double a = (-half[k] - o[k]) / v[k], b = (half[k] - o[k]) / v[k];
    if (a > b) std::swap(a, b);
    t0 = std::max(t0, a);
    t1 = std::min(t1, b);
    if (t0 > t1) return kNoHit;
  }
  return t0;
}

/// Side and top of a vertical cylinder standing on z = 0.
inline double ray_cylinder(const Eigen::Vector3d& p, const Eigen::Vector3d& d,
                           const config::CylinderSpec& cyl) {
  double best = kNoHit;
  const double ox = p.x() - cyl.x_m, oy = p.y() - cyl.y_m;
  const double a = d.x() * d.x() + d.y() * d.y();
  const double b = 2 * (ox * d.x() + oy * d.y());
  const double c = ox * ox + oy * oy - cyl.radius_m * cyl.radius_m;
  const double disc = b * b - 4 * a * c;
  if (a > 1e-15 && disc >= 0) {
    const double t = (-b - std::sqrt(disc)) / (2 * a);
    const double z = p.z() + t * d.z();
    if (t >= 0 && z >= 0 && z <= cyl.height_m) best = t;
  }
  if (std::abs(d.z()) > 1e-15) {
    const double t = (cyl.height_m - p.z()) / d.z();
    const double hx = ox + t * d.x(), hy = oy + t * d.y();
    if (t >= 0 && hx * hx + hy * hy <= cyl.radius_m * cyl.radius_m) best = std::min(best, t);
  }
  return best;
}

/// Nearest obstacle along the unit ray (the floor is not an obstacle).
inline double cast(const config::ScenarioSpec& s, const Eigen::Vector3d& p,
                   const Eigen::Vector3d& d) {
  double best = kNoHit;
  for (const auto& w : s.walls) {
    const double dx = w.x1_m - w.x0_m, dy = w.y1_m - w.y0_m;
    best =
        std::min(best, ray_box(p, d, (w.x0_m + w.x1_m) / 2, (w.y0_m + w.y1_m) / 2,
                               std::hypot(dx, dy), w.thickness_m, w.height_m, std::atan2(dy, dx)));
  }
  for (const auto& b : s.boxes) {
    best = std::min(
        best, ray_box(p, d, b.x_m, b.y_m, b.size_x_m, b.size_y_m, b.height_m, b.yaw_deg * kDeg));
  }
  for (const auto& c : s.cylinders) best = std::min(best, ray_cylinder(p, d, c));
  return best;
}

/// The default pen: 3 m x 3 m inside, 0.5 m walls 0.05 m thick, corners closed.
inline config::ScenarioSpec oates_pen() {
  config::ScenarioSpec s;
  s.name = "oates2007-test";
  const double t = 0.05, h = 0.5, lo = -t / 2, hi = 3 + t / 2, a = -t, b = 3 + t;
  s.walls = {{"wall_south", a, lo, b, lo, t, h, {}},
             {"wall_east", hi, a, hi, b, t, h, {}},
             {"wall_north", b, hi, a, hi, t, h, {}},
             {"wall_west", lo, b, lo, a, t, h, {}}};
  s.cylinders = {{"A", 0.9, 2.1, 0.10, 0.25, {1.0, 0.41, 0.71}, true},
                 {"B", 2.1, 0.9, 0.10, 0.60, {1.0, 0.41, 0.71}, false}};
  s.start = {1.5, 0.4, 90};
  s.min_x_m = 0;
  s.min_y_m = 0;
  s.max_x_m = 3;
  s.max_y_m = 3;
  return s;
}

}  // namespace dcabot::sim::test
