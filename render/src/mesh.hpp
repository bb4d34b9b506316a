#pragma once
// A Scene as one list of lit triangles: positions, unit normals and colours per
// vertex, ready for glDrawArrays. Outward faces wind counter-clockwise.
#include <vector>

#include "dcabot/render/scene.hpp"

namespace dcabot::render::detail {

struct Mesh {
  std::vector<float> position_m;  ///< x, y, z per vertex (world frame, metres)
  std::vector<float> normal;      ///< unit normal per vertex
  std::vector<float> colour;      ///< r, g, b per vertex, 0..1
  int vertex_count() const { return static_cast<int>(position_m.size() / 3); }
};

/// Segments around a cylinder: the inscribed polygon keeps 99.4% of the disc's area.
inline constexpr int kCylinderSegments = 32;

Mesh build_mesh(const Scene& scene);

}  // namespace dcabot::render::detail
