#pragma once
// A scenario: the pen, its obstacles, the light and the robot's start pose.
// Pen frame: origin at the inner lower-left corner, x right, y up, metres;
// headings in degrees counter-clockwise from +x.
#include <optional>
#include <string>
#include <vector>

#include "dcabot/common/schema.hpp"
#include "dcabot/config/events.hpp"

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
  bool present{true};     ///< there at the start (false: an appear event brings it)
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
  bool present{true};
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
  std::vector<EventSpec> events;  ///< changes of the world during a run (config/events.hpp)
  Rgb floor_colour{0.35, 0.35, 0.35};
  LightSpec light{};
  Pose2 start{};
  /// Inner bounds of the arena (the pen, or the walls' bounding box).
  double min_x_m{0}, min_y_m{0}, max_x_m{3}, max_y_m{3};
};

// The schema of a scenario file (common/schema.hpp). It describes the file:
// `walls` there are the walls besides the pen's; after_reading() then puts
// the pen's four walls first and sets the arena bounds, and before_writing()
// takes them out again.

namespace scenario_ranges {
inline constexpr schema::Range kCoordinate{-100, 100};  ///< pen frame, m
inline constexpr schema::Range kSize{0.01, 20};         ///< an object's extent, m
inline constexpr schema::Range kHeight{0.01, 5};        ///< above the floor, m
inline constexpr schema::Range kAngle{-360, 360};       ///< deg
inline constexpr schema::Range kChannel{0, 255};        ///< a colour channel in the file
inline constexpr schema::Size kObjects{0, 1000};        ///< items of a list of objects
}  // namespace scenario_ranges

/// An object's name is a field of events.csv and latency.csv: no CSV quoting.
inline bool plain_name(const std::string& name) {
  return name.find_first_of(",\"\n\r") == std::string::npos;
}
inline constexpr const char* kPlainNameRule =
    "a name may not hold a comma, a double quote or a line break (it is a field of events.csv)";

template <class Archive>
void visit(Archive& a, CylinderSpec& c) {
  using namespace scenario_ranges;
  a(c.name, "name", {.size = {1, 200}, .required = true, .help = "unique among cylinders"});
  a.check(plain_name(c.name), "name", kPlainNameRule);
  a(c.x_m, "x_m", {.unit = "m", .range = kCoordinate, .required = true, .help = "centre"});
  a(c.y_m, "y_m", {.unit = "m", .range = kCoordinate, .required = true, .help = "centre"});
  a(c.radius_m, "radius_m", {.unit = "m", .range = {0.01, 10}, .help = "radius"});
  a(c.height_m, "height_m", {.unit = "m", .range = kHeight, .help = "height"});
  a(c.colour, "colour", {.range = kChannel, .help = "[r, g, b], 0..255"});
  a(c.anomalous, "anomalous", {.help = "the theoretical model's dangerous object"});
  a(c.present, "present",
    {.since = 2, .help = "there at the start (false: until an appear event)"});
}

template <class Archive>
void visit(Archive& a, BoxSpec& b) {
  using namespace scenario_ranges;
  a(b.name, "name", {.size = {1, 200}, .required = true, .help = "unique among boxes"});
  a.check(plain_name(b.name), "name", kPlainNameRule);
  a(b.x_m, "x_m", {.unit = "m", .range = kCoordinate, .required = true, .help = "centre"});
  a(b.y_m, "y_m", {.unit = "m", .range = kCoordinate, .required = true, .help = "centre"});
  a(b.size_x_m, "size_x_m", {.unit = "m", .range = kSize, .help = "extent along its own x"});
  a(b.size_y_m, "size_y_m", {.unit = "m", .range = kSize, .help = "extent along its own y"});
  a(b.height_m, "height_m", {.unit = "m", .range = kHeight, .help = "height"});
  a(b.yaw_deg, "yaw_deg", {.unit = "deg", .range = kAngle, .help = "rotation, CCW from +x"});
  a(b.colour, "colour", {.range = kChannel, .help = "[r, g, b], 0..255"});
  a(b.anomalous, "anomalous", {.help = "the theoretical model's dangerous object"});
  a(b.present, "present",
    {.since = 2, .help = "there at the start (false: until an appear event)"});
}

template <class Archive>
void visit(Archive& a, WallSpec& w) {
  using namespace scenario_ranges;
  a(w.name, "name", {.size = {1, 200}, .required = true, .help = "unique among walls"});
  a(w.x0_m, "x0_m", {.unit = "m", .range = kCoordinate, .required = true, .help = "one end"});
  a(w.y0_m, "y0_m", {.unit = "m", .range = kCoordinate, .required = true, .help = "one end"});
  a(w.x1_m, "x1_m", {.unit = "m", .range = kCoordinate, .required = true, .help = "other end"});
  a(w.y1_m, "y1_m", {.unit = "m", .range = kCoordinate, .required = true, .help = "other end"});
  a(w.thickness_m, "thickness_m", {.unit = "m", .range = {0.01, 1}, .help = "to both sides"});
  a(w.height_m, "height_m", {.unit = "m", .range = kHeight, .help = "height"});
  a(w.colour, "colour", {.range = kChannel, .help = "[r, g, b], 0..255"});
  a.check(w.x0_m != w.x1_m || w.y0_m != w.y1_m, "", "a wall needs two distinct end points");
}

template <class Archive>
void visit(Archive& a, PenSpec& p) {
  a(p.width_m, "width_m", {.unit = "m", .range = {0.5, 100}, .help = "inside, along x"});
  a(p.depth_m, "depth_m", {.unit = "m", .range = {0.5, 100}, .help = "inside, along y"});
  a(p.wall_height_m, "wall_height_m", {.unit = "m", .range = {0.05, 5}, .help = "wall height"});
  a(p.wall_thickness_m, "wall_thickness_m",
    {.unit = "m", .range = {0.01, 1}, .help = "wall thickness"});
  a(p.colour, "colour", {.range = scenario_ranges::kChannel, .help = "[r, g, b], 0..255"});
}

template <class Archive>
void visit(Archive& a, LightSpec& l) {
  using namespace scenario_ranges;
  a(l.x_m, "x_m", {.unit = "m", .range = kCoordinate, .help = "point light position"});
  a(l.y_m, "y_m", {.unit = "m", .range = kCoordinate, .help = "point light position"});
  a(l.z_m, "z_m", {.unit = "m", .range = {0.1, 100}, .help = "height above the floor"});
  a(l.ambient, "ambient", {.range = {0, 1}, .help = "ambient share"});
  a(l.diffuse, "diffuse", {.range = {0, 1}, .help = "diffuse share"});
}

template <class Archive>
void visit(Archive& a, Pose2& p) {
  using namespace scenario_ranges;
  a(p.x_m, "x_m", {.unit = "m", .range = kCoordinate, .required = true, .help = "pen frame"});
  a(p.y_m, "y_m", {.unit = "m", .range = kCoordinate, .required = true, .help = "pen frame"});
  a(p.heading_deg, "heading_deg",
    {.unit = "deg", .range = kAngle, .help = "counter-clockwise from +x"});
}

/// The first broken geometric rule of a scenario in file form (names unique,
/// walls inside a pen, objects inside the arena and apart, arena size).
std::optional<schema::Problem> geometry_problem(const ScenarioSpec& file_form);

template <class Archive>
void visit(Archive& a, ScenarioSpec& s) {
  using namespace scenario_ranges;
  a(s.name, "name", {.size = {1, 200}, .required = true, .help = "label (stream header, figures)"});
  a(s.pen, "pen", {.help = "a rectangular pen: four walls around [0, width_m] x [0, depth_m]"});
  a(s.walls, "walls",
    {.size = kObjects, .flow = true, .help = "wall segments besides the pen's (inside it)"});
  a(s.cylinders, "cylinders", {.size = kObjects, .flow = true, .help = "vertical cylinders"});
  a(s.boxes, "boxes", {.size = kObjects, .flow = true, .help = "boxes, rotated by yaw_deg"});
  a(s.floor_colour, "floor_colour", {.range = kChannel, .help = "[r, g, b], 0..255"});
  a(s.light, "light", {.flow = true, .help = "the point light"});
  a(s.start, "start", {.required = true, .flow = true, .help = "the robot's start pose"});
  a(s.events, "events",
    {.size = {0, 1000},
     .flow = true,
     .since = 2,
     .help = "objects that appear, disappear, move or follow waypoints, and mark changes"});
  a.check_with([&] { return geometry_problem(s); });
}

/// After a scenario is read: the pen's four walls first in `walls`, and the arena bounds.
void after_reading(ScenarioSpec& s);
/// The scenario as a file gives it (without the pen's generated walls).
ScenarioSpec before_writing(const ScenarioSpec& s);

}  // namespace dcabot::config
