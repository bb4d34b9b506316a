#pragma once
// `dcabot export RUN_DIR --rosbag FILE`: a run folder as a ROS 1 bag, for RViz,
// rqt_bag, PlotJuggler and Foxglove. Stamps are the run's simulated time.
// Topics (README, "A run in ROS tools"): /odom, /ground_truth, /tf, /tf_static,
// /dca/signals, /dca/antigen_map from stream.bin, presentations.csv and the
// theoretical model; /scan, /sonar and /camera/image/compressed from the raw
// sensors of a run made with --record-sensors (sensors.bin, camera.avi); the
// camera's from the JPEGs of --record-camera instead whenever the folder has
// them (camera.mjpeg: the bytes as recorded, not encoded again).
#include <cstdint>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

namespace dcabot::bag {

struct ExportResult {
  std::map<std::string, std::uint64_t> messages;  ///< per topic
  std::vector<std::string> missing;               ///< what the run folder lacked, one sentence each
  double first_s{0}, last_s{0};                   ///< the stream's first and last cycle times
};

/// Writes `bag_file` (as bag_file + ".tmp", renamed when whole). InputError when
/// the folder is not a run (no config.yaml or stream.bin) or its files are damaged.
ExportResult export_rosbag(const std::filesystem::path& run_dir,
                           const std::filesystem::path& bag_file);

}  // namespace dcabot::bag
