// The floor is drawn last with GL_LEQUAL: where it meets a wall at equal depth
// it still wins, as when it was drawn first with GL_LESS (its cells never
// overlap each other), so the pixels are those of floor-first drawing, while
// floor hidden behind walls and objects fails the depth test before shading.
#include "gl_draw.hpp"

#include <GL/gl.h>

#include <cstddef>

#include "camera_math.hpp"
#include "floor_cull.hpp"

namespace dcabot::render::detail {
namespace {

void draw_triangles(const std::vector<std::uint32_t>& index) {
  if (index.empty()) return;
  glDrawElements(GL_TRIANGLES, static_cast<GLsizei>(index.size()), GL_UNSIGNED_INT, index.data());
}

void enable_arrays(const Mesh& v) {
  glEnableClientState(GL_VERTEX_ARRAY);
  glEnableClientState(GL_NORMAL_ARRAY);
  glEnableClientState(GL_COLOR_ARRAY);
  glVertexPointer(3, GL_FLOAT, 0, v.position_m.data());
  glNormalPointer(GL_FLOAT, 0, v.normal.data());
  glColorPointer(3, GL_FLOAT, 0, v.colour.data());
}

void disable_arrays() {
  glDisableClientState(GL_COLOR_ARRAY);
  glDisableClientState(GL_NORMAL_ARRAY);
  glDisableClientState(GL_VERTEX_ARRAY);
}

}  // namespace

void set_fixed_state(const Scene& scene) {
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LESS);
  glEnable(GL_CULL_FACE);
  glCullFace(GL_BACK);
  glFrontFace(GL_CCW);
  glShadeModel(GL_SMOOTH);
  glDisable(GL_DITHER);  // dithering would make the bytes depend on the position on screen
  glEnable(GL_LIGHTING);
  glEnable(GL_LIGHT0);
  const GLfloat none[4] = {0, 0, 0, 1};
  const float a = scene.light.ambient, d = scene.light.diffuse;
  const GLfloat ambient[4] = {a, a, a, 1};
  const GLfloat diffuse[4] = {d, d, d, 1};
  glLightModelfv(GL_LIGHT_MODEL_AMBIENT, none);
  glLightfv(GL_LIGHT0, GL_AMBIENT, ambient);
  glLightfv(GL_LIGHT0, GL_DIFFUSE, diffuse);
  glLightfv(GL_LIGHT0, GL_SPECULAR, none);
  glMaterialfv(GL_FRONT_AND_BACK, GL_SPECULAR, none);
  glMaterialfv(GL_FRONT_AND_BACK, GL_EMISSION, none);
  glColorMaterial(GL_FRONT_AND_BACK, GL_AMBIENT_AND_DIFFUSE);
  glEnable(GL_COLOR_MATERIAL);
  const Colour& sky = scene.background_colour;
  glClearColor(sky.r, sky.g, sky.b, 1.0f);
}

void begin_frame(const Scene& scene, const CameraModel& model, const CameraPose& pose) {
  glViewport(0, 0, model.width_px, model.height_px);
  const Mat4 projection = projection_matrix(model);
  const Mat4 view = view_matrix(pose);
  glMatrixMode(GL_PROJECTION);
  glLoadMatrixd(projection.data());
  glMatrixMode(GL_MODELVIEW);
  glLoadMatrixd(view.data());
  // Given with the view loaded, so the light stays fixed in the world frame.
  const Light& light = scene.light;
  const GLfloat position[4] = {static_cast<GLfloat>(light.x_m), static_cast<GLfloat>(light.y_m),
                               static_cast<GLfloat>(light.z_m), 1.0f};
  glLightfv(GL_LIGHT0, GL_POSITION, position);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
}

DrawLists split_mesh(const IndexedMesh& mesh, const Scene& scene) {
  const std::vector<FloorCell> cells = floor_cells(scene);
  const auto floor_end = mesh.index.begin() + static_cast<std::ptrdiff_t>(6 * cells.size());
  DrawLists lists;
  lists.floor.assign(mesh.index.begin(), floor_end);
  lists.objects.assign(floor_end, mesh.index.end());
  if (!scene.enclosure) return lists;
  for (std::size_t c = 0; c < cells.size(); ++c) {
    if (cell_beyond_walls(*scene.enclosure, cells[c])) continue;
    const auto first = lists.floor.begin() + static_cast<std::ptrdiff_t>(6 * c);
    lists.floor_seen.insert(lists.floor_seen.end(), first, first + 6);
  }
  return lists;
}

int draw_lists(const Mesh& vertices, const DrawLists& lists, bool inside_enclosure) {
  const std::vector<std::uint32_t>& floor = inside_enclosure ? lists.floor_seen : lists.floor;
  enable_arrays(vertices);
  glDepthFunc(GL_LESS);
  draw_triangles(lists.objects);
  glDepthFunc(GL_LEQUAL);
  draw_triangles(floor);
  disable_arrays();
  return static_cast<int>((lists.objects.size() + floor.size()) / 3);
}

int draw_soup(const Mesh& soup) {
  if (soup.vertex_count() == 0) return 0;
  enable_arrays(soup);
  glDepthFunc(GL_LESS);
  glDrawArrays(GL_TRIANGLES, 0, soup.vertex_count());
  disable_arrays();
  return soup.vertex_count() / 3;
}

void draw_in_order(const IndexedMesh& mesh) {
  enable_arrays(mesh.vertices);
  glDepthFunc(GL_LESS);
  draw_triangles(mesh.index);
  disable_arrays();
}

}  // namespace dcabot::render::detail
