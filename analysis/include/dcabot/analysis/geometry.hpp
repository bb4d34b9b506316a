#pragma once
// The theoretical model's world: the scenario flattened to 2D shapes (heights
// ignored: the model asks "what is nearest ahead", not "which sensor sees it"),
// with analytic ray casts. Walls are rectangles with their thickness.
#include <optional>
#include <vector>

#include "dcabot/config/scenario.hpp"

namespace dcabot::analysis {

/// A circle on the floor plane (a cylinder seen from above).
struct Disc {
  double x_m{0}, y_m{0};  ///< centre
  double radius_m{0};
  bool anomalous{false};
};

/// A rectangle rotated by its yaw about its centre (a box or a wall from above).
struct Rect {
  double x_m{0}, y_m{0};            ///< centre
  double half_x_m{0}, half_y_m{0};  ///< half extents along its own axes
  double cos_yaw{1}, sin_yaw{0};    ///< orientation of its x axis in the pen frame
  bool anomalous{false};
};

struct World2d {
  std::vector<Disc> discs;
  std::vector<Rect> rects;
  double min_x_m{0}, min_y_m{0}, max_x_m{0}, max_y_m{0};  ///< arena bounds
};

/// First surface a ray meets.
struct RayHit {
  double distance_m{0};
  bool anomalous{false};
};

World2d make_world(const config::ScenarioSpec& scenario);

/// Nearest hit along the unit direction (dir_x, dir_y) from (x, y) within max_m;
/// an origin inside a shape hits it at distance 0.
std::optional<RayHit> cast_ray(const World2d& world, double x_m, double y_m, double dir_x,
                               double dir_y, double max_m);

/// The shapes that come within reach_m of (x, y): what rays of that length can hit.
World2d nearby(const World2d& world, double x_m, double y_m, double reach_m);

/// True when (x, y) lies outside the arena bounds or within clearance_m of a shape.
bool blocked(const World2d& world, double x_m, double y_m, double clearance_m = 0.0);

}  // namespace dcabot::analysis
