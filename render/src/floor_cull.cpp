#include "floor_cull.hpp"

#include <cmath>
#include <numbers>

namespace dcabot::render::detail {

bool cell_beyond_walls(const Enclosure& pen, const FloorCell& cell) {
  const double out_m = pen.thickness_m + kHiddenCellMarginM;
  return cell.max_x_m <= pen.min_x_m - out_m || cell.min_x_m >= pen.max_x_m + out_m ||
         cell.max_y_m <= pen.min_y_m - out_m || cell.min_y_m >= pen.max_y_m + out_m;
}

bool camera_inside(const Enclosure& pen, const CameraModel& model, const CameraPose& pose) {
  // A face point on a pixel's ray lies at least the camera's distance d from
  // the face plane away, and its depth along the optical axis is at least
  // d cos(theta), theta the ray's angle to the axis (at most the half diagonal).
  const double tan_half_h = std::tan(0.5 * model.hfov_deg * std::numbers::pi / 180.0);
  const double tan_half_v = tan_half_h * model.height_px / model.width_px;
  const double cos_corner = 1.0 / std::hypot(1.0, tan_half_h, tan_half_v);
  const double clear_m = model.near_m / cos_corner + kCameraMarginM;
  return pose.x_m >= pen.min_x_m + clear_m && pose.x_m <= pen.max_x_m - clear_m &&
         pose.y_m >= pen.min_y_m + clear_m && pose.y_m <= pen.max_y_m - clear_m &&
         pose.z_m > kCameraMarginM && pose.z_m <= pen.height_m - kBelowTopMarginM;
}

}  // namespace dcabot::render::detail
