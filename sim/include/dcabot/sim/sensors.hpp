#pragma once
// Range sensors and wheel encoders on a World. A null or empty noise
// generator means noise off: no draws at all, exact readings.
#include <Eigen/Core>
#include <cstddef>
#include <optional>
#include <vector>

#include "dcabot/common/rng.hpp"
#include "dcabot/config/spec.hpp"
#include "dcabot/robot_io/device.hpp"
#include "dcabot/sim/world.hpp"

namespace dcabot::sim {

/// One SICK LMS200 scan from robot `robot_index`'s current pose (Bullet ray casts,
/// closest hit, the robot's own body excluded; the other robots seen).
robot::LaserScan scan_laser(const World& world, std::size_t robot_index,
                            const config::LaserSpec& spec, double stamp_s, Rng* noise);
/// Robot 0's scan.
inline robot::LaserScan scan_laser(const World& world, const config::LaserSpec& spec,
                                   double stamp_s, Rng* noise) {
  return scan_laser(world, 0, spec, stamp_s, noise);
}

/// The sonar ring. Each transducer casts a cone of rays (centre + rings at
/// fractions of the half-angle, spread in azimuth and elevation) and reports
/// the nearest echo, clipped to [range_min_m, range_max_m]; no echo: range_max_m.
/// The floor gives no echo (its return is specular, as on the real robot).
class SonarRing {
 public:
  explicit SonarRing(const config::SonarSpec& spec);
  /// Range (m) heard by transducer `index` of robot `robot_index` from its current pose.
  double fire(const World& world, std::size_t robot_index, int index, Rng* noise) const;
  /// Robot 0's transducer.
  double fire(const World& world, int index, Rng* noise) const {
    return fire(world, 0, index, noise);
  }
  /// Unit ray directions in the transducer frame (x along its axis, z up).
  const std::vector<Eigen::Vector3d>& cone() const { return cone_; }
  int count() const { return static_cast<int>(spec_.transducers.size()); }

 private:
  config::SonarSpec spec_;
  std::vector<Eigen::Vector3d> cone_;
};

/// Cumulative wheel ticks. They count the wheel's own rotation (commanded
/// travel), so a wheel spinning against a wall still counts. Error model:
/// ticks = travel * (1 + scale error, drawn once) * (1 + slip, drawn per step).
class Encoders {
 public:
  Encoders(const config::BodySpec& body, const config::EncoderSpec& spec, std::optional<Rng> noise);
  /// Adds one step's commanded wheel travel (m, forward positive).
  void advance(double left_m, double right_m);
  robot::EncoderReading reading(double stamp_s) const;
  double left_scale() const { return scale_[0]; }   ///< 1 + drawn systematic error
  double right_scale() const { return scale_[1]; }  ///< 1 + drawn systematic error
  double ticks_per_m() const { return ticks_per_m_; }

 private:
  config::EncoderSpec spec_;
  std::optional<Rng> noise_;
  double ticks_per_m_{0};
  double scale_[2]{1.0, 1.0};
  double ticks_[2]{0.0, 0.0};  ///< exact accumulated counts; readings floor them
};

}  // namespace dcabot::sim
