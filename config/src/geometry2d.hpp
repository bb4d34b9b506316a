#pragma once
// Footprints of scenario objects on the floor, and exact overlap tests
// (touching is not overlapping), for validating scenarios.
#include <array>
#include <cmath>
#include <string>

namespace dcabot::config::detail {

struct Vec2 {
  double x{0}, y{0};
};

/// A circle or an oriented rectangle.
struct Footprint {
  enum class Kind { circle, rect } kind{Kind::circle};
  Vec2 centre{};
  double radius_m{0};               ///< circle
  double half_x_m{0}, half_y_m{0};  ///< rect, in its own frame
  double yaw_rad{0};                ///< rect
  std::string name;
};

inline Vec2 to_local(const Footprint& rect, Vec2 p) {
  const double dx = p.x - rect.centre.x, dy = p.y - rect.centre.y;
  const double c = std::cos(rect.yaw_rad), s = std::sin(rect.yaw_rad);
  return {c * dx + s * dy, -s * dx + c * dy};
}

inline double circle_rect_distance(Vec2 centre, const Footprint& rect) {
  const Vec2 local = to_local(rect, centre);
  const double qx = std::max(std::abs(local.x) - rect.half_x_m, 0.0);
  const double qy = std::max(std::abs(local.y) - rect.half_y_m, 0.0);
  return std::hypot(qx, qy);
}

inline std::array<Vec2, 4> corners(const Footprint& r) {
  const double c = std::cos(r.yaw_rad), s = std::sin(r.yaw_rad);
  std::array<Vec2, 4> out{};
  const double sx[4] = {1, -1, -1, 1}, sy[4] = {1, 1, -1, -1};
  for (int i = 0; i < 4; ++i) {
    const double lx = sx[i] * r.half_x_m, ly = sy[i] * r.half_y_m;
    out[static_cast<std::size_t>(i)] = {r.centre.x + c * lx - s * ly, r.centre.y + s * lx + c * ly};
  }
  return out;
}

/// Separating-axis test of two rectangles; true if they share interior area.
inline bool rects_overlap(const Footprint& a, const Footprint& b) {
  const auto ca = corners(a), cb = corners(b);
  for (const Footprint* f : {&a, &b}) {
    for (double angle : {f->yaw_rad, f->yaw_rad + M_PI / 2}) {
      const double ax = std::cos(angle), ay = std::sin(angle);
      double amin = 1e300, amax = -1e300, bmin = 1e300, bmax = -1e300;
      for (const auto& p : ca)
        amin = std::min(amin, p.x * ax + p.y * ay), amax = std::max(amax, p.x * ax + p.y * ay);
      for (const auto& p : cb)
        bmin = std::min(bmin, p.x * ax + p.y * ay), bmax = std::max(bmax, p.x * ax + p.y * ay);
      if (amax <= bmin + 1e-12 || bmax <= amin + 1e-12) return false;
    }
  }
  return true;
}

inline bool overlap(const Footprint& a, const Footprint& b) {
  using K = Footprint::Kind;
  if (a.kind == K::circle && b.kind == K::circle)
    return std::hypot(a.centre.x - b.centre.x, a.centre.y - b.centre.y) <
           a.radius_m + b.radius_m - 1e-12;
  if (a.kind == K::circle) return circle_rect_distance(a.centre, b) < a.radius_m - 1e-12;
  if (b.kind == K::circle) return circle_rect_distance(b.centre, a) < b.radius_m - 1e-12;
  return rects_overlap(a, b);
}

}  // namespace dcabot::config::detail
