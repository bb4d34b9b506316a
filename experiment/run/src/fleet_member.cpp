#include "fleet_member.hpp"

#include "dcabot/common/files.hpp"
#include "dcabot/config/load.hpp"
#include "dcabot/p3dx/p3dx_device.hpp"
#include "dcabot/record/run_done.hpp"
#include "dcabot/run/model.hpp"
#include "dcabot/run/run.hpp"

namespace dcabot::experiment {

FleetMember::FleetMember(const RunModel& model, config::Config c, const RunKey& key,
                         const RunSeeds& robot_seeds, const std::filesystem::path& folder,
                         bool simulated)
    : config(std::move(c)), seeds(robot_seeds), dir(folder), ground_truth(simulated) {
  std::filesystem::create_directories(dir);
  clear_run_folder(dir);
  write_file_atomic(dir / "config.yaml", config::to_yaml(config));
  models = model.classifier_models(config);
  if (!models) models = &own_models.emplace(classify::ClassifierModels::load(config));
  check_not_trained_on(config, *models, seeds);
  if (config.device == config::DeviceKind::p3dx) p3dx::check_p3dx_config(config);
  // Its own vision: an entry may set robot.vision.* for its robot alone.
  controller = std::make_unique<robot::Controller>(config, robot::Vision::from_config(config),
                                                   seeds.behaviour,
                                                   seeds.dca, models, model.localisation_map(),
                                                   seeds.localisation);
  const StreamHeader header = stream_header(config, key, seeds, simulated);
  recorder = std::make_unique<Recorder>(config, dir, header, model.theory(config),
                                        model.truth_epochs(config), model.event_truths(config));
  merged = std::make_unique<ScoreFile>(config, model.theory(config), model.truth_epochs(config),
                                       dir / "fpfn_merged.csv");
}

}  // namespace dcabot::experiment
