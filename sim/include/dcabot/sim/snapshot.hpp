#pragma once
// One look at the world from a placed robot (what `dcabot sense` shows):
// a laser scan, all 16 sonars fired once and a camera frame (draw/ makes the
// pictures and writes the files).
#include <cstdint>
#include <string>
#include <vector>

#include "dcabot/config/spec.hpp"
#include "dcabot/robot_io/device.hpp"

namespace dcabot::sim {

struct Snapshot {
  config::Pose2 pose;  ///< where the robot stands (pen frame)
  robot::LaserScan laser;
  std::vector<robot::SonarEcho> sonar;  ///< one echo per transducer, in index order
  robot::CameraImage camera;            ///< empty when the camera was off
};

/// Throws InputError when the pose is outside the arena or the body overlaps
/// an obstacle. Noise follows config.sensors.noise, seeded from `seed`.
Snapshot take_snapshot(const config::Config& config, const config::Pose2& pose, std::uint64_t seed,
                       bool camera = true);

/// `angle_deg,range_m`, one row per beam, angle relative to the heading, CCW positive.
std::string laser_csv(const robot::LaserScan& scan);
/// `index,heading_deg,range_m`, heading relative to the robot.
std::string sonar_csv(const std::vector<robot::SonarEcho>& echoes, const config::SonarSpec& spec);

}  // namespace dcabot::sim
