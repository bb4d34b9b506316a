#include "dcabot/run/model.hpp"

#include <stdexcept>

#include "dcabot/p3dx/p3dx_device.hpp"

namespace dcabot::experiment {

RunModel::RunModel(config::Config config, ModelOptions options)
    : config_(std::move(config)),
      vision_(options.vision ? std::optional(robot::Vision::from_config(config_)) : std::nullopt),
      theory_(analysis::compute_theory(config_.scenario, config_.robot.antigen, config_.analysis)),
      classifier_models_(classify::ClassifierModels::load(config_)) {
  // The real robot's settings fail here, before any run folder exists.
  if (config_.device == config::DeviceKind::p3dx) p3dx::check_p3dx_config(config_);
  if (options.localisation && config_.robot.localisation.method == config::LocalisationMethod::mcl)
    localisation_map_ = std::make_unique<const robot::LocalisationMap>(config_);
}

const robot::Vision& RunModel::vision() const {
  if (!vision_) throw std::logic_error("this RunModel was built without vision");
  return *vision_;
}

}  // namespace dcabot::experiment
