// Scene building and the camera pose on the robot.
#include "dcabot/sim/camera.hpp"

#include <cmath>

#include "dcabot/common/units.hpp"

namespace dcabot::sim {
namespace {

render::Colour colour(const config::Rgb& c) {
  return {static_cast<float>(c.r), static_cast<float>(c.g), static_cast<float>(c.b)};
}

}  // namespace

render::Scene scene_from_scenario(const config::ScenarioSpec& scenario) {
  render::Scene scene;
  const double pad_m = 2.0;  // floor beyond the walls, as in the physics world
  scene.floor_min_x_m = scenario.min_x_m - pad_m;
  scene.floor_min_y_m = scenario.min_y_m - pad_m;
  scene.floor_max_x_m = scenario.max_x_m + pad_m;
  scene.floor_max_y_m = scenario.max_y_m + pad_m;
  scene.floor_colour = colour(scenario.floor_colour);
  for (const auto& w : scenario.walls) {
    const double dx = w.x1_m - w.x0_m, dy = w.y1_m - w.y0_m;
    scene.boxes.push_back({(w.x0_m + w.x1_m) / 2, (w.y0_m + w.y1_m) / 2, w.height_m / 2,
                           std::hypot(dx, dy), w.thickness_m, w.height_m, std::atan2(dy, dx),
                           colour(w.colour)});
  }
  for (const auto& b : scenario.boxes) {
    if (!b.present) continue;
    scene.boxes.push_back({b.x_m, b.y_m, b.height_m / 2, b.size_x_m, b.size_y_m, b.height_m,
                           b.yaw_deg * kRadPerDeg, colour(b.colour)});
  }
  for (const auto& c : scenario.cylinders) {
    if (!c.present) continue;
    scene.cylinders.push_back({c.x_m, c.y_m, c.radius_m, c.height_m, colour(c.colour)});
  }
  if (scenario.pen) {  // its four walls (the first in `walls`) close [0, width] x [0, depth]
    const config::PenSpec& pen = *scenario.pen;
    scene.enclosure = render::Enclosure{
        0.0, 0.0, pen.width_m, pen.depth_m, pen.wall_height_m, pen.wall_thickness_m};
  }
  const auto& l = scenario.light;
  scene.light = {l.x_m, l.y_m, l.z_m, static_cast<float>(l.ambient), static_cast<float>(l.diffuse)};
  return scene;
}

render::CameraPose camera_pose(const config::CameraSpec& spec, const config::Pose2& pose) {
  const double yaw_rad = pose.heading_deg * kRadPerDeg;
  return {pose.x_m + spec.mount_x_m * std::cos(yaw_rad),
          pose.y_m + spec.mount_x_m * std::sin(yaw_rad), spec.mount_z_m, yaw_rad,
          spec.tilt_deg * kRadPerDeg};
}

render::CameraModel camera_model(const config::CameraSpec& spec) {
  render::CameraModel model;
  model.width_px = spec.width_px;
  model.height_px = spec.height_px;
  model.hfov_deg = spec.hfov_deg;
  return model;
}

SimCamera::SimCamera(const config::ScenarioSpec& scenario, const config::CameraSpec& spec)
    : SimCamera(scene_from_scenario(scenario), spec) {}

SimCamera::SimCamera(const render::Scene& scene, const config::CameraSpec& spec)
    : spec_(spec),
      renderer_(scene, camera_model(spec),
                render::make_osmesa_context(spec.width_px, spec.height_px)) {}

robot::CameraImage SimCamera::capture(const config::Pose2& pose, double stamp_s) {
  // The renderer writes straight into the frame's buffer.
  const int w = spec_.width_px, h = spec_.height_px;
  robot::CameraImage image{stamp_s, w, h, {}};
  image.rgb.resize(static_cast<std::size_t>(w) * static_cast<std::size_t>(h) * 3);
  renderer_.render(camera_pose(spec_, pose), image.rgb);
  return image;
}

}  // namespace dcabot::sim
