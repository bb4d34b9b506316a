// Parts the stream and fleet replays share (replay.cpp, replay_fleet.cpp).
#include "replay_parts.hpp"

#include <fmt/format.h>

#include <cmath>

#include "dcabot/common/error.hpp"
#include "dcabot/common/files.hpp"
#include "dcabot/config/load.hpp"
#include "dcabot/record/run_done.hpp"

namespace dcabot::experiment::detail {
namespace fs = std::filesystem;

/// The keys a replay may vary, from their replay levels in the schema.
std::string may_vary(ReplayLevel level) {
  std::string keys = config::keys_at_level(schema::Replay::stream);
  if (level == ReplayLevel::sensors) keys += ", " + config::keys_at_level(schema::Replay::sensors);
  return "only " + keys + " may change";
}

void check_hash(const std::string& recorded, const config::Config& config, ReplayLevel level,
                const char* what) {
  if (stream_config_hash(config, level) == recorded) return;
  throw InputError(
      fmt::format("the replay's configuration differs from the recording's in keys a {} replay "
                  "cannot vary ({})",
                  what, may_vary(level)));
}

/// A --set of a key the replay cannot vary, named by its key (check_hash sees
/// only that the whole configuration differs).
void check_override_levels(const std::vector<std::string>& overrides, ReplayLevel level) {
  for (const std::string& text : overrides) {
    std::string key = text.substr(0, text.find('='));
    if (const auto bracket = key.find('['); bracket != std::string::npos) key.resize(bracket);
    const schema::KeyInfo* info = config::find_config_key(key);
    if (!info) continue;  // an unknown key: the loader names it
    const bool varies = info->level == schema::Replay::stream ||
                        (level == ReplayLevel::sensors && info->level == schema::Replay::sensors);
    if (varies || info->level == schema::Replay::sweep) continue;
    throw InputError(fmt::format(
        "--set {}: a {} replay cannot vary this key ({}: it changes {}); {}", text,
        level == ReplayLevel::sensors ? "sensors" : "stream",
        info->level == schema::Replay::world ? "a world key" : "a sensors key",
        info->level == schema::Replay::world ? "what was simulated: run it again instead"
                                             : "what the sensors gave (run --record-sensors)",
        may_vary(level)));
  }
}

StreamInfo scan_stream(const fs::path& file, bool partial) {
  CycleStreamReader reader(file, partial);
  StreamInfo info;
  StreamRecord r;
  while (reader.next(r)) info.last_t_s = r.t_s;
  info.header = reader.header();
  info.records = reader.records_read();
  info.complete = reader.complete();
  return info;
}

void check_length(const fs::path& file, const StreamInfo& info, const config::Config& config,
                  bool partial) {
  const std::uint64_t planned = run_cycles(config);
  if (partial ? (info.records == 0 || info.records > planned) : info.records != planned)
    throw InputError(fmt::format("{}: the stream holds {} cycles, a run of {} s has {}{}",
                                 file.string(), info.records, config.experiment.duration_s, planned,
                                 partial ? " (a partial replay needs 1 to that many)" : ""));
}

RunKey replay_key(const config::Config& config, const StreamHeader& header) {
  return {static_cast<int>(std::lround(config.dca.migration_median)), header.key.run};
}

StreamHeader output_header(const config::Config& config, const StreamHeader& recorded,
                           const RunSeeds& seeds) {
  return stream_header(config, replay_key(config, recorded), seeds, recorded.ground_truth);
}

/// The model's classifier files when `config` names the same ones, else null
/// (the classifier loads its own: a replay with another classifier.kind).
const classify::ClassifierModels* models_for(const RunModel& model, const config::Config& config) {
  return model.classifier_models(config);
}

/// An empty output folder holding the replay's config.yaml.
void prepare_output(const fs::path& out, const config::Config& config) {
  fs::create_directories(out);
  clear_run_folder(out);
  write_file_atomic(out / "config.yaml", config::to_yaml(config));
}

}  // namespace dcabot::experiment::detail
