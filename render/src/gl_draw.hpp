#pragma once
// The GL calls behind Renderer, in the current context: fixed state, one
// frame's camera and light, and the mesh drawn as split lists, plus the plain
// drawing (every triangle in mesh order) that the split drawing is tested against.
#include <cstdint>
#include <vector>

#include "dcabot/render/scene.hpp"
#include "mesh.hpp"

namespace dcabot::render::detail {

/// Depth test, back-face culling, no dithering, one point light with colour material.
void set_fixed_state(const Scene& scene);

/// Viewport, projection, view, the light's position in the world frame, and a cleared buffer.
void begin_frame(const Scene& scene, const CameraModel& model, const CameraPose& pose);

/// The mesh's triangles (three vertex indices each) in the groups drawn apart.
struct DrawLists {
  std::vector<std::uint32_t> objects;     ///< the boxes and cylinders
  std::vector<std::uint32_t> floor;       ///< every floor cell
  std::vector<std::uint32_t> floor_seen;  ///< without the cells the enclosure hides
};
DrawLists split_mesh(const IndexedMesh& mesh, const Scene& scene);

/// Objects with GL_LESS, then the floor (floor_seen inside the enclosure) with
/// GL_LEQUAL: the pixels of draw_in_order. Returns the triangles drawn.
int draw_lists(const Mesh& vertices, const DrawLists& lists, bool inside_enclosure);

/// A triangle soup (glDrawArrays) with GL_LESS; returns the triangles drawn.
int draw_soup(const Mesh& soup);

/// Every triangle in mesh order (the floor first) with GL_LESS.
void draw_in_order(const IndexedMesh& mesh);

}  // namespace dcabot::render::detail
