#pragma once
// A scenario: the pen, its obstacles, the light and the robot's start pose.
// Pen frame: origin at the inner lower-left corner, x right, y up, metres;
// headings in degrees counter-clockwise from +x.
#include <optional>
#include <string>
#include <vector>

namespace dcabot::config {

/// Colour with channels in 0..1 (YAML gives 0..255 integers).
struct Rgb {
  double r{0}, g{0}, b{0};
  bool operator==(const Rgb&) const = default;
};

struct Pose2 {
  double x_m{0};
  double y_m{0};
  double heading_deg{0};
};

/// A vertical cylinder standing on the floor.
struct CylinderSpec {
  std::string name;
  double x_m{0}, y_m{0};  ///< centre on the floor
  double radius_m{0.1};
  double height_m{0.25};
  Rgb colour{1.0, 0.41, 0.71};
  bool anomalous{false};  ///< the theoretical model's "dangerous" object
};

/// An axis-aligned-then-rotated box standing on the floor.
struct BoxSpec {
  std::string name;
  double x_m{0}, y_m{0};  ///< centre on the floor
  double size_x_m{0.2}, size_y_m{0.2};
  double height_m{0.3};
  double yaw_deg{0};
  Rgb colour{0.5, 0.5, 0.5};
  bool anomalous{false};
};

/// A wall segment from (x0, y0) to (x1, y1); thickness extends to both sides.
struct WallSpec {
  std::string name;
  double x0_m{0}, y0_m{0}, x1_m{0}, y1_m{0};
  double thickness_m{0.05};
  double height_m{0.5};
  Rgb colour{0.8, 0.8, 0.78};
};

/// A rectangular pen: four walls around [0, width] x [0, depth].
struct PenSpec {
  double width_m{3.0};
  double depth_m{3.0};
  double wall_height_m{0.5};
  double wall_thickness_m{0.05};
  Rgb colour{0.8, 0.8, 0.78};
};

struct LightSpec {
  double x_m{1.5}, y_m{1.5}, z_m{3.0};  ///< point light position
  double ambient{0.35};                 ///< 0..1
  double diffuse{0.65};                 ///< 0..1
};

struct ScenarioSpec {
  std::string name;
  std::string source_file;      ///< absolute path it was read from
  std::optional<PenSpec> pen;   ///< as given; its walls are also in `walls`
  std::vector<WallSpec> walls;  ///< every wall, the pen's first
  std::vector<CylinderSpec> cylinders;
  std::vector<BoxSpec> boxes;
  Rgb floor_colour{0.35, 0.35, 0.35};
  LightSpec light{};
  Pose2 start{};
  /// Inner bounds of the arena (the pen, or the walls' bounding box).
  double min_x_m{0}, min_y_m{0}, max_x_m{3}, max_y_m{3};
};

}  // namespace dcabot::config
