#pragma once
// patrol.route coverage's map and planner. The map is the scenario the robot
// was given (not the world's truth): an occupancy grid over the arena whose
// obstacles (walls, present cylinders and boxes, the arena's bounds) are
// inflated by a clearance, the body radius plus a margin. The planner is a
// wavefront: Dijkstra from one free cell to every free cell, 8-connected, a
// diagonal step only when both cells beside it are free, so one search gives
// both which goals are reachable and how far each is by path.
#include <limits>
#include <vector>

#include "dcabot/config/scenario.hpp"

namespace dcabot::robot {

struct Point2 {
  double x_m{0};
  double y_m{0};
};

class OccupancyGrid {
 public:
  /// Square cells of cell_m over the arena bounds (config::ScenarioSpec
  /// min/max). A cell is free when its centre is at least clearance_m from
  /// every wall, present cylinder and box and from the arena's bounds.
  OccupancyGrid(const config::ScenarioSpec& scenario, double cell_m, double clearance_m);

  int width() const { return width_; }
  int height() const { return height_; }
  int cell_count() const { return width_ * height_; }
  double cell_m() const { return cell_m_; }
  int index(int col, int row) const { return row * width_ + col; }
  int col_of(int cell) const { return cell % width_; }
  int row_of(int cell) const { return cell / width_; }
  bool free(int cell) const { return clearance_m_[static_cast<std::size_t>(cell)] >= inflate_m_; }
  /// Distance from the cell's centre to the nearest obstacle or bound (not inflated).
  double clearance_m(int cell) const { return clearance_m_[static_cast<std::size_t>(cell)]; }
  Point2 centre(int cell) const;
  /// The cell holding (x, y), clamped to the grid.
  int cell_at(double x_m, double y_m) const;
  /// The free cell whose centre is nearest (x, y) (ties: the lowest index); -1 if none is free.
  int nearest_free(double x_m, double y_m) const;
  /// True when every cell the segment a-b touches is free (and both ends are on the grid).
  bool line_free(const Point2& a, const Point2& b) const;

 private:
  double cell_m_, inflate_m_;
  double origin_x_m_, origin_y_m_;  ///< lower-left corner of cell 0
  int width_{0}, height_{0};
  std::vector<double> clearance_m_;  ///< row-major, row 0 at origin_y_m_
};

/// Distance from (x, y) to the nearest wall, present cylinder or box of the
/// scenario, or to the arena's bounds (0 inside a shape or outside the bounds).
double obstacle_distance_m(const config::ScenarioSpec& scenario, double x_m, double y_m);

struct Wavefront {
  int source{-1};
  std::vector<double> distance_m;  ///< per cell, by path; infinity where unreached
  std::vector<int> parent;         ///< per cell, the previous cell of a shortest path; -1 if none
  bool reached(int cell) const {
    return cell >= 0 &&
           distance_m[static_cast<std::size_t>(cell)] < std::numeric_limits<double>::infinity();
  }
};

/// Dijkstra from `source` over the free cells: steps of cell_m and cell_m * sqrt(2).
/// Nothing is reached when the source is not free.
Wavefront wavefront(const OccupancyGrid& grid, int source);

/// The cell centres of the shortest path from the source to `goal`; empty when unreached.
std::vector<Point2> cell_path(const OccupancyGrid& grid, const Wavefront& w, int goal);

/// The path with every waypoint dropped that the one kept before it can see
/// past (line_free): same start and end, and still only through free cells.
std::vector<Point2> shorten(const OccupancyGrid& grid, const std::vector<Point2>& path);

double path_length_m(const std::vector<Point2>& path);

}  // namespace dcabot::robot
