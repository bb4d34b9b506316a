#pragma once
// One look at the world from a placed robot (what `dcabot sense` shows):
// a laser scan, all 16 sonars fired once, a camera frame and a top-down map.
#include <cstdint>
#include <filesystem>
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

/// Top-down picture (about 800 px on its long side) as PNG bytes: pen, walls,
/// obstacles in their colours with names, the robot, laser rays, sonar cones,
/// a scale bar and a legend.
std::vector<std::uint8_t> map_png(const config::Config& config, const Snapshot& snapshot);
std::vector<std::uint8_t> camera_png(const robot::CameraImage& image);

/// Writes laser.csv, sonar.csv, camera.png (if any) and map.png into `dir`.
void write_snapshot(const std::filesystem::path& dir, const config::Config& config,
                    const Snapshot& snapshot);

}  // namespace dcabot::sim
