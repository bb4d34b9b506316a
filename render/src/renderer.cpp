// Fixed-function GL: one point light (ambient + diffuse, no specular, no
// attenuation), colours from the vertices, client-side indexed vertex arrays. Diffuse
// lighting only scales a colour, so hue and saturation survive it.
#include "dcabot/render/renderer.hpp"

#include <stdexcept>
#include <utility>

#include "floor_cull.hpp"
#include "gl_draw.hpp"
#include "mesh.hpp"

namespace dcabot::render {

struct Renderer::State {
  Scene scene;
  CameraModel model;
  std::unique_ptr<GlContext> context;
  detail::IndexedMesh mesh;  ///< its vertices are drawn through `lists`
  detail::DrawLists lists;
  detail::Mesh moving;  ///< set_moving_boxes: a triangle soup
  int triangles_drawn{0};
};

namespace {

void validate(const CameraModel& model) {
  const bool ok = model.width_px > 0 && model.height_px > 0 && model.hfov_deg > 0.0 &&
                  model.hfov_deg < 180.0 && model.near_m > 0.0 && model.far_m > model.near_m;
  if (!ok) throw std::invalid_argument("invalid camera model (size, hfov 0..180, 0 < near < far)");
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
  state_->lists = detail::split_mesh(state_->mesh, scene);
  state_->context->make_current();
  detail::set_fixed_state(scene);
}

void Renderer::set_scene(const Scene& scene) {
  state_->scene = scene;
  state_->mesh = detail::index_mesh(detail::build_mesh(scene));
  state_->lists = detail::split_mesh(state_->mesh, scene);
}

void Renderer::set_moving_boxes(const std::vector<Box>& boxes) {
  Scene only_boxes;  // no floor cells: an empty floor rectangle
  only_boxes.floor_min_x_m = only_boxes.floor_max_x_m = 0;
  only_boxes.floor_min_y_m = only_boxes.floor_max_y_m = 0;
  only_boxes.boxes = boxes;
  state_->moving = detail::build_mesh(only_boxes);
}

Renderer::~Renderer() = default;
Renderer::Renderer(Renderer&&) noexcept = default;
Renderer& Renderer::operator=(Renderer&&) noexcept = default;

const CameraModel& Renderer::model() const { return state_->model; }

int Renderer::triangles_drawn() const { return state_->triangles_drawn; }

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
  detail::begin_frame(s.scene, s.model, pose);
  const bool inside = s.scene.enclosure && detail::camera_inside(*s.scene.enclosure, s.model, pose);
  s.triangles_drawn = detail::draw_lists(s.mesh.vertices, s.lists, inside);
  s.triangles_drawn += detail::draw_soup(s.moving);
  s.context->read_rgb(rgb);
}

}  // namespace dcabot::render
