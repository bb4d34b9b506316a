#pragma once
// The ROS 1 side of `dcabot export --rosbag`, behind plain standard types: ROS 1's
// message headers need C++17 (they use std::allocator<void>::rebind), so only
// ros1_writer.cpp includes them, compiled as C++17; the rest of dcabot stays C++20.
#include <cstdint>
#include <map>
#include <memory>
#include <string>
#include <vector>

namespace dcabot::bag {

/// A planar pose: x, y (m), yaw (rad), counter-clockwise.
struct Pose2d {
  double x_m{0}, y_m{0}, yaw_rad{0};
};

/// sensor_msgs/LaserScan.
struct Scan {
  double stamp_s{0};
  double angle_min_rad{0}, angle_increment_rad{0}, range_max_m{0}, scan_time_s{0};
  std::vector<float> range_m;
};

/// sensor_msgs/Range of one sonar transducer (frame sonar_<index>).
struct SonarRange {
  double stamp_s{0};
  int index{0};
  double range_m{0}, range_min_m{0}, range_max_m{0}, cone_rad{0};
};

/// nav_msgs/Odometry: a pose and the measured velocities in the child frame.
struct Odometry {
  double stamp_s{0};
  Pose2d pose;
  double v_mps{0}, omega_radps{0};
};

/// geometry_msgs/TransformStamped: parent -> child, a planar pose at a height,
/// pitched about the child's y axis (the camera's tilt; positive looks down).
struct Transform {
  std::string parent, child;
  Pose2d pose;
  double z_m{0}, pitch_rad{0};
};

/// One antigen type on the map: a wedge (a circle's sector) around a square's centre.
struct Wedge {
  double cx_m{0}, cy_m{0}, radius_m{0}, from_rad{0}, to_rad{0};
  std::uint32_t rgb{0};  ///< 0xRRGGBB
};

/// Writes a bag (uncompressed, ROS 1 format 2.0). Stamps are simulated time in
/// seconds; every message's bag time is its header's stamp. Throws
/// std::runtime_error when the file cannot be written.
class Ros1Writer {
 public:
  explicit Ros1Writer(const std::string& file);
  ~Ros1Writer();
  Ros1Writer(const Ros1Writer&) = delete;
  Ros1Writer& operator=(const Ros1Writer&) = delete;

  void scan(const std::string& topic, const Scan& scan);
  void sonar(const std::string& topic, const SonarRange& range);
  void odometry(const std::string& topic, const std::string& frame, const std::string& child,
                const Odometry& odometry);
  void transforms(const std::string& topic, double stamp_s, const std::vector<Transform>& tfs);
  /// sensor_msgs/CompressedImage (format "jpeg", "png").
  void image(const std::string& topic, double stamp_s, const std::string& format,
             const std::vector<std::uint8_t>& data);
  /// std_msgs/Float64MultiArray: one dimension labelled `label`, the values in order.
  void values(const std::string& topic, double stamp_s, const std::string& label,
              const std::vector<double>& values);
  /// visualization_msgs/MarkerArray: one TRIANGLE_LIST marker of every wedge (in `frame`).
  void wedges(const std::string& topic, double stamp_s, const std::string& frame,
              const std::string& ns, const std::vector<Wedge>& wedges);
  /// Messages written per topic.
  const std::map<std::string, std::uint64_t>& counts() const;
  /// Finishes the file (the index); the destructor closes it too.
  void close();

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace dcabot::bag
