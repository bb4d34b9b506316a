#include "dcabot/robot/laser_map.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <opencv2/imgproc.hpp>

#include "dcabot/common/units.hpp"

namespace dcabot::robot {
namespace {

/// A rectangle rotated about its centre: the footprint of a wall or a box.
struct Rect {
  double cx, cy, half_x, half_y, cos_yaw, sin_yaw;
  bool contains(double x, double y) const {
    const double dx = x - cx, dy = y - cy;
    const double lx = cos_yaw * dx + sin_yaw * dy, ly = -sin_yaw * dx + cos_yaw * dy;
    return std::abs(lx) <= half_x && std::abs(ly) <= half_y;
  }
};

struct Disc {
  double cx, cy, r;
  bool contains(double x, double y) const { return std::hypot(x - cx, y - cy) <= r; }
};

struct Shapes {
  std::vector<Rect> rects;
  std::vector<Disc> discs;
  bool contain(double x, double y) const {
    for (const Rect& r : rects)
      if (r.contains(x, y)) return true;
    for (const Disc& d : discs)
      if (d.contains(x, y)) return true;
    return false;
  }
};

Shapes laser_shapes(const config::ScenarioSpec& s, double scan_height_m) {
  Shapes out;
  for (const auto& w : s.walls) {
    if (w.height_m < scan_height_m) continue;
    const double dx = w.x1_m - w.x0_m, dy = w.y1_m - w.y0_m, length = std::hypot(dx, dy);
    out.rects.push_back({(w.x0_m + w.x1_m) / 2, (w.y0_m + w.y1_m) / 2, length / 2,
                         w.thickness_m / 2, dx / length, dy / length});
  }
  for (const auto& b : s.boxes) {
    if (b.height_m < scan_height_m || !b.present) continue;
    const double yaw = deg_to_rad(b.yaw_deg);
    out.rects.push_back(
        {b.x_m, b.y_m, b.size_x_m / 2, b.size_y_m / 2, std::cos(yaw), std::sin(yaw)});
  }
  for (const auto& c : s.cylinders)
    if (c.height_m >= scan_height_m && c.present) out.discs.push_back({c.x_m, c.y_m, c.radius_m});
  return out;
}

}  // namespace

LaserMap::LaserMap(const config::ScenarioSpec& s, const LaserMapOptions& o)
    : resolution_m_(o.resolution_m),
      inv_resolution_(1.0 / o.resolution_m),
      max_distance_m_(o.max_distance_m),
      origin_x_m_(s.min_x_m - o.margin_m),
      origin_y_m_(s.min_y_m - o.margin_m),
      min_x_m_(s.min_x_m),
      min_y_m_(s.min_y_m),
      max_x_m_(s.max_x_m),
      max_y_m_(s.max_y_m) {
  if (!(o.resolution_m > 0) || !(o.max_distance_m > 0))
    throw std::invalid_argument("LaserMap: resolution and max distance must be positive");
  width_ = std::lround(std::ceil((s.max_x_m - s.min_x_m + 2 * o.margin_m) * inv_resolution_));
  height_ = std::lround(std::ceil((s.max_y_m - s.min_y_m + 2 * o.margin_m) * inv_resolution_));
  if (width_ < 1 || height_ < 1 || width_ * height_ > static_cast<long>(kMaxLaserMapCells))
    throw std::invalid_argument("LaserMap: the grid must have 1 to 1e8 cells");
  const Shapes shapes = laser_shapes(s, o.scan_height_m);
  occupied_.assign(static_cast<std::size_t>(width_ * height_), 0);
  for (long row = 0; row < height_; ++row) {
    const double y = origin_y_m_ + (static_cast<double>(row) + 0.5) * resolution_m_;
    for (long col = 0; col < width_; ++col) {
      const double x = origin_x_m_ + (static_cast<double>(col) + 0.5) * resolution_m_;
      occupied_[static_cast<std::size_t>(row * width_ + col)] = shapes.contain(x, y) ? 1 : 0;
    }
  }
  // The field measures the distance to the nearest SURFACE (an occupied cell
  // next to a free one), as a laser's map holds it: inside a thick wall the
  // distance grows again, so an endpoint beyond a surface is no better than
  // one short of it. OpenCV measures the distance to the nearest zero pixel.
  cv::Mat not_surface(static_cast<int>(height_), static_cast<int>(width_), CV_8U, cv::Scalar(255));
  auto occupied_at = [&](long row, long col) {
    return row >= 0 && col >= 0 && row < height_ && col < width_ &&
           occupied_[static_cast<std::size_t>(row * width_ + col)] != 0;
  };
  for (long row = 0; row < height_; ++row)
    for (long col = 0; col < width_; ++col)
      if (occupied_at(row, col) && (!occupied_at(row - 1, col) || !occupied_at(row + 1, col) ||
                                    !occupied_at(row, col - 1) || !occupied_at(row, col + 1)))
        not_surface.at<std::uint8_t>(static_cast<int>(row), static_cast<int>(col)) = 0;
  cv::Mat distance_px;
  cv::distanceTransform(not_surface, distance_px, cv::DIST_L2, cv::DIST_MASK_PRECISE, CV_32F);
  field_m_.resize(occupied_.size());
  const auto max_m = static_cast<float>(max_distance_m_);
  for (long row = 0; row < height_; ++row)
    for (long col = 0; col < width_; ++col)
      field_m_[static_cast<std::size_t>(row * width_ + col)] =
          std::min(max_m, distance_px.at<float>(static_cast<int>(row), static_cast<int>(col)) *
                              static_cast<float>(resolution_m_));
}

bool LaserMap::occupied(double x_m, double y_m) const {
  const long i = cell(x_m, y_m);
  return i >= 0 && occupied_[static_cast<std::size_t>(i)] != 0;
}

bool LaserMap::free(double x_m, double y_m, double clearance_m) const {
  if (x_m < min_x_m_ || x_m > max_x_m_ || y_m < min_y_m_ || y_m > max_y_m_) return false;
  return distance_m(x_m, y_m) >= clearance_m && !occupied(x_m, y_m);
}

}  // namespace dcabot::robot
