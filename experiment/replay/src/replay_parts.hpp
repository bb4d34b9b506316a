#pragma once
// Internal to the replay module: what the stream replay and the fleet replay share.
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "dcabot/config/spec.hpp"
#include "dcabot/run/model.hpp"
#include "dcabot/stream/cycle_stream.hpp"
#include "dcabot/stream/run_key.hpp"
#include "dcabot/stream/stream_sensors.hpp"

namespace dcabot::experiment::detail {

/// The keys a replay may vary, from their replay levels in the schema.
std::string may_vary(ReplayLevel level);

/// InputError unless `config` hashes at `level` to the recording's `recorded`.
void check_hash(const std::string& recorded, const config::Config& config, ReplayLevel level,
                const char* what);

/// A --set of a key the replay cannot vary, named by its key (check_hash sees
/// only that the whole configuration differs).
void check_override_levels(const std::vector<std::string>& overrides, ReplayLevel level);

/// A stream read through once: every block and record checked before any output exists.
struct StreamInfo {
  StreamHeader header;
  std::uint64_t records{0};
  bool complete{false};
  double last_t_s{0};
};

StreamInfo scan_stream(const std::filesystem::path& file, bool partial);

/// InputError unless the stream holds the configured duration's cycles (with
/// `partial`, 1 to that many).
void check_length(const std::filesystem::path& file, const StreamInfo& info,
                  const config::Config& config, bool partial);

/// The replay's run: the configuration's median, the recording's run index.
RunKey replay_key(const config::Config& config, const StreamHeader& header);

/// The recorded stream as a device: each read() is the next recorded cycle's
/// frame (its time, and the simulator's pose when there was one); commands
/// are ignored, since the recorded path is fixed.
class StreamDevice : public robot::Device {
 public:
  explicit StreamDevice(CycleStreamReader& reader) : reader_(reader) {}
  robot::SensorFrame read() override {
    if (!reader_.next(current_)) throw std::out_of_range("the stream has no more cycles");
    robot::SensorFrame frame;
    frame.stamp_s = current_.t_s;
    if (reader_.header().ground_truth)
      frame.true_pose =
          config::Pose2{current_.true_x_m, current_.true_y_m, current_.true_heading_deg};
    return frame;
  }
  void write(const robot::DriveCommand&) override {}
  const StreamRecord& current() const { return current_; }

 private:
  CycleStreamReader& reader_;
  StreamRecord current_;
};

/// The replay's stream header: the recording's with the replay's configuration and seeds.
StreamHeader output_header(const config::Config& config, const StreamHeader& recorded,
                           const RunSeeds& seeds);

/// The model's classifier files when `config` names the same ones, else null
/// (the classifier loads its own: a replay with another classifier.kind).
const classify::ClassifierModels* models_for(const RunModel& model, const config::Config& config);

/// An empty output folder holding the replay's config.yaml.
void prepare_output(const std::filesystem::path& out, const config::Config& config);

}  // namespace dcabot::experiment::detail
