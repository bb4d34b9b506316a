#include "dcabot/run/model.hpp"

#include <stdexcept>

#include "dcabot/common/files.hpp"
#include "dcabot/p3dx/p3dx_device.hpp"

namespace dcabot::experiment {
namespace {

/// What the theoretical model reads of the analysis settings beside the threshold.
std::string geometry_key(const config::AnalysisSpec& a) {
  return format_double(a.truth_fov_half_deg) + ' ' + format_double(a.truth_range_mm) + ' ' +
         format_double(a.truth_grid_mm) + ' ' + format_double(a.truth_heading_step_deg);
}

std::string theory_key(const config::AnalysisSpec& a) {
  return geometry_key(a) + ' ' + format_double(a.mcav_threshold);
}

/// What the truth through time reads besides the theory.
std::string timeline_key(const config::Config& c) {
  return theory_key(c.analysis) + ' ' + format_double(c.analysis.truth_epoch_s) + ' ' +
         format_double(c.experiment.duration_s);
}

/// What ClassifierModels::load reads.
std::string classifier_key(const config::Config& config) {
  const config::ClassifierSpec& c = config.classifier;
  const config::PampSpec& p = config.robot.pamp;
  return std::to_string(static_cast<int>(c.kind)) + '\n' + c.fuzzy.rules + '\n' + c.mlp.model +
         '\n' + std::to_string(static_cast<int>(p.source)) + '\n' + p.model;
}

}  // namespace

RunModel::RunModel(config::Config config, ModelOptions options)
    : RunModel(std::move(config), options, {}) {}

RunModel::RunModel(config::Config config, ModelOptions options,
                   const std::vector<const config::Config*>& variants)
    : config_(std::move(config)),
      vision_(options.vision ? std::optional(robot::Vision::from_config(config_)) : std::nullopt) {
  std::vector<const config::Config*> all{&config_};
  all.insert(all.end(), variants.begin(), variants.end());
  std::map<std::string, const analysis::TheoreticalModel*> by_geometry;
  for (const config::Config* c : all) {
    const std::string key = theory_key(c->analysis);
    if (theories_.count(key)) continue;
    const auto same = by_geometry.find(geometry_key(c->analysis));
    analysis::TheoreticalModel theory =
        same == by_geometry.end()
            ? analysis::compute_theory(config_.scenario, config_.robot.antigen, c->analysis)
            : *same->second;
    for (auto& e : theory.entries) e.anomalous = e.mcav > c->analysis.mcav_threshold ? 1 : 0;
    const auto it = theories_.emplace(key, std::move(theory)).first;
    by_geometry.emplace(geometry_key(c->analysis), &it->second);
  }
  for (const config::Config* c : all) {
    if (config_.scenario.events.empty() || timelines_.count(timeline_key(*c))) continue;
    Timeline t;
    t.epochs = analysis::compute_truth_epochs(config_.scenario, config_.robot.antigen, c->analysis,
                                              c->experiment.duration_s);
    t.events = analysis::event_truths(config_.scenario, t.epochs);
    timelines_.emplace(timeline_key(*c), std::move(t));
  }
  for (const config::Config* c : all)
    if (const std::string key = classifier_key(*c); !classifier_models_.count(key))
      classifier_models_.emplace(key, classify::ClassifierModels::load(*c));
  // The real robot's settings fail here, before any run folder exists.
  if (config_.device == config::DeviceKind::p3dx) p3dx::check_p3dx_config(config_);
  if (options.localisation && config_.robot.localisation.method == config::LocalisationMethod::mcl)
    localisation_map_ = std::make_unique<const robot::LocalisationMap>(config_);
}

const analysis::TheoreticalModel& RunModel::theory(const config::Config& c) const {
  const auto it = theories_.find(theory_key(c.analysis));
  if (it == theories_.end())
    throw std::logic_error("this RunModel has no theoretical model of these analysis settings");
  return it->second;
}

const analysis::TruthEpochs* RunModel::truth_epochs(const config::Config& c) const {
  const auto it = timelines_.find(timeline_key(c));
  return it == timelines_.end() ? nullptr : &it->second.epochs;
}

const std::vector<analysis::EventTruth>* RunModel::event_truths(const config::Config& c) const {
  const auto it = timelines_.find(timeline_key(c));
  return it == timelines_.end() ? nullptr : &it->second.events;
}

const classify::ClassifierModels* RunModel::classifier_models(const config::Config& c) const {
  const auto it = classifier_models_.find(classifier_key(c));
  return it == classifier_models_.end() ? nullptr : &it->second;
}

const robot::Vision& RunModel::vision() const {
  if (!vision_) throw std::logic_error("this RunModel was built without vision");
  return *vision_;
}

}  // namespace dcabot::experiment
