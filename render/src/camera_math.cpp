#include "camera_math.hpp"

#include <cmath>
#include <numbers>

#include "dcabot/render/renderer.hpp"

namespace dcabot::render {
namespace detail {
namespace {

double dot(const Vec3& a, const Vec3& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }

}  // namespace

CameraAxes camera_axes(const CameraPose& pose) {
  const double cy = std::cos(pose.yaw_rad), sy = std::sin(pose.yaw_rad);
  const double cp = std::cos(pose.pitch_rad), sp = std::sin(pose.pitch_rad);
  CameraAxes axes;
  axes.forward = {cp * cy, cp * sy, sp};
  axes.right = {sy, -cy, 0.0};
  axes.up = {-sp * cy, -sp * sy, cp};
  return axes;
}

double focal_px(const CameraModel& model) {
  const double half_fov_rad = 0.5 * model.hfov_deg * std::numbers::pi / 180.0;
  return 0.5 * model.width_px / std::tan(half_fov_rad);
}

Mat4 view_matrix(const CameraPose& pose) {
  const CameraAxes axes = camera_axes(pose);
  const Vec3 eye{pose.x_m, pose.y_m, pose.z_m};
  const Vec3 back{-axes.forward[0], -axes.forward[1], -axes.forward[2]};
  Mat4 m{};
  // Rows are the eye axes in world coordinates; stored column-major.
  const Vec3* rows[3] = {&axes.right, &axes.up, &back};
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) m[c * 4 + r] = (*rows[r])[c];
    m[12 + r] = -dot(*rows[r], eye);
  }
  m[15] = 1.0;
  return m;
}

Mat4 projection_matrix(const CameraModel& model) {
  const double f = focal_px(model);
  const double n = model.near_m, fa = model.far_m;
  Mat4 m{};
  m[0] = 2.0 * f / model.width_px;
  m[5] = 2.0 * f / model.height_px;
  m[10] = -(fa + n) / (fa - n);
  m[11] = -1.0;
  m[14] = -2.0 * fa * n / (fa - n);
  return m;
}

}  // namespace detail

std::optional<Pixel> project(const CameraModel& model, const CameraPose& pose, double x_m,
                             double y_m, double z_m) {
  const detail::CameraAxes axes = detail::camera_axes(pose);
  const detail::Vec3 d{x_m - pose.x_m, y_m - pose.y_m, z_m - pose.z_m};
  const double depth_m = detail::dot(d, axes.forward);
  if (depth_m <= 0.0) return std::nullopt;
  const double f = detail::focal_px(model);
  const Pixel p{0.5 * model.width_px + f * detail::dot(d, axes.right) / depth_m,
                0.5 * model.height_px - f * detail::dot(d, axes.up) / depth_m};
  const bool inside = p.u >= 0.0 && p.u <= model.width_px && p.v >= 0.0 && p.v <= model.height_px;
  if (!inside) return std::nullopt;
  return p;
}

}  // namespace dcabot::render
