#pragma once
// Scenarios built in code for the analysis tests: the default pen (DESIGN.md
// section 2) and a pen of any size, walls outside the inner bounds.
#include <string>

#include "dcabot/config/scenario.hpp"

namespace dcabot::analysis::testing {

/// A pen [0, width] x [0, depth] with walls of `thickness_m` just outside it.
inline config::ScenarioSpec pen(double width_m, double depth_m, double thickness_m = 0.05) {
  config::ScenarioSpec s;
  s.name = "pen";
  const double h = 0.5 * thickness_m;
  auto wall = [&](const char* name, double x0, double y0, double x1, double y1) {
    config::WallSpec w;
    w.name = name;
    w.x0_m = x0;
    w.y0_m = y0;
    w.x1_m = x1;
    w.y1_m = y1;
    w.thickness_m = thickness_m;
    s.walls.push_back(w);
  };
  wall("south", -thickness_m, -h, width_m + thickness_m, -h);
  wall("north", -thickness_m, depth_m + h, width_m + thickness_m, depth_m + h);
  wall("west", -h, -thickness_m, -h, depth_m + thickness_m);
  wall("east", width_m + h, -thickness_m, width_m + h, depth_m + thickness_m);
  s.pen = config::PenSpec{width_m, depth_m, 0.5, thickness_m, {}};
  s.min_x_m = 0;
  s.min_y_m = 0;
  s.max_x_m = width_m;
  s.max_y_m = depth_m;
  return s;
}

inline config::CylinderSpec cylinder(const char* name, double x_m, double y_m, double height_m,
                                     bool anomalous) {
  config::CylinderSpec c;
  c.name = name;
  c.x_m = x_m;
  c.y_m = y_m;
  c.radius_m = 0.1;
  c.height_m = height_m;
  c.anomalous = anomalous;
  return c;
}

/// The default scenario: 3 x 3 m pen, A (anomalous) at (0.9, 2.1), B at (2.1, 0.9).
inline config::ScenarioSpec oates2007() {
  config::ScenarioSpec s = pen(3.0, 3.0);
  s.name = "oates2007";
  s.cylinders.push_back(cylinder("A", 0.9, 2.1, 0.25, true));
  s.cylinders.push_back(cylinder("B", 2.1, 0.9, 0.60, false));
  s.start = {1.5, 0.4, 90.0};
  return s;
}

}  // namespace dcabot::analysis::testing
