#include "dcabot/classify/fuzzy.hpp"

#include <fl/Headers.h>

#include <cmath>
#include <utility>

#include "dcabot/common/error.hpp"
#include "dcabot/common/files.hpp"

namespace dcabot::classify {
namespace {

void check_inputs(const fl::Engine& engine, const std::string& name) {
  for (const char* input : {"pamp", "danger", "safe"}) {
    if (!engine.hasInputVariable(input))
      throw InputError(name + ": the rule base has no input variable '" + input + "'");
    const fl::InputVariable* v = engine.getInputVariable(input);
    if (v->getMinimum() != 0.0 || v->getMaximum() != 100.0)
      throw InputError(name + ": input variable '" + input + "' must range over 0 100");
  }
  if (!engine.hasOutputVariable("anomaly"))
    throw InputError(name + ": the rule base has no output variable 'anomaly'");
  std::string status;
  if (!engine.isReady(&status))
    throw InputError(name + ": the rule base is not complete: " + status);
}

/// The inference on `engine` (which it changes: fuzzylite keeps values in its variables).
double infer(fl::Engine& engine, const dca::Signals& s) {
  engine.setInputValue("pamp", s.pamp);
  engine.setInputValue("danger", s.danger);
  engine.setInputValue("safe", s.safe);
  engine.process();
  const double value = engine.getOutputValue("anomaly");
  return std::isnan(value) ? 0.0 : value;  // no rule fired
}

class Fuzzy final : public Decider {
 public:
  Fuzzy(const FuzzyModel& model, double decision)
      : engine_(model.engine().clone()), decision_(decision) {}
  bool anomalous(const dca::Signals& s) override { return infer(*engine_, s) > decision_; }

 private:
  std::unique_ptr<fl::Engine> engine_;
  double decision_;
};

}  // namespace

FuzzyModel::FuzzyModel(std::unique_ptr<fl::Engine> engine, std::string name)
    : engine_(std::move(engine)), name_(std::move(name)) {}
FuzzyModel::~FuzzyModel() = default;
FuzzyModel::FuzzyModel(FuzzyModel&&) noexcept = default;
FuzzyModel& FuzzyModel::operator=(FuzzyModel&&) noexcept = default;

FuzzyModel FuzzyModel::from_text(std::string_view fll, const std::string& name) {
  std::unique_ptr<fl::Engine> engine;
  try {
    engine.reset(fl::FllImporter().fromString(std::string(fll)));
  } catch (const fl::Exception& e) {
    throw InputError(name + ": not a valid FuzzyLite Language rule base: " + e.getWhat());
  }
  check_inputs(*engine, name);
  return FuzzyModel(std::move(engine), name);
}

FuzzyModel FuzzyModel::from_file(const std::filesystem::path& file) {
  if (!std::filesystem::is_regular_file(file))
    throw InputError(file.string() + ": fuzzy rule base not found");
  return from_text(read_file(file), file.string());
}

double FuzzyModel::anomaly(const dca::Signals& signals) const {
  std::unique_ptr<fl::Engine> engine(engine_->clone());
  return infer(*engine, signals);
}

std::unique_ptr<Decider> make_fuzzy(const FuzzyModel& model, double decision) {
  return std::make_unique<Fuzzy>(model, decision);
}

}  // namespace dcabot::classify
