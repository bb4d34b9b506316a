#pragma once
// A run's per-cycle stream (stream.bin): what the classifier and the analysis
// consume, recorded once so the DCA can be replayed on it with other
// parameters. Format in experiment/STREAM-FORMAT.md.
#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "dcabot/config/spec.hpp"
#include "dcabot/experiment/run.hpp"

namespace dcabot::experiment {

inline constexpr const char* kStreamFile = "stream.bin";
inline constexpr std::uint32_t kStreamVersion = 1;
inline constexpr std::size_t kStreamRecordBytes = 128;

/// One control cycle as the controller sensed it (exact doubles, so a replay
/// feeds the DCA the very same numbers).
struct StreamRecord {
  double t_s{0};               ///< frame time, s
  double pamp{0};              ///< 0..100, as the run's DCA saw it
  double danger{0};            ///< 0..100
  double safe{0};              ///< 0..100
  double area_px{0};           ///< largest pink region, px (PAMP = area x scale)
  double v_mps{0};             ///< measured translational velocity, m/s
  double omega_radps{0};       ///< measured rotational velocity, rad/s
  double dr_x_m{0};            ///< dead-reckoned pose, pen frame, m
  double dr_y_m{0};            ///< m
  double dr_heading_deg{0};    ///< [0, 360)
  double true_x_m{0};          ///< true pose (the dead-reckoned one without ground truth), m
  double true_y_m{0};          ///< m
  double true_heading_deg{0};  ///< degrees, as the simulator reports it
  std::uint64_t antigen{0};    ///< the robot's antigen (dead-reckoned pose)
  std::int32_t copies{0};      ///< equation 2
  std::int32_t behaviour{0};   ///< robot::BehaviourId that won the cycle
  std::uint64_t reserved{0};   ///< zero in version 1
  bool operator==(const StreamRecord&) const = default;
};

/// The stream's text header: where it came from and how to replay it.
struct StreamHeader {
  std::string source;        ///< "sim" or "p3dx"
  std::string scenario;      ///< scenario name
  std::string config_hash;   ///< stream_config_hash(config, stream) of the run
  std::string sensors_hash;  ///< with --record-sensors: the sensors-level hash; else ""
  std::uint64_t experiment_seed{0};
  RunKey key{};  ///< the run that recorded it (median and run index)
  RunSeeds seeds{};
  double period_s{0.1};      ///< control period, s
  bool ground_truth{false};  ///< true pose columns are the simulator's
  int collisions{0};         ///< contacts the simulator counted during the run
  bool operator==(const StreamHeader&) const = default;
};

struct Stream {
  StreamHeader header;
  std::vector<StreamRecord> records;
};

/// stream.bin's bytes (little-endian, whatever the host).
std::string encode_stream(const Stream& stream);
/// Throws InputError naming `name` for a bad magic, version, size or header.
Stream decode_stream(std::string_view bytes, const std::string& name);
Stream read_stream(const std::filesystem::path& file);

/// What a stream replay may vary: every key but these must equal the
/// recording's. Stream: dca.*, analysis.*, sweep.*, the sweep's median list
/// and run count and output, robot.antigen.*, robot.vision.pamp_scale.
/// Sensors (a --record-sensors run): also robot.vision.* and robot.signals.*.
enum class ReplayLevel { stream, sensors };

/// FNV-1a 64 of the resolved YAML (config::to_yaml) with the keys that the
/// level lets a replay vary reset to their defaults, as "fnv1a64:<16 hex>".
std::string stream_config_hash(const config::Config& config, ReplayLevel level);

}  // namespace dcabot::experiment
