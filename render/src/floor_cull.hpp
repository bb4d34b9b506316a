#pragma once
// Which floor cells a camera inside an Enclosure cannot see. Why it is exact:
// a ray from a camera inside the pen and below the wall tops that reaches the
// floor beyond the walls leaves the pen through a wall's inner face, below the
// camera and above the floor, so that face is nearer on the same pixel and
// wins the depth test; the floor cell never shows, and leaving it out changes
// no pixel. The margins keep the face's pixel coverage and its depth clear of
// rasterisation and depth rounding.
#include <vector>

#include "dcabot/render/scene.hpp"
#include "mesh.hpp"

namespace dcabot::render::detail {

/// A floor cell this far (or more) beyond the walls' outer faces is left out.
inline constexpr double kHiddenCellMarginM = 0.25;
/// The camera keeps this much more than the near plane needs from a wall face,
/// and this much below the wall tops.
inline constexpr double kCameraMarginM = 0.01;
inline constexpr double kBelowTopMarginM = 0.05;

/// Whether the cell lies wholly kHiddenCellMarginM or more beyond the walls' outer faces.
bool cell_beyond_walls(const Enclosure& pen, const FloorCell& cell);

/// Whether the camera is inside the pen, far enough from every inner face that
/// the near plane clips no face in view, and between the floor and the wall tops.
bool camera_inside(const Enclosure& pen, const CameraModel& model, const CameraPose& pose);

}  // namespace dcabot::render::detail
