#pragma once
// The pinhole camera shared by project() and the GL matrices, so what GL
// draws and what project() predicts come from the same frame and focal length.
#include <array>

#include "dcabot/render/scene.hpp"

namespace dcabot::render::detail {

using Vec3 = std::array<double, 3>;
/// 4x4 matrix in OpenGL's column-major order.
using Mat4 = std::array<double, 16>;

/// Camera axes in the world frame (unit vectors, right-handed: right x up = -forward).
struct CameraAxes {
  Vec3 forward{};
  Vec3 right{};
  Vec3 up{};
};

CameraAxes camera_axes(const CameraPose& pose);

/// Focal length in pixels: (width / 2) / tan(hfov / 2).
double focal_px(const CameraModel& model);

/// World -> eye (GL convention: x right, y up, looking along -z).
Mat4 view_matrix(const CameraPose& pose);

/// Eye -> clip for the pinhole model with square pixels and the principal point
/// at the image centre.
Mat4 projection_matrix(const CameraModel& model);

}  // namespace dcabot::render::detail
