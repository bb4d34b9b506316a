// Fixed-function GL: one point light (ambient + diffuse, no specular, no
// attenuation), colours from the vertices, client-side indexed vertex arrays. Diffuse
// lighting only scales a colour, so hue and saturation survive it.
#include <GL/gl.h>

#include <stdexcept>
#include <utility>

#include "camera_math.hpp"
#include "dcabot/render/renderer.hpp"
#include "mesh.hpp"

namespace dcabot::render {

struct Renderer::State {
  Scene scene;
  CameraModel model;
  std::unique_ptr<GlContext> context;
  detail::IndexedMesh mesh;
};

namespace {

void validate(const CameraModel& model) {
  const bool ok = model.width_px > 0 && model.height_px > 0 && model.hfov_deg > 0.0 &&
                  model.hfov_deg < 180.0 && model.near_m > 0.0 && model.far_m > model.near_m;
  if (!ok) throw std::invalid_argument("invalid camera model (size, hfov 0..180, 0 < near < far)");
}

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

void draw(const detail::IndexedMesh& mesh) {
  if (mesh.index_count() == 0) return;
  glEnableClientState(GL_VERTEX_ARRAY);
  glEnableClientState(GL_NORMAL_ARRAY);
  glEnableClientState(GL_COLOR_ARRAY);
  glVertexPointer(3, GL_FLOAT, 0, mesh.vertices.position_m.data());
  glNormalPointer(GL_FLOAT, 0, mesh.vertices.normal.data());
  glColorPointer(3, GL_FLOAT, 0, mesh.vertices.colour.data());
  glDrawElements(GL_TRIANGLES, mesh.index_count(), GL_UNSIGNED_INT, mesh.index.data());
  glDisableClientState(GL_COLOR_ARRAY);
  glDisableClientState(GL_NORMAL_ARRAY);
  glDisableClientState(GL_VERTEX_ARRAY);
}

}  // namespace

Renderer::Renderer(const Scene& scene, const CameraModel& model, std::unique_ptr<GlContext> context)
    : state_(std::make_unique<State>()) {
  validate(model);
  if (!context) context = make_osmesa_context(model.width_px, model.height_px);
  if (context->width_px() != model.width_px || context->height_px() != model.height_px) {
    throw std::invalid_argument("GL context size differs from the camera model's");
  }
  state_->scene = scene;
  state_->model = model;
  state_->context = std::move(context);
  state_->mesh = detail::index_mesh(detail::build_mesh(scene));
  state_->context->make_current();
  set_fixed_state(scene);
}

Renderer::~Renderer() = default;
Renderer::Renderer(Renderer&&) noexcept = default;
Renderer& Renderer::operator=(Renderer&&) noexcept = default;

const CameraModel& Renderer::model() const { return state_->model; }

Image Renderer::render(const CameraPose& pose) {
  const CameraModel& m = state_->model;
  Image image{m.width_px, m.height_px, {}};
  image.rgb.resize(static_cast<std::size_t>(m.width_px) * static_cast<std::size_t>(m.height_px) *
                   3);
  render(pose, image.rgb);
  return image;
}

void Renderer::render(const CameraPose& pose, std::span<std::uint8_t> rgb) {
  State& s = *state_;
  // Another renderer may have been current in this thread since the last frame.
  s.context->make_current();
  glViewport(0, 0, s.model.width_px, s.model.height_px);
  const detail::Mat4 projection = detail::projection_matrix(s.model);
  const detail::Mat4 view = detail::view_matrix(pose);
  glMatrixMode(GL_PROJECTION);
  glLoadMatrixd(projection.data());
  glMatrixMode(GL_MODELVIEW);
  glLoadMatrixd(view.data());
  // Given with the view loaded, so the light stays fixed in the world frame.
  const Light& light = s.scene.light;
  const GLfloat position[4] = {static_cast<GLfloat>(light.x_m), static_cast<GLfloat>(light.y_m),
                               static_cast<GLfloat>(light.z_m), 1.0f};
  glLightfv(GL_LIGHT0, GL_POSITION, position);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  draw(s.mesh);
  s.context->read_rgb(rgb);
}

}  // namespace dcabot::render
