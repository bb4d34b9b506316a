#include "dcabot/robot/route_grid.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <queue>
#include <stdexcept>
#include <utility>

#include "dcabot/common/units.hpp"

namespace dcabot::robot {
namespace {

/// Distance from (x, y) to a rectangle of half extents (hx, hy) centred at
/// (cx, cy) whose x axis points along (c, s); 0 inside.
double rect_distance_m(double x, double y, double cx, double cy, double hx, double hy, double c,
                       double s) {
  const double dx = x - cx, dy = y - cy;
  const double lx = std::abs(c * dx + s * dy) - hx, ly = std::abs(-s * dx + c * dy) - hy;
  return std::hypot(std::max(lx, 0.0), std::max(ly, 0.0));
}

/// Liang-Barsky: does the segment a-b meet the closed box [x0, x1] x [y0, y1]?
bool segment_meets_box(const Point2& a, const Point2& b, double x0, double y0, double x1,
                       double y1) {
  double t0 = 0.0, t1 = 1.0;
  const double d[2] = {b.x_m - a.x_m, b.y_m - a.y_m};
  const double lo[2] = {x0 - a.x_m, y0 - a.y_m}, hi[2] = {x1 - a.x_m, y1 - a.y_m};
  for (int k = 0; k < 2; ++k) {
    if (d[k] == 0.0) {
      if (lo[k] > 0.0 || hi[k] < 0.0) return false;
      continue;
    }
    double ta = lo[k] / d[k], tb = hi[k] / d[k];
    if (ta > tb) std::swap(ta, tb);
    t0 = std::max(t0, ta);
    t1 = std::min(t1, tb);
    if (t0 > t1) return false;
  }
  return true;
}

}  // namespace

double obstacle_distance_m(const config::ScenarioSpec& s, double x, double y) {
  double d = std::min({x - s.min_x_m, s.max_x_m - x, y - s.min_y_m, s.max_y_m - y});
  if (d <= 0) return 0.0;
  for (const auto& w : s.walls) {
    const double dx = w.x1_m - w.x0_m, dy = w.y1_m - w.y0_m, length = std::hypot(dx, dy);
    if (length == 0) continue;
    d = std::min(d, rect_distance_m(x, y, (w.x0_m + w.x1_m) / 2, (w.y0_m + w.y1_m) / 2, length / 2,
                                    w.thickness_m / 2, dx / length, dy / length));
  }
  for (const auto& b : s.boxes) {
    if (!b.present) continue;
    const double yaw = deg_to_rad(b.yaw_deg);
    d = std::min(d, rect_distance_m(x, y, b.x_m, b.y_m, b.size_x_m / 2, b.size_y_m / 2,
                                    std::cos(yaw), std::sin(yaw)));
  }
  for (const auto& c : s.cylinders)
    if (c.present) d = std::min(d, std::max(0.0, std::hypot(x - c.x_m, y - c.y_m) - c.radius_m));
  return d;
}

OccupancyGrid::OccupancyGrid(const config::ScenarioSpec& s, double cell_m, double clearance_m)
    : cell_m_(cell_m), inflate_m_(clearance_m), origin_x_m_(s.min_x_m), origin_y_m_(s.min_y_m) {
  if (!(cell_m > 0)) throw std::invalid_argument("OccupancyGrid: the cell must be positive");
  // 1e-9: 3 m of 0.1 m cells is 30 cells, not 31 from 30.000000000000004.
  const double w = std::ceil((s.max_x_m - s.min_x_m) / cell_m - 1e-9);
  const double h = std::ceil((s.max_y_m - s.min_y_m) / cell_m - 1e-9);
  if (!(w >= 1 && h >= 1 && w * h <= 1e7))
    throw std::invalid_argument("OccupancyGrid: the grid must have 1 to 1e7 cells");
  width_ = static_cast<int>(w);
  height_ = static_cast<int>(h);
  clearance_m_.resize(static_cast<std::size_t>(width_) * static_cast<std::size_t>(height_));
  for (int cell = 0; cell < cell_count(); ++cell) {
    const Point2 p = centre(cell);
    clearance_m_[static_cast<std::size_t>(cell)] = obstacle_distance_m(s, p.x_m, p.y_m);
  }
}

Point2 OccupancyGrid::centre(int cell) const {
  return {origin_x_m_ + (col_of(cell) + 0.5) * cell_m_,
          origin_y_m_ + (row_of(cell) + 0.5) * cell_m_};
}

int OccupancyGrid::cell_at(double x_m, double y_m) const {
  const auto clamp_to = [&](double v, int n) {
    if (!(v >= 0)) return 0;  // NaN too
    return static_cast<int>(std::min(std::floor(v), static_cast<double>(n - 1)));
  };
  return index(clamp_to((x_m - origin_x_m_) / cell_m_, width_),
               clamp_to((y_m - origin_y_m_) / cell_m_, height_));
}

int OccupancyGrid::nearest_free(double x_m, double y_m) const {
  int best = -1;
  double best_d = std::numeric_limits<double>::infinity();
  for (int cell = 0; cell < cell_count(); ++cell) {
    if (!free(cell)) continue;
    const Point2 p = centre(cell);
    const double d = std::hypot(p.x_m - x_m, p.y_m - y_m);
    if (d < best_d) best = cell, best_d = d;
  }
  return best;
}

bool OccupancyGrid::line_free(const Point2& a, const Point2& b) const {
  const auto col = [&](double x) {
    return static_cast<int>(std::floor((x - origin_x_m_) / cell_m_));
  };
  const auto row = [&](double y) {
    return static_cast<int>(std::floor((y - origin_y_m_) / cell_m_));
  };
  const int c0 = col(std::min(a.x_m, b.x_m)), c1 = col(std::max(a.x_m, b.x_m));
  const int r0 = row(std::min(a.y_m, b.y_m)), r1 = row(std::max(a.y_m, b.y_m));
  if (c0 < 0 || r0 < 0 || c1 >= width_ || r1 >= height_) return false;
  for (int r = r0; r <= r1; ++r)
    for (int c = c0; c <= c1; ++c) {
      if (free(index(c, r))) continue;
      const double x0 = origin_x_m_ + c * cell_m_, y0 = origin_y_m_ + r * cell_m_;
      if (segment_meets_box(a, b, x0, y0, x0 + cell_m_, y0 + cell_m_)) return false;
    }
  return true;
}

Wavefront wavefront(const OccupancyGrid& grid, int source) {
  Wavefront w;
  w.source = source;
  const auto n = static_cast<std::size_t>(grid.cell_count());
  w.distance_m.assign(n, std::numeric_limits<double>::infinity());
  w.parent.assign(n, -1);
  if (source < 0 || source >= grid.cell_count() || !grid.free(source)) return w;
  const double straight = grid.cell_m(), diagonal = grid.cell_m() * std::sqrt(2.0);
  using Item = std::pair<double, int>;  // ties pop the lowest cell first: deterministic
  std::priority_queue<Item, std::vector<Item>, std::greater<>> open;
  w.distance_m[static_cast<std::size_t>(source)] = 0;
  open.push({0.0, source});
  const auto free_at = [&](int c, int r) {
    return c >= 0 && r >= 0 && c < grid.width() && r < grid.height() && grid.free(grid.index(c, r));
  };
  while (!open.empty()) {
    const auto [d, cell] = open.top();
    open.pop();
    if (d > w.distance_m[static_cast<std::size_t>(cell)]) continue;
    const int c = grid.col_of(cell), r = grid.row_of(cell);
    for (int dr = -1; dr <= 1; ++dr)
      for (int dc = -1; dc <= 1; ++dc) {
        if ((dc == 0 && dr == 0) || !free_at(c + dc, r + dr)) continue;
        if (dc != 0 && dr != 0 && !(free_at(c + dc, r) && free_at(c, r + dr))) continue;
        const int next = grid.index(c + dc, r + dr);
        const double nd = d + (dc != 0 && dr != 0 ? diagonal : straight);
        if (nd < w.distance_m[static_cast<std::size_t>(next)]) {
          w.distance_m[static_cast<std::size_t>(next)] = nd;
          w.parent[static_cast<std::size_t>(next)] = cell;
          open.push({nd, next});
        }
      }
  }
  return w;
}

std::vector<Point2> cell_path(const OccupancyGrid& grid, const Wavefront& w, int goal) {
  std::vector<Point2> path;
  if (!w.reached(goal)) return path;
  for (int cell = goal; cell != -1; cell = w.parent[static_cast<std::size_t>(cell)])
    path.push_back(grid.centre(cell));
  std::reverse(path.begin(), path.end());
  return path;
}

std::vector<Point2> shorten(const OccupancyGrid& grid, const std::vector<Point2>& path) {
  if (path.size() <= 2) return path;
  std::vector<Point2> out{path.front()};
  std::size_t last_seen = 1;
  for (std::size_t j = 2; j < path.size(); ++j) {
    if (grid.line_free(out.back(), path[j])) {
      last_seen = j;
      continue;
    }
    out.push_back(path[last_seen]);  // the farthest the kept point could see
    last_seen = j;
  }
  out.push_back(path.back());
  return out;
}

double path_length_m(const std::vector<Point2>& path) {
  double length_m = 0;
  for (std::size_t i = 1; i < path.size(); ++i)
    length_m += std::hypot(path[i].x_m - path[i - 1].x_m, path[i].y_m - path[i - 1].y_m);
  return length_m;
}

}  // namespace dcabot::robot
