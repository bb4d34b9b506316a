#include "dcabot/run/fleet_member.hpp"

#include "dcabot/common/files.hpp"
#include "dcabot/config/load.hpp"
#include "dcabot/record/run_done.hpp"
#include "dcabot/run/model.hpp"

namespace dcabot::experiment {

FleetMember::FleetMember(const RunModel& model, config::Config c, const RunSeeds& s,
                         const std::filesystem::path& folder, const StreamHeader& header)
    : config(std::move(c)), seeds(s), dir(folder), ground_truth(header.ground_truth) {
  std::filesystem::create_directories(dir);
  clear_run_folder(dir);
  write_file_atomic(dir / "config.yaml", config::to_yaml(config));
  recorder = std::make_unique<Recorder>(config, dir, header, model.theory(config),
                                        model.truth_epochs(config), model.event_truths(config));
  merged = std::make_unique<ScoreFile>(config, model.theory(config), model.truth_epochs(config),
                                       dir / "fpfn_merged.csv");
}

}  // namespace dcabot::experiment
