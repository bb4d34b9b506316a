#include "dcabot/experiment/model.hpp"

#include <stdexcept>

namespace dcabot::experiment {

RunModel::RunModel(config::Config config, ModelOptions options)
    : config_(std::move(config)),
      vision_(options.vision ? std::optional(robot::Vision::from_file(config_.robot.vision))
                             : std::nullopt),
      theory_(analysis::compute_theory(config_.scenario, config_.robot.antigen, config_.analysis)) {
}

const robot::Vision& RunModel::vision() const {
  if (!vision_) throw std::logic_error("this RunModel was built without vision");
  return *vision_;
}

}  // namespace dcabot::experiment
