#include "dcabot/classify/make.hpp"

#include <stdexcept>
#include <utility>

#include "dcabot/classify/threshold.hpp"
#include "dcabot/common/error.hpp"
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

ClassifierModels ClassifierModels::load(const config::Config& c) {
  ClassifierModels m;
  try {
    if (c.classifier.kind == ClassifierKind::fuzzy)
      m.fuzzy.emplace(FuzzyModel::from_file(c.classifier.fuzzy.rules));
  } catch (const InputError& e) {
    throw config::located_error(c, "classifier.fuzzy.rules", e.what());
  }
  try {
    if (c.classifier.kind == ClassifierKind::mlp) {
      if (c.classifier.mlp.model.empty())
        throw InputError("kind mlp needs a trained model (dcabot train ... --out model.yml)");
      m.mlp.emplace(MlpModel::load(c.classifier.mlp.model));
    }
  } catch (const InputError& e) {
    throw config::located_error(c, "classifier.mlp.model", e.what());
  }
  return m;
}

}  // namespace dcabot::classify
