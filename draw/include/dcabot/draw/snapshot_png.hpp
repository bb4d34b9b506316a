#pragma once
// The pictures of one look at the world (sim::Snapshot, what `dcabot sense`
// shows), and the folder of files it writes.
#include <cstdint>
#include <filesystem>
#include <vector>

#include "dcabot/config/spec.hpp"
#include "dcabot/robot_io/device.hpp"
#include "dcabot/sim/snapshot.hpp"

namespace dcabot::draw {

/// Top-down picture (about 800 px on its long side) as PNG bytes: pen, walls,
/// obstacles in their colours with names, the robot, laser rays, sonar cones,
/// a scale bar and a legend.
std::vector<std::uint8_t> map_png(const config::Config& config, const sim::Snapshot& snapshot);
std::vector<std::uint8_t> camera_png(const robot::CameraImage& image);

/// Writes laser.csv, sonar.csv, camera.png (if any) and map.png into `dir`.
void write_snapshot(const std::filesystem::path& dir, const config::Config& config,
                    const sim::Snapshot& snapshot);

}  // namespace dcabot::draw
