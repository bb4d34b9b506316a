#include "dcabot/analysis/geometry.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "dcabot/common/units.hpp"

namespace dcabot::analysis {
namespace {

Rect wall_rect(const config::WallSpec& wall) {
  const double dx = wall.x1_m - wall.x0_m;
  const double dy = wall.y1_m - wall.y0_m;
  const double length_m = std::hypot(dx, dy);
  Rect rect;
  rect.x_m = 0.5 * (wall.x0_m + wall.x1_m);
  rect.y_m = 0.5 * (wall.y0_m + wall.y1_m);
  rect.half_x_m = 0.5 * length_m;
  rect.half_y_m = 0.5 * wall.thickness_m;
  if (length_m > 0) {
    rect.cos_yaw = dx / length_m;
    rect.sin_yaw = dy / length_m;
  }
  return rect;
}

Rect box_rect(const config::BoxSpec& box) {
  Rect rect;
  rect.x_m = box.x_m;
  rect.y_m = box.y_m;
  rect.half_x_m = 0.5 * box.size_x_m;
  rect.half_y_m = 0.5 * box.size_y_m;
  rect.cos_yaw = std::cos(box.yaw_deg * kRadPerDeg);
  rect.sin_yaw = std::sin(box.yaw_deg * kRadPerDeg);
  rect.anomalous = box.anomalous;
  return rect;
}

// Entry distance of a ray into a disc, if any (0 when the origin is inside).
std::optional<double> ray_disc(const Disc& disc, double x, double y, double dx, double dy) {
  const double fx = x - disc.x_m;
  const double fy = y - disc.y_m;
  const double b = fx * dx + fy * dy;
  const double c = fx * fx + fy * fy - disc.radius_m * disc.radius_m;
  if (c <= 0) return 0.0;
  const double discriminant = b * b - c;
  if (discriminant < 0 || b > 0) return std::nullopt;
  return -b - std::sqrt(discriminant);
}

// Slab test in the rectangle's own frame.
std::optional<double> ray_rect(const Rect& rect, double x, double y, double dx, double dy) {
  const double px = x - rect.x_m;
  const double py = y - rect.y_m;
  const double origin[2] = {px * rect.cos_yaw + py * rect.sin_yaw,
                            -px * rect.sin_yaw + py * rect.cos_yaw};
  const double dir[2] = {dx * rect.cos_yaw + dy * rect.sin_yaw,
                         -dx * rect.sin_yaw + dy * rect.cos_yaw};
  const double half[2] = {rect.half_x_m, rect.half_y_m};
  double t_enter = -std::numeric_limits<double>::infinity();
  double t_exit = std::numeric_limits<double>::infinity();
  for (int axis = 0; axis < 2; ++axis) {
    if (std::abs(dir[axis]) < 1e-15) {
      if (std::abs(origin[axis]) > half[axis]) return std::nullopt;
      continue;
    }
    double t0 = (-half[axis] - origin[axis]) / dir[axis];
    double t1 = (half[axis] - origin[axis]) / dir[axis];
    if (t0 > t1) std::swap(t0, t1);
    t_enter = std::max(t_enter, t0);
    t_exit = std::min(t_exit, t1);
  }
  if (t_exit < t_enter || t_exit < 0) return std::nullopt;
  return std::max(t_enter, 0.0);
}

bool near_rect(const Rect& rect, double x, double y, double clearance_m) {
  const double px = x - rect.x_m;
  const double py = y - rect.y_m;
  const double lx = std::abs(px * rect.cos_yaw + py * rect.sin_yaw);
  const double ly = std::abs(-px * rect.sin_yaw + py * rect.cos_yaw);
  const double ox = std::max(0.0, lx - rect.half_x_m);
  const double oy = std::max(0.0, ly - rect.half_y_m);
  return ox * ox + oy * oy <= clearance_m * clearance_m;
}

}  // namespace

World2d make_world(const config::ScenarioSpec& scenario) {
  World2d world;
  for (const auto& wall : scenario.walls) world.rects.push_back(wall_rect(wall));
  for (const auto& box : scenario.boxes)
    if (box.present) world.rects.push_back(box_rect(box));
  for (const auto& cyl : scenario.cylinders)
    if (cyl.present) world.discs.push_back({cyl.x_m, cyl.y_m, cyl.radius_m, cyl.anomalous});
  world.min_x_m = scenario.min_x_m;
  world.min_y_m = scenario.min_y_m;
  world.max_x_m = scenario.max_x_m;
  world.max_y_m = scenario.max_y_m;
  return world;
}

std::optional<RayHit> cast_ray(const World2d& world, double x_m, double y_m, double dir_x,
                               double dir_y, double max_m) {
  std::optional<RayHit> best;
  auto consider = [&](std::optional<double> t, bool anomalous) {
    if (t && *t <= max_m && (!best || *t < best->distance_m)) best = RayHit{*t, anomalous};
  };
  for (const Disc& disc : world.discs) {
    consider(ray_disc(disc, x_m, y_m, dir_x, dir_y), disc.anomalous);
  }
  for (const Rect& rect : world.rects) {
    consider(ray_rect(rect, x_m, y_m, dir_x, dir_y), rect.anomalous);
  }
  return best;
}

World2d nearby(const World2d& world, double x_m, double y_m, double reach_m) {
  World2d out;
  out.min_x_m = world.min_x_m;
  out.min_y_m = world.min_y_m;
  out.max_x_m = world.max_x_m;
  out.max_y_m = world.max_y_m;
  for (const Disc& disc : world.discs) {
    if (std::hypot(x_m - disc.x_m, y_m - disc.y_m) <= disc.radius_m + reach_m) {
      out.discs.push_back(disc);
    }
  }
  for (const Rect& rect : world.rects) {
    if (near_rect(rect, x_m, y_m, reach_m)) out.rects.push_back(rect);
  }
  return out;
}

bool blocked(const World2d& world, double x_m, double y_m, double clearance_m) {
  if (x_m < world.min_x_m || x_m > world.max_x_m || y_m < world.min_y_m || y_m > world.max_y_m) {
    return true;
  }
  for (const Disc& disc : world.discs) {
    const double reach_m = disc.radius_m + clearance_m;
    if (std::hypot(x_m - disc.x_m, y_m - disc.y_m) <= reach_m) return true;
  }
  return std::any_of(world.rects.begin(), world.rects.end(),
                     [&](const Rect& r) { return near_rect(r, x_m, y_m, clearance_m); });
}

}  // namespace dcabot::analysis
