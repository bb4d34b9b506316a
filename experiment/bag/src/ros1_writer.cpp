// Compiled as C++17 (experiment/bag/CMakeLists.txt): ROS 1's headers.
#include "ros1_writer.hpp"

#include <geometry_msgs/TransformStamped.h>
#include <nav_msgs/Odometry.h>
#include <rosbag/bag.h>
#include <sensor_msgs/CompressedImage.h>
#include <sensor_msgs/LaserScan.h>
#include <sensor_msgs/Range.h>
#include <std_msgs/Float64MultiArray.h>
#include <tf2_msgs/TFMessage.h>
#include <visualization_msgs/MarkerArray.h>

#include <cmath>
#include <stdexcept>

namespace dcabot::bag {
namespace {

ros::Time stamp(double t_s) { return ros::Time(t_s); }

geometry_msgs::Quaternion yaw_pitch(double yaw_rad, double pitch_rad) {
  // Z-Y intrinsic rotation (yaw then pitch), as a unit quaternion.
  const double cy = std::cos(yaw_rad / 2), sy = std::sin(yaw_rad / 2);
  const double cp = std::cos(pitch_rad / 2), sp = std::sin(pitch_rad / 2);
  geometry_msgs::Quaternion q;
  q.w = cy * cp;
  q.x = -sy * sp;
  q.y = cy * sp;
  q.z = sy * cp;
  return q;
}

std_msgs::ColorRGBA colour(std::uint32_t rgb) {
  std_msgs::ColorRGBA c;
  c.r = static_cast<float>((rgb >> 16) & 0xff) / 255.0f;
  c.g = static_cast<float>((rgb >> 8) & 0xff) / 255.0f;
  c.b = static_cast<float>(rgb & 0xff) / 255.0f;
  c.a = 1.0f;
  return c;
}

geometry_msgs::Point point(double x_m, double y_m) {
  geometry_msgs::Point p;
  p.x = x_m;
  p.y = y_m;
  return p;
}

}  // namespace

struct Ros1Writer::Impl {
  rosbag::Bag bag;
  std::map<std::string, std::uint64_t> counts;
  template <class M>
  void write(const std::string& topic, double t_s, const M& message) {
    bag.write(topic, stamp(t_s), message);
    ++counts[topic];
  }
};

Ros1Writer::Ros1Writer(const std::string& file) : impl_(std::make_unique<Impl>()) {
  try {
    impl_->bag.open(file, rosbag::bagmode::Write);
  } catch (const rosbag::BagException& e) {
    throw std::runtime_error(file + ": " + e.what());
  }
}

Ros1Writer::~Ros1Writer() = default;

void Ros1Writer::scan(const std::string& topic, const Scan& s) {
  sensor_msgs::LaserScan m;
  m.header.stamp = stamp(s.stamp_s);
  m.header.frame_id = "laser";
  m.angle_min = static_cast<float>(s.angle_min_rad);
  m.angle_increment = static_cast<float>(s.angle_increment_rad);
  const double last = s.range_m.empty() ? 0.0 : static_cast<double>(s.range_m.size() - 1);
  m.angle_max = static_cast<float>(s.angle_min_rad + last * s.angle_increment_rad);
  m.scan_time = static_cast<float>(s.scan_time_s);
  m.range_min = 0.0f;
  m.range_max = static_cast<float>(s.range_max_m);
  m.ranges = s.range_m;
  impl_->write(topic, s.stamp_s, m);
}

void Ros1Writer::sonar(const std::string& topic, const SonarRange& r) {
  sensor_msgs::Range m;
  m.header.stamp = stamp(r.stamp_s);
  m.header.frame_id = "sonar_" + std::to_string(r.index);
  m.radiation_type = sensor_msgs::Range::ULTRASOUND;
  m.field_of_view = static_cast<float>(r.cone_rad);
  m.min_range = static_cast<float>(r.range_min_m);
  m.max_range = static_cast<float>(r.range_max_m);
  m.range = static_cast<float>(r.range_m);
  impl_->write(topic, r.stamp_s, m);
}

void Ros1Writer::odometry(const std::string& topic, const std::string& frame,
                          const std::string& child, const Odometry& o) {
  nav_msgs::Odometry m;
  m.header.stamp = stamp(o.stamp_s);
  m.header.frame_id = frame;
  m.child_frame_id = child;
  m.pose.pose.position = point(o.pose.x_m, o.pose.y_m);
  m.pose.pose.orientation = yaw_pitch(o.pose.yaw_rad, 0.0);
  m.twist.twist.linear.x = o.v_mps;
  m.twist.twist.angular.z = o.omega_radps;
  impl_->write(topic, o.stamp_s, m);
}

void Ros1Writer::transforms(const std::string& topic, double stamp_s,
                            const std::vector<Transform>& tfs) {
  tf2_msgs::TFMessage m;
  for (const Transform& t : tfs) {
    geometry_msgs::TransformStamped s;
    s.header.stamp = stamp(stamp_s);
    s.header.frame_id = t.parent;
    s.child_frame_id = t.child;
    s.transform.translation.x = t.pose.x_m;
    s.transform.translation.y = t.pose.y_m;
    s.transform.translation.z = t.z_m;
    s.transform.rotation = yaw_pitch(t.pose.yaw_rad, t.pitch_rad);
    m.transforms.push_back(s);
  }
  impl_->write(topic, stamp_s, m);
}

void Ros1Writer::image(const std::string& topic, double stamp_s, const std::string& format,
                       const std::vector<std::uint8_t>& data) {
  sensor_msgs::CompressedImage m;
  m.header.stamp = stamp(stamp_s);
  m.header.frame_id = "camera";
  m.format = format;
  m.data = data;
  impl_->write(topic, stamp_s, m);
}

void Ros1Writer::values(const std::string& topic, double stamp_s, const std::string& label,
                        const std::vector<double>& values) {
  std_msgs::Float64MultiArray m;
  std_msgs::MultiArrayDimension dim;
  dim.label = label;
  dim.size = static_cast<std::uint32_t>(values.size());
  dim.stride = dim.size;
  m.layout.dim.push_back(dim);
  m.data = values;
  impl_->write(topic, stamp_s, m);
}

void Ros1Writer::wedges(const std::string& topic, double stamp_s, const std::string& frame,
                        const std::string& ns, const std::vector<Wedge>& wedges) {
  constexpr int kSteps = 4;  // triangles per wedge
  visualization_msgs::Marker m;
  m.header.stamp = stamp(stamp_s);
  m.header.frame_id = frame;
  m.ns = ns;
  m.id = 0;
  m.type = visualization_msgs::Marker::TRIANGLE_LIST;
  m.action = visualization_msgs::Marker::ADD;
  m.pose.orientation.w = 1.0;
  m.scale.x = m.scale.y = m.scale.z = 1.0;
  m.color = colour(0xffffff);
  for (const Wedge& w : wedges) {
    const std_msgs::ColorRGBA c = colour(w.rgb);
    for (int k = 0; k < kSteps; ++k) {
      const double a0 = w.from_rad + (w.to_rad - w.from_rad) * k / kSteps;
      const double a1 = w.from_rad + (w.to_rad - w.from_rad) * (k + 1) / kSteps;
      m.points.push_back(point(w.cx_m, w.cy_m));
      m.points.push_back(
          point(w.cx_m + w.radius_m * std::cos(a0), w.cy_m + w.radius_m * std::sin(a0)));
      m.points.push_back(
          point(w.cx_m + w.radius_m * std::cos(a1), w.cy_m + w.radius_m * std::sin(a1)));
      for (int v = 0; v < 3; ++v) m.colors.push_back(c);
    }
  }
  visualization_msgs::MarkerArray a;
  a.markers.push_back(m);
  impl_->write(topic, stamp_s, a);
}

const std::map<std::string, std::uint64_t>& Ros1Writer::counts() const { return impl_->counts; }

void Ros1Writer::close() { impl_->bag.close(); }

}  // namespace dcabot::bag
