#include "dcabot/classify/fuzzy.hpp"

#include <fl/Headers.h>

#include <cmath>
#include <memory>
#include <sstream>
#include <utility>

#include "dcabot/common/error.hpp"
#include "dcabot/common/files.hpp"

namespace dcabot::classify {
namespace {

/// fuzzylite's message, one line of at most 160 printable characters (it
/// quotes the offending text, which may be any bytes, and appends "{at ...}").
std::string reason(const std::string& what) {
  std::string out;
  for (char c : what.substr(0, what.find('\n')).substr(0, 160))
    out += (c >= 0x20 && c < 0x7f) ? c : '?';
  return out;
}

[[noreturn]] void refuse(const std::string& name, const std::string& what, const std::string& why) {
  throw InputError(located(name, 0, 0, what, why));
}

/// Each term's membership, sampled over its variable's range, is a number in 0..1.
void check_terms(const fl::Variable& v, const std::string& name) {
  if (v.numberOfTerms() == 0) refuse(name, "variable " + v.getName(), "has no terms");
  for (std::size_t t = 0; t < v.numberOfTerms(); ++t) {
    const fl::Term* term = v.getTerm(t);
    std::istringstream parameters(term->parameters());
    for (std::string p; parameters >> p;)  // fuzzylite writes a non-finite number as nan or inf
      if (p == "nan" || p == "inf" || p == "-inf" || p == "+inf")
        refuse(name, "variable " + v.getName() + ", term " + term->getName(),
               "parameter " + p + ": expected finite numbers");
    for (int k = 0; k <= 100; ++k) {
      const double x = v.getMinimum() + (v.getMaximum() - v.getMinimum()) * k / 100.0;
      const double mu = term->membership(x);
      if (!(mu >= 0 && mu <= 1))
        refuse(name, "variable " + v.getName() + ", term " + term->getName(),
               "its membership is not a number in 0..1 (parameters '" + term->parameters() + "')");
    }
  }
}

void check_inputs(const fl::Engine& engine, const std::string& name) {
  for (const char* input : {"pamp", "danger", "safe"}) {
    if (!engine.hasInputVariable(input))
      refuse(name, std::string("InputVariable ") + input, "missing");
    const fl::InputVariable* v = engine.getInputVariable(input);
    if (v->getMinimum() != 0.0 || v->getMaximum() != 100.0)
      refuse(name, std::string("InputVariable ") + input, "its range must be 0 100");
    if (!v->isEnabled())
      refuse(name, std::string("InputVariable ") + input, "enabled: false (it would never count)");
    check_terms(*v, name);
  }
}

void check_output(const fl::Engine& engine, const std::string& name) {
  const std::string what = "OutputVariable anomaly";
  if (!engine.hasOutputVariable("anomaly")) refuse(name, what, "missing");
  const fl::OutputVariable* v = engine.getOutputVariable("anomaly");
  if (!v->isEnabled()) refuse(name, what, "enabled: false (nothing would ever be anomalous)");
  if (!std::isfinite(v->getMinimum()) || !std::isfinite(v->getMaximum()) ||
      !(v->getMinimum() < v->getMaximum()))
    refuse(name, what, "its range must be two finite numbers, the first below the second");
  const auto* integral = dynamic_cast<const fl::IntegralDefuzzifier*>(v->getDefuzzifier());
  if (integral &&
      (integral->getResolution() < kMinResolution || integral->getResolution() > kMaxResolution))
    refuse(name, what + ", defuzzifier",
           "resolution " + std::to_string(integral->getResolution()) + ": expected " +
               std::to_string(kMinResolution) + ".." + std::to_string(kMaxResolution));
  check_terms(*v, name);
}

/// Every rule parsed (fuzzylite drops one it cannot parse and only logs why)
/// and at least one in an enabled rule block.
void check_rules(const fl::Engine& engine, const std::string& name) {
  std::size_t active = 0;
  for (std::size_t b = 0; b < engine.numberOfRuleBlocks(); ++b) {
    const fl::RuleBlock* block = engine.getRuleBlock(b);
    const std::string where = "RuleBlock " + block->getName();
    for (std::size_t r = 0; r < block->numberOfRules(); ++r) {
      fl::Rule* rule = block->getRule(r);
      if (!rule->isLoaded()) {
        std::string why = "fuzzylite cannot parse it";
        try {
          std::unique_ptr<fl::Rule>(rule->clone())->load(&engine);  // again, for the reason
        } catch (const std::exception& e) {
          why += ": " + reason(e.what());
        }
        refuse(name, where + ", rule '" + rule->getText() + "'", why);
      }
      if (!(rule->getWeight() >= 0 && rule->getWeight() <= 1))
        refuse(name, where + ", rule '" + rule->getText() + "'", "its weight must be in 0..1");
    }
    if (block->isEnabled()) active += block->numberOfRules();
  }
  if (active == 0) refuse(name, "RuleBlock", "no rule in an enabled rule block");
}

void check_engine(const fl::Engine& engine, const std::string& name) {
  check_inputs(engine, name);
  check_output(engine, name);
  check_rules(engine, name);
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
    throw InputError(name + ": not a valid FuzzyLite Language rule base: " + reason(e.getWhat()));
  } catch (const std::exception& e) {
    throw InputError(name + ": not a valid FuzzyLite Language rule base: " + reason(e.what()));
  }
  check_engine(*engine, name);
  return FuzzyModel(std::move(engine), name);
}

FuzzyModel FuzzyModel::from_file(const std::filesystem::path& file) {
  if (!std::filesystem::is_regular_file(file))
    throw InputError(file.string() + ": fuzzy rule base not found");
  return from_text(read_file(file), file.string());
}

std::pair<double, double> FuzzyModel::output_range() const {
  const fl::OutputVariable* v = engine_->getOutputVariable("anomaly");
  return {v->getMinimum(), v->getMaximum()};
}

double FuzzyModel::anomaly(const dca::Signals& signals) const {
  std::unique_ptr<fl::Engine> engine(engine_->clone());
  return infer(*engine, signals);
}

std::unique_ptr<Decider> make_fuzzy(const FuzzyModel& model, double decision) {
  return std::make_unique<Fuzzy>(model, decision);
}

}  // namespace dcabot::classify
