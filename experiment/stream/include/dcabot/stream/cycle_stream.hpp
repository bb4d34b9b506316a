#pragma once
// A run's per-cycle stream (stream.bin): what the classifier and the analysis
// consume, recorded as the run goes so the DCA can be replayed on it with
// other parameters, and so an interrupted run keeps what it recorded. Format
// (version 2: checked blocks) in experiment/stream/STREAM-FORMAT.md.
#include <cstdint>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "dcabot/common/schema.hpp"
#include "dcabot/config/spec.hpp"
#include "dcabot/robot/cycle_record.hpp"
#include "dcabot/stream/run_key.hpp"

namespace dcabot::experiment {

inline constexpr const char* kStreamFile = "stream.bin";
inline constexpr std::uint32_t kStreamVersion = 2;
inline constexpr std::size_t kStreamRecordBytes = 128;
/// A stream whose header has `estimate: true` (a localiser other than dead
/// reckoning made the antigen) appends the believed pose to every record.
inline constexpr std::size_t kStreamEstimateRecordBytes = 152;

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
  std::int32_t copies{0};      ///< equation 2: 2..102
  std::int32_t behaviour{0};   ///< robot::BehaviourId that won the cycle
  std::uint64_t reserved{0};   ///< zero
  double est_x_m{0};           ///< believed pose (the antigen's), m; = dr_x_m without `estimate`
  double est_y_m{0};           ///< m
  double est_heading_deg{0};   ///< [0, 360)
  bool operator==(const StreamRecord&) const = default;
};

/// A cycle as the stream keeps it: the record's numbers and the true pose
/// (the dead-reckoned one without ground truth).
StreamRecord stream_record(const robot::CycleRecord& record, const config::Pose2& true_pose);

/// The cycle a Controller recorded, rebuilt from the stream by
/// robot::cycle_record with `robot`'s antigen grid and PAMP scale (the same
/// function, so unchanged keys give the very same numbers), its behaviour as
/// recorded; no command and no presentations. With robot.pamp.source
/// normal_model the PAMP is the recorded one (the laser ranges it came from
/// are not in the stream; robot.pamp is sensors-level, so it is the recording's).
robot::CycleRecord stream_cycle(const StreamRecord& record, std::uint64_t cycle,
                                const config::RobotSpec& robot);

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
  /// Records carry est_* (robot.localisation.method other than dead_reckoning;
  /// the header then also names seeds.localisation). Without it the
  /// dead-reckoned pose is the believed one, and the file is as before.
  bool estimate{false};
  /// Contacts the simulator counted during the run: written in the end block,
  /// so 0 for a stream that was cut short.
  int collisions{0};
  bool operator==(const StreamHeader&) const = default;
};

/// Bytes per record and the `fields:` layout text the header's `estimate` implies.
std::size_t stream_record_bytes(const StreamHeader& h);
std::string stream_fields_text(const StreamHeader& h);

/// The header's keys in file order (schema.hpp), written and read by the
/// line archives of schema_lines.hpp. record_bytes and fields follow from
/// `estimate` and are checked on reading; estimate and seed_localisation are
/// written only for a run with a localiser (so a dead-reckoning stream keeps its bytes).
template <class A>
void visit(A& a, StreamHeader& h) {
  a(h.source, "source", {.help = "sim or p3dx"});
  a(h.scenario, "scenario", {.help = "the scenario's name"});
  a(h.config_hash, "config_hash", {.help = "stream_config_hash of the run"});
  a(h.sensors_hash, "sensors_hash",
    {.help = "the sensors-level hash (--record-sensors), or empty"});
  a(h.experiment_seed, "experiment_seed", {});
  a(h.key.median, "median", {.range = {0, 2147483647}});
  a(h.key.run, "run", {.range = {0, 2147483647}});
  a(h.seeds.world, "seed_world", {});
  a(h.seeds.behaviour, "seed_behaviour", {});
  a(h.seeds.dca, "seed_dca", {});
  a(h.period_s, "period_s", {.unit = "s", .range = {0, schema::kUnbounded, true}});
  a(h.ground_truth, "ground_truth", {});
  std::uint64_t record_bytes = stream_record_bytes(h);  // a reader overwrites both
  a(record_bytes, "record_bytes", {});
  std::string fields = stream_fields_text(h);
  a(fields, "fields", {});
  a(h.estimate, "estimate", {.if_set = true});
  a(h.seeds.localisation, "seed_localisation", {.omit = !h.estimate});
  const std::string bytes_rule = "not " + std::to_string(stream_record_bytes(h));
  a.check(record_bytes == stream_record_bytes(h), "record_bytes", bytes_rule);
  a.check(fields == stream_fields_text(h), "fields", "not the version 2 record layout");
}

/// Writes stream.bin while the run goes (as stream.bin.part until finish()).
class CycleStreamWriter {
 public:
  CycleStreamWriter(const std::filesystem::path& file, const StreamHeader& header);
  ~CycleStreamWriter();
  void add(const StreamRecord& record);
  /// Closes the current block and hands it to the operating system.
  void flush();
  /// The end block (with the collision count), then the file is renamed.
  void finish(int collisions);
  /// An interrupted run: the blocks so far, renamed, and no end block.
  void abandon();

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

/// Reads stream.bin a block at a time (memory of one block), checking every
/// block's checksum and every record's values (finite, in range, a known
/// behaviour, time never decreasing). Problems are InputErrors naming the
/// file and the byte offset.
class CycleStreamReader {
 public:
  /// `partial`: accept a stream that ends without its end block (cut at its
  /// last whole block); otherwise such a stream is refused.
  explicit CycleStreamReader(const std::filesystem::path& file, bool partial = false);
  ~CycleStreamReader();
  const StreamHeader& header() const;
  /// The next record; false after the last.
  bool next(StreamRecord& record);
  /// True once the end block was read.
  bool complete() const;
  std::uint64_t records_read() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

/// A whole stream in memory (tests and small tools).
struct CycleStream {
  StreamHeader header;
  std::vector<StreamRecord> records;
  bool complete{false};  ///< it had its end block
};
CycleStream read_cycle_stream(const std::filesystem::path& file, bool partial = false);
/// Writes `stream` with a block every `block_records` records (and its end block).
void write_cycle_stream(const std::filesystem::path& file, const CycleStream& stream,
                        std::size_t block_records = 10);

/// What a stream replay may vary: every key but these must equal the
/// recording's. Stream: dca.*, analysis.*, sweep.*, the sweep's median list
/// and run count and output, robot.antigen.*, robot.vision.pamp_scale.
/// Sensors (a --record-sensors run): also robot.vision.* and robot.signals.*.
enum class ReplayLevel { stream, sensors };

/// FNV-1a 64 of the resolved YAML (config::to_yaml) with the keys that the
/// level lets a replay vary reset to their defaults, as "fnv1a64:<16 hex>".
std::string stream_config_hash(const config::Config& config, ReplayLevel level);

}  // namespace dcabot::experiment
