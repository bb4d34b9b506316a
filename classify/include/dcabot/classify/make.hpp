#pragma once
// The classifier of a configuration: config.classifier.kind (the DCA by
// default) behind the one interface, classify::Classifier, that the
// controller, a replay and the benchmarks call: one cycle per control cycle,
// the cycle's presentations out. Separate from the robot so recorded streams
// of signals and antigen can be replayed through it alone; what its
// presentations mean (the MCAV table, the FP/FN score) is built from them by
// the recorder and analysis.
#include <cstdint>
#include <memory>
#include <optional>

#include "dcabot/classify/classifier.hpp"
#include "dcabot/classify/fuzzy.hpp"
#include "dcabot/classify/mlp.hpp"
#include "dcabot/classify/normal_model.hpp"
#include "dcabot/config/spec.hpp"

namespace dcabot::classify {

/// The files a kind reads (the fuzzy rule base, the trained network), loaded
/// once and shared read-only by every run of a configuration.
struct ClassifierModels {
  std::optional<FuzzyModel> fuzzy;    ///< kind fuzzy
  std::optional<MlpModel> mlp;        ///< kind mlp
  std::optional<NormalModel> normal;  ///< robot.pamp.source normal_model (the PAMP's, not a kind's)
  /// What config.classifier.kind and robot.pamp need; InputError at the key's file:line:column
  /// when a file is missing or not a valid rule base or model.
  static ClassifierModels load(const config::Config& config);
};

/// config.classifier.kind; `seed` is the DCA's (the other kinds draw nothing).
/// Kind ddca is the dDCA whatever dca.variant says. `models` must hold what
/// the kind reads (ClassifierModels::load) and outlive the classifier.
std::unique_ptr<Classifier> make_classifier(const config::Config& config, std::uint64_t seed,
                                            const ClassifierModels& models);

}  // namespace dcabot::classify
