#include "mesh.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <numbers>

namespace dcabot::render::detail {
namespace {

using V3 = std::array<double, 3>;

void add_vertex(Mesh& mesh, const V3& p, const V3& n, const Colour& c) {
  for (double x : p) mesh.position_m.push_back(static_cast<float>(x));
  for (double x : n) mesh.normal.push_back(static_cast<float>(x));
  mesh.colour.insert(mesh.colour.end(), {c.r, c.g, c.b});
}

/// Quad a-b-c-d (counter-clockwise seen from outside) with one flat normal.
void add_quad(Mesh& mesh, const V3& a, const V3& b, const V3& c, const V3& d, const V3& n,
              const Colour& colour) {
  for (const V3* p : {&a, &b, &c, &a, &c, &d}) add_vertex(mesh, *p, n, colour);
}

void add_floor(Mesh& mesh, const Scene& scene) {
  const V3 up{0, 0, 1};
  for (const FloorCell& c : floor_cells(scene)) {
    const double x0 = c.min_x_m, x1 = c.max_x_m, y0 = c.min_y_m, y1 = c.max_y_m;
    add_quad(mesh, {x0, y0, 0}, {x1, y0, 0}, {x1, y1, 0}, {x0, y1, 0}, up, scene.floor_colour);
  }
}

void add_box(Mesh& mesh, const Box& box) {
  const double c = std::cos(box.yaw_rad), s = std::sin(box.yaw_rad);
  const double hx = 0.5 * box.size_x_m, hy = 0.5 * box.size_y_m, hz = 0.5 * box.size_z_m;
  // Corner (sx, sy, sz) in {-1, 1}^3 in the world frame.
  auto corner = [&](int sx, int sy, int sz) {
    const double lx = sx * hx, ly = sy * hy;
    return V3{box.cx_m + c * lx - s * ly, box.cy_m + s * lx + c * ly, box.cz_m + sz * hz};
  };
  const V3 ex{c, s, 0}, ey{-s, c, 0};
  const Colour& k = box.colour;
  add_quad(mesh, corner(1, -1, -1), corner(1, 1, -1), corner(1, 1, 1), corner(1, -1, 1), ex, k);
  add_quad(mesh, corner(-1, 1, -1), corner(-1, -1, -1), corner(-1, -1, 1), corner(-1, 1, 1),
           {-ex[0], -ex[1], 0}, k);
  add_quad(mesh, corner(1, 1, -1), corner(-1, 1, -1), corner(-1, 1, 1), corner(1, 1, 1), ey, k);
  add_quad(mesh, corner(-1, -1, -1), corner(1, -1, -1), corner(1, -1, 1), corner(-1, -1, 1),
           {-ey[0], -ey[1], 0}, k);
  add_quad(mesh, corner(-1, -1, 1), corner(1, -1, 1), corner(1, 1, 1), corner(-1, 1, 1), {0, 0, 1},
           k);
  add_quad(mesh, corner(-1, 1, -1), corner(1, 1, -1), corner(1, -1, -1), corner(-1, -1, -1),
           {0, 0, -1}, k);
}

// Smooth side (radial normals) and a flat top cap; no bottom cap, it lies on the floor.
void add_cylinder(Mesh& mesh, const Cylinder& cyl) {
  const double h = cyl.height_m, r = cyl.radius_m;
  const V3 top_centre{cyl.cx_m, cyl.cy_m, h};
  for (int i = 0; i < kCylinderSegments; ++i) {
    const double a0 = 2.0 * std::numbers::pi * i / kCylinderSegments;
    const double a1 = 2.0 * std::numbers::pi * (i + 1) / kCylinderSegments;
    const V3 n0{std::cos(a0), std::sin(a0), 0}, n1{std::cos(a1), std::sin(a1), 0};
    const V3 b0{cyl.cx_m + r * n0[0], cyl.cy_m + r * n0[1], 0};
    const V3 b1{cyl.cx_m + r * n1[0], cyl.cy_m + r * n1[1], 0};
    const V3 t0{b0[0], b0[1], h}, t1{b1[0], b1[1], h};
    const V3* side[6][2] = {{&b0, &n0}, {&b1, &n1}, {&t1, &n1}, {&b0, &n0}, {&t1, &n1}, {&t0, &n0}};
    for (const auto& [p, n] : side) add_vertex(mesh, *p, *n, cyl.colour);
    for (const V3* p : {&top_centre, &t0, &t1}) add_vertex(mesh, *p, {0, 0, 1}, cyl.colour);
  }
}

}  // namespace

// A grid rather than two triangles, because lighting is evaluated per vertex.
std::vector<FloorCell> floor_cells(const Scene& scene) {
  const double size_x = scene.floor_max_x_m - scene.floor_min_x_m;
  const double size_y = scene.floor_max_y_m - scene.floor_min_y_m;
  if (size_x <= 0.0 || size_y <= 0.0) return {};
  constexpr double kCell_m = 0.5;
  const int nx = std::clamp(static_cast<int>(std::ceil(size_x / kCell_m)), 1, 16);
  const int ny = std::clamp(static_cast<int>(std::ceil(size_y / kCell_m)), 1, 16);
  std::vector<FloorCell> cells;
  for (int i = 0; i < nx; ++i) {
    const double x0 = scene.floor_min_x_m + size_x * i / nx;
    const double x1 = scene.floor_min_x_m + size_x * (i + 1) / nx;
    for (int j = 0; j < ny; ++j) {
      const double y0 = scene.floor_min_y_m + size_y * j / ny;
      const double y1 = scene.floor_min_y_m + size_y * (j + 1) / ny;
      cells.push_back({x0, y0, x1, y1});
    }
  }
  return cells;
}

Mesh build_mesh(const Scene& scene) {
  Mesh mesh;
  add_floor(mesh, scene);
  for (const Box& box : scene.boxes) add_box(mesh, box);
  for (const Cylinder& cyl : scene.cylinders) add_cylinder(mesh, cyl);
  return mesh;
}

IndexedMesh index_mesh(const Mesh& soup) {
  IndexedMesh out;
  std::map<std::array<float, 9>, std::uint32_t>
      seen;  // exact float keys: only equal vertices merge
  for (int v = 0; v < soup.vertex_count(); ++v) {
    std::array<float, 9> key{};
    for (std::size_t k = 0; k < 3; ++k) {
      const auto i = 3 * static_cast<std::size_t>(v) + k;
      key[k] = soup.position_m[i];
      key[3 + k] = soup.normal[i];
      key[6 + k] = soup.colour[i];
    }
    const auto [it, added] =
        seen.try_emplace(key, static_cast<std::uint32_t>(out.vertices.vertex_count()));
    if (added) {
      out.vertices.position_m.insert(out.vertices.position_m.end(), key.begin(), key.begin() + 3);
      out.vertices.normal.insert(out.vertices.normal.end(), key.begin() + 3, key.begin() + 6);
      out.vertices.colour.insert(out.vertices.colour.end(), key.begin() + 6, key.end());
    }
    out.index.push_back(it->second);
  }
  return out;
}

}  // namespace dcabot::render::detail
