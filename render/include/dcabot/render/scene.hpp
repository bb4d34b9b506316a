#pragma once
// What the renderer draws: plain geometry in the world frame (metres, z up).
// The renderer knows nothing of scenarios or physics; sim builds this.
#include <cstdint>
#include <optional>
#include <vector>

namespace dcabot::render {

struct Colour {
  float r{0}, g{0}, b{0};  ///< 0..1
};

/// Box with centre (cx, cy, cz), full sizes, rotated by yaw about z.
struct Box {
  double cx_m{0}, cy_m{0}, cz_m{0};
  double size_x_m{0}, size_y_m{0}, size_z_m{0};
  double yaw_rad{0};
  Colour colour{};
};

/// Vertical cylinder standing on z = 0.
struct Cylinder {
  double cx_m{0}, cy_m{0};
  double radius_m{0};
  double height_m{0};
  Colour colour{};
};

struct Light {
  double x_m{0}, y_m{0}, z_m{3};
  float ambient{0.35f};
  float diffuse{0.65f};
};

/// Walls on all four sides of the rectangle [min_x, max_x] x [min_y, max_y]
/// (their inner faces), at least thickness_m thick and height_m tall, each
/// reaching past the corners: a closed pen. From a camera inside it and below
/// the wall tops no floor beyond the walls shows, so the renderer leaves those
/// floor cells out (whole cells: every pixel stays the same).
struct Enclosure {
  double min_x_m{0}, min_y_m{0}, max_x_m{0}, max_y_m{0};
  double height_m{0};     ///< wall height above the floor
  double thickness_m{0};  ///< wall thickness beyond the inner faces
};

struct Scene {
  double floor_min_x_m{-1}, floor_min_y_m{-1}, floor_max_x_m{4}, floor_max_y_m{4};
  Colour floor_colour{0.35f, 0.35f, 0.35f};
  std::vector<Box> boxes;
  std::vector<Cylinder> cylinders;
  Light light{};
  /// Colour where nothing is drawn (0..1): a pale grey-blue that no HSV test reads as pink.
  Colour background_colour{0.62f, 0.66f, 0.72f};
  /// Set only where `boxes` really close such a pen (sim: a scenario's pen).
  std::optional<Enclosure> enclosure;
};

/// Pinhole camera: square pixels, vertical FOV follows from the aspect ratio.
struct CameraModel {
  int width_px{320};
  int height_px{240};
  double hfov_deg{48.0};
  double near_m{0.05};
  double far_m{20.0};
};

/// Camera pose: position, yaw about z (0 looks along +x), pitch (negative looks down).
struct CameraPose {
  double x_m{0}, y_m{0}, z_m{0.3};
  double yaw_rad{0};
  double pitch_rad{0};
};

/// RGB8, row-major, top row first.
struct Image {
  int width_px{0};
  int height_px{0};
  std::vector<std::uint8_t> rgb;
};

}  // namespace dcabot::render
