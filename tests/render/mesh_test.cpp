// index_mesh: the indexed mesh gives back every corner of the triangle soup
// exactly, and shares the vertices the soup repeats (the floor grid's).
#include "mesh.hpp"

#include <gtest/gtest.h>

#include <cstddef>

#include "pink.hpp"

namespace dcabot::render::detail {
namespace {

TEST(IndexMesh, EveryCornerKeepsItsValuesAndRepeatsAreShared) {
  Scene scene;  // floor -1..4 m: 10 x 10 cells of 0.5 m
  scene.boxes.push_back({1.0, 1.0, 0.25, 0.5, 0.3, 0.5, 0.4, {0.8f, 0.8f, 0.78f}});
  scene.cylinders.push_back({2.0, 2.0, 0.1, 0.25, test::kPink});
  const Mesh soup = build_mesh(scene);
  const IndexedMesh indexed = index_mesh(soup);
  ASSERT_EQ(indexed.index_count(), soup.vertex_count());
  for (int i = 0; i < soup.vertex_count(); ++i) {
    const std::size_t v = indexed.index[std::size_t(i)];
    ASSERT_LT(v, std::size_t(indexed.vertices.vertex_count()));
    for (std::size_t k = 0; k < 3; ++k) {
      const std::size_t corner = 3 * std::size_t(i) + k, shared = 3 * v + k;
      ASSERT_EQ(indexed.vertices.position_m[shared], soup.position_m[corner]) << i;
      ASSERT_EQ(indexed.vertices.normal[shared], soup.normal[corner]) << i;
      ASSERT_EQ(indexed.vertices.colour[shared], soup.colour[corner]) << i;
    }
  }
  // Floor: 11 x 11 grid points instead of 6 corners per cell. Box: 4 per face
  // (normals differ between faces). Cylinder: a side corner is shared by two
  // quads except at the seam, where sin(2 pi) != sin(0) in the normal's last
  // bit (2 more); the cap's ring and centre are shared by all segments.
  const int floor = 11 * 11, box = 6 * 4;
  const int cylinder = 2 * (kCylinderSegments + 1) + kCylinderSegments + 1;
  EXPECT_EQ(indexed.vertices.vertex_count(), floor + box + cylinder);
}

}  // namespace
}  // namespace dcabot::render::detail
