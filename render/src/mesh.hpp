#pragma once
// A Scene as one list of lit triangles: positions, unit normals and colours per
// vertex, ready for glDrawArrays. Outward faces wind counter-clockwise.
#include <cstdint>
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

/// One cell of the floor grid (two triangles), in the order build_mesh emits them.
struct FloorCell {
  double min_x_m{0}, min_y_m{0}, max_x_m{0}, max_y_m{0};
};
std::vector<FloorCell> floor_cells(const Scene& scene);

/// The floor first (six corners per cell, in floor_cells order), then the
/// boxes, then the cylinders.
Mesh build_mesh(const Scene& scene);

/// The same triangles over shared vertices, for glDrawElements: GL lights each
/// distinct vertex once instead of once per triangle corner. A vertex is
/// shared only where position, normal and colour are all equal, so every
/// corner keeps its values and the pixels stay the same.
struct IndexedMesh {
  Mesh vertices;                     ///< each distinct vertex once
  std::vector<std::uint32_t> index;  ///< three per triangle, in the soup's order
  int index_count() const { return static_cast<int>(index.size()); }
};
IndexedMesh index_mesh(const Mesh& soup);

}  // namespace dcabot::render::detail
