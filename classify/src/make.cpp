#include "dcabot/classify/make.hpp"

#include <stdexcept>
#include <utility>

#include "dcabot/classify/threshold.hpp"
#include "dcabot/common/error.hpp"
#include "dcabot/common/files.hpp"
#include "dcabot/config/locations.hpp"

namespace dcabot::classify {

using config::ClassifierKind;

std::unique_ptr<Classifier> make_classifier(const config::Config& c, std::uint64_t seed,
                                            const ClassifierModels& models) {
  const config::ClassifierSpec& spec = c.classifier;
  switch (spec.kind) {
    case ClassifierKind::dca:
      return make_dca(c.dca, seed);
    case ClassifierKind::ddca: {
      dca::Params params = c.dca;
      params.variant = dca::Variant::deterministic;
      return make_dca(params, seed);
    }
    case ClassifierKind::threshold:
      return make_deciding(make_threshold(
          {.pamp_min = spec.threshold.pamp_min, .safe_max = spec.threshold.safe_max}));
    case ClassifierKind::fuzzy:
      if (!models.fuzzy) throw std::logic_error("kind fuzzy without its rule base loaded");
      return make_deciding(make_fuzzy(*models.fuzzy, spec.fuzzy.decision));
    case ClassifierKind::mlp:
      if (!models.mlp) throw std::logic_error("kind mlp without its model loaded");
      return make_deciding(make_mlp(*models.mlp));
  }
  throw std::logic_error("unknown classifier kind");
}

namespace {

/// Whether the rule base says anomalous somewhere and normal somewhere on a
/// grid of the signals (0, 20, ..., 100 each): one that says the same
/// everywhere (every conclusion low, a defuzzifier that gives nothing) cannot classify.
bool decides_both_ways(const FuzzyModel& model, double decision) {
  const auto decider = make_fuzzy(model, decision);
  bool anomalous = false, normal = false;
  for (int pamp = 0; pamp <= 100; pamp += 20)
    for (int danger = 0; danger <= 100; danger += 20)
      for (int safe = 0; safe <= 100; safe += 20) {
        (decider->anomalous({double(pamp), double(danger), double(safe)}) ? anomalous : normal) =
            true;
        if (anomalous && normal) return true;
      }
  return false;
}

void check_decision(const config::Config& c, const FuzzyModel& model) {
  const auto [lo, hi] = model.output_range();
  const double decision = c.classifier.fuzzy.decision;
  if (!(decision >= lo && decision < hi))
    throw config::located_error(c, "classifier.fuzzy.decision",
                                format_double(decision) + " is outside the range " +
                                    format_double(lo) + " " + format_double(hi) +
                                    " of the rule base's anomaly (" + c.classifier.fuzzy.rules +
                                    "): the classifier would always or never say anomalous");
  if (!decides_both_ways(model, decision))
    throw config::located_error(
        c, "classifier.fuzzy.rules",
        c.classifier.fuzzy.rules + ": with decision " + format_double(decision) +
            " it says the same (always or never anomalous) for every signal on a grid of 0, 20, "
            "..., 100 each: it cannot classify");
}

}  // namespace

ClassifierModels ClassifierModels::load(const config::Config& c) {
  ClassifierModels m;
  try {
    if (c.classifier.kind == ClassifierKind::fuzzy)
      m.fuzzy.emplace(FuzzyModel::from_file(c.classifier.fuzzy.rules));
  } catch (const InputError& e) {
    throw config::located_error(c, "classifier.fuzzy.rules", e.what());
  }
  if (m.fuzzy) check_decision(c, *m.fuzzy);
  try {
    if (c.classifier.kind == ClassifierKind::mlp) {
      if (c.classifier.mlp.model.empty())
        throw InputError("kind mlp needs a trained model (dcabot train ... --out model.yml)");
      m.mlp.emplace(MlpModel::load(c.classifier.mlp.model));
    }
  } catch (const InputError& e) {
    throw config::located_error(c, "classifier.mlp.model", e.what());
  }
  try {
    if (c.robot.pamp.source == config::PampSource::normal_model)
      m.normal.emplace(NormalModel::load(c.robot.pamp.model));
  } catch (const InputError& e) {
    throw config::located_error(c, "robot.pamp.model", e.what());
  }
  return m;
}

}  // namespace dcabot::classify
