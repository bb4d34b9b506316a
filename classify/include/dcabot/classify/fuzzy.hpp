#pragma once
// A Mamdani fuzzy classifier run by fuzzylite (never hand-written inference).
// The rule base is a human-editable FuzzyLite Language (.fll) file with input
// variables `pamp`, `danger` and `safe` over 0..100 and one output variable
// `anomaly`; a cycle is anomalous when the defuzzified anomaly exceeds the
// decision threshold. classify/rules/default.fll encodes the paper's reading
// of the signals: PAMP and danger raise anomaly, safe lowers it.
#include <filesystem>
#include <memory>
#include <string>
#include <string_view>
#include <utility>

#include "dcabot/classify/classifier.hpp"

namespace fl {
class Engine;
}

namespace dcabot::classify {

/// The resolution an integral defuzzifier (Centroid, Bisector, ...) may have:
/// below, the centroid says nothing; above, one cycle costs seconds.
inline constexpr int kMinResolution = 10;
inline constexpr int kMaxResolution = 10000;

/// A loaded and checked rule base; immutable, shared by runs (each run's
/// decider works on its own copy of the engine, since fuzzylite evaluates in place).
class FuzzyModel {
 public:
  /// InputError (naming `name` and the variable, term or rule) when the text
  /// is not valid FLL, lacks the variables above or has one disabled, an
  /// input's range is not 0..100, the output's range is empty, a term's
  /// membership is not a number in 0..1, an integral defuzzifier's resolution
  /// is outside kMinResolution..kMaxResolution, a rule does not parse (fuzzylite
  /// would drop it) or has a weight outside 0..1, or no rule block is enabled.
  static FuzzyModel from_text(std::string_view fll, const std::string& name);
  static FuzzyModel from_file(const std::filesystem::path& file);
  ~FuzzyModel();
  FuzzyModel(FuzzyModel&&) noexcept;
  FuzzyModel& operator=(FuzzyModel&&) noexcept;

  /// The defuzzified anomaly for one cycle's signals (0 when no rule fires).
  double anomaly(const dca::Signals& signals) const;
  const std::string& name() const { return name_; }
  /// The range of the output variable `anomaly` (its defuzzified value stays inside).
  std::pair<double, double> output_range() const;
  const fl::Engine& engine() const { return *engine_; }

 private:
  FuzzyModel(std::unique_ptr<fl::Engine> engine, std::string name);
  std::unique_ptr<fl::Engine> engine_;
  std::string name_;
};

/// Anomalous when model.anomaly(signals) > decision.
std::unique_ptr<Decider> make_fuzzy(const FuzzyModel& model, double decision = 0.5);

}  // namespace dcabot::classify
