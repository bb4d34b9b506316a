#pragma once
// What every run of one configuration reads and none of them changes, built
// once (MuJoCo's mjModel; each run keeps only its own mutable state, as
// mjData): the resolved configuration, the theoretical model of its scenario,
// the trained vision and the classifier's files (rule base, network). A sweep, a replay or a run
// builds one before it creates any output folder (a bad training image leaves nothing behind) and
// hands it to its runs by const reference; devices, controllers and
// recorders refer to its parts and never copy them, so it must outlive them.
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "dcabot/analysis/epochs.hpp"
#include "dcabot/analysis/theory.hpp"
#include "dcabot/classify/make.hpp"
#include "dcabot/config/spec.hpp"
#include "dcabot/robot/localiser.hpp"
#include "dcabot/robot/vision.hpp"

namespace dcabot::experiment {

struct ModelOptions {
  /// false: no vision (a stream replay, which never sees an image, need not
  /// find the training image).
  bool vision{true};
  /// false: no localisation map (a stream replay localises nothing).
  bool localisation{true};
};

class RunModel {
 public:
  /// `config` is resolved (config::load_config). Reads the training image
  /// (InputError naming it) and computes the theoretical model of the
  /// scenario, the antigen grid and the analysis settings. Writes nothing.
  explicit RunModel(config::Config config, ModelOptions options = {});
  /// One model shared by `config` and `variants`, configurations that differ
  /// from it only in keys a stream replay varies (dca.*, analysis.*,
  /// classifier.*): the vision, scene and map are built once, the theoretical
  /// model once per analysis geometry (each threshold applied to it), the
  /// classifier's files once per distinct set.
  RunModel(config::Config config, ModelOptions options,
           const std::vector<const config::Config*>& variants);
  RunModel(const RunModel&) = delete;
  RunModel& operator=(const RunModel&) = delete;

  /// The configuration every run derives its own from (run_config).
  const config::Config& config() const { return config_; }
  /// The scenario's theoretical MCAV and class per antigen type (truth.csv).
  const analysis::TheoreticalModel& theory() const { return theory(config_); }
  /// The theoretical model of `c`'s analysis settings: config()'s or a
  /// variant's (std::logic_error for another).
  const analysis::TheoreticalModel& theory(const config::Config& c) const;
  /// The theoretical model through time of `c`'s analysis settings, when the
  /// scenario has events (else null): its epochs, computed once here for every
  /// run, and what each event changes.
  const analysis::TruthEpochs* truth_epochs(const config::Config& c) const;
  const std::vector<analysis::EventTruth>* event_truths(const config::Config& c) const;
  /// The vision pipeline trained on robot.vision.training_image; std::logic_error
  /// for a model built without it.
  const robot::Vision& vision() const;
  /// What config().classifier.kind reads, loaded once (InputError at the key if bad).
  const classify::ClassifierModels& classifier_models() const {
    return *classifier_models(config_);
  }
  /// The files `c`'s classifier reads when the model loaded them (config()'s
  /// or a variant's), else null (the classifier then loads its own).
  const classify::ClassifierModels* classifier_models(const config::Config& c) const;
  /// The map and likelihood field of robot.localisation.method mcl, built once
  /// for every run; null with dead reckoning (or a model built without it).
  const robot::LocalisationMap* localisation_map() const { return localisation_map_.get(); }

 private:
  config::Config config_;
  std::optional<robot::Vision> vision_;  ///< before the theories: a bad image fails at once
  std::map<std::string, analysis::TheoreticalModel> theories_;           ///< by theory_key
  std::map<std::string, classify::ClassifierModels> classifier_models_;  ///< by classifier_key
  struct Timeline {
    analysis::TruthEpochs epochs;
    std::vector<analysis::EventTruth> events;
  };
  std::map<std::string, Timeline> timelines_;  ///< by timeline_key; with scenario events
  std::unique_ptr<const robot::LocalisationMap> localisation_map_;
};

}  // namespace dcabot::experiment
