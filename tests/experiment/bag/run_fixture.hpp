#pragma once
// A short simulated run exported as a bag, behind standard types: the bag tests
// read it with ROS 1's headers, which need C++17 (run_fixture.cpp is C++20).
#include <cstdint>
#include <map>
#include <string>
#include <vector>

namespace dcabot::bag::testing {

struct ExportedRun {
  std::string dir;  ///< the run folder
  std::string bag;  ///< the bag exported from it
  std::uint64_t cycles{0};
  double first_s{0}, last_s{0};                   ///< the stream's first and last cycle
  std::map<std::string, std::uint64_t> messages;  ///< export's own count per topic
  std::vector<std::string> missing;
};

/// A `duration_s` run of experiments.yaml (M030, run 0), with or without its raw
/// sensors and its JPEGs (--record-camera), exported to DIR/run.bag. Made once
/// per process and arguments.
const ExportedRun& exported_run(double duration_s, bool record_sensors, bool record_camera = false);

}  // namespace dcabot::bag::testing
