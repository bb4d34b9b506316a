#pragma once
// The map a laser-based localiser uses: the scenario as the laser plane sees
// it (walls, and cylinders and boxes taller than the scan plane), rasterised
// on a square grid, and its likelihood field (Thrun, Burgard and Fox,
// Probabilistic Robotics, 6.4): the distance from every cell to the nearest
// obstacle surface, from OpenCV's distanceTransform. Built once per scenario and
// shared read-only by every run.
#include <cstdint>
#include <vector>

#include "dcabot/config/scenario.hpp"

namespace dcabot::robot {

/// The most cells a LaserMap may have (8 bytes of field and 1 of occupancy each).
inline constexpr double kMaxLaserMapCells = 1e8;

struct LaserMapOptions {
  double resolution_m{0.01};   ///< cell side
  double scan_height_m{0.33};  ///< objects at least this tall reach the laser plane
  double margin_m{0.5};        ///< grid extends this far past the arena bounds
  double max_distance_m{2.0};  ///< the field is clamped here (AMCL's laser_likelihood_max_dist)
};

class LaserMap {
 public:
  LaserMap(const config::ScenarioSpec& scenario, const LaserMapOptions& options);

  /// Distance (m) from (x, y) to the nearest obstacle surface (occupied cells
  /// next to free ones), clamped to max_distance_m; max_distance_m outside the grid.
  double distance_m(double x_m, double y_m) const {
    const long i = cell(x_m, y_m);
    return i < 0 ? max_distance_m_ : field_m_[static_cast<std::size_t>(i)];
  }

  /// The cell index of (x, y), or -1 off the grid (row-major, as cell_count()).
  long cell(double x_m, double y_m) const {
    if (!(x_m >= origin_x_m_) || !(y_m >= origin_y_m_)) return -1;
    const auto col = static_cast<long>((x_m - origin_x_m_) * inv_resolution_);
    const auto row = static_cast<long>((y_m - origin_y_m_) * inv_resolution_);
    return col < width_ && row < height_ ? row * width_ + col : -1;
  }
  std::size_t cell_count() const { return field_m_.size(); }
  /// The field of cell index i (cell()).
  float cell_distance_m(std::size_t i) const { return field_m_[i]; }

  /// True when the cell of (x, y) holds an obstacle the laser sees (false off the grid).
  bool occupied(double x_m, double y_m) const;
  /// True when (x, y) is inside the arena bounds and at least clearance_m from every obstacle.
  bool free(double x_m, double y_m, double clearance_m) const;

  int width_cells() const { return static_cast<int>(width_); }
  int height_cells() const { return static_cast<int>(height_); }
  double resolution_m() const { return resolution_m_; }
  double max_distance_m() const { return max_distance_m_; }
  /// Arena bounds (the scenario's), for sampling poses.
  double min_x_m() const { return min_x_m_; }
  double min_y_m() const { return min_y_m_; }
  double max_x_m() const { return max_x_m_; }
  double max_y_m() const { return max_y_m_; }

 private:
  double resolution_m_, inv_resolution_, max_distance_m_;
  double origin_x_m_, origin_y_m_;  ///< lower-left corner of cell (0, 0)
  long width_, height_;
  double min_x_m_, min_y_m_, max_x_m_, max_y_m_;
  std::vector<std::uint8_t> occupied_;  ///< row-major, row 0 at origin_y_m_
  std::vector<float> field_m_;          ///< row-major distance to the nearest surface
};

}  // namespace dcabot::robot
