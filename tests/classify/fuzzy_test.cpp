// The fuzzy classifier: fuzzylite's Mamdani inference against a value computed
// by hand, the shipped rule base on the known stream, and bad rule files.
#include "dcabot/classify/fuzzy.hpp"

#include <gtest/gtest.h>

#include "dcabot/common/error.hpp"
#include "stream.hpp"

namespace dcabot::classify {
namespace {

// One input that matters (pamp), two rules with rectangular consequents:
// if pamp is high (mu = pamp / 100) then anomaly is high (1 on [0.5, 1]);
// if pamp is low (mu = 1 - pamp / 100) then anomaly is low (1 on [0, 0.5]).
constexpr const char* kHandRules = R"(Engine: hand
InputVariable: pamp
  enabled: true
  range: 0.000 100.000
  lock-range: true
  term: low Ramp 100.000 0.000
  term: high Ramp 0.000 100.000
InputVariable: danger
  enabled: true
  range: 0.000 100.000
  lock-range: true
  term: any Rectangle 0.000 100.000
InputVariable: safe
  enabled: true
  range: 0.000 100.000
  lock-range: true
  term: any Rectangle 0.000 100.000
OutputVariable: anomaly
  enabled: true
  range: 0.000 1.000
  lock-range: false
  aggregation: Maximum
  defuzzifier: Centroid 10000
  default: nan
  lock-previous: false
  term: low Rectangle 0.000 0.500
  term: high Rectangle 0.500 1.000
RuleBlock: rules
  enabled: true
  conjunction: Minimum
  disjunction: Maximum
  implication: Minimum
  activation: General
  rule: if pamp is high then anomaly is high
  rule: if pamp is low then anomaly is low
)";

TEST(FuzzyModel, MamdaniCentroidMatchesTheHandComputation) {
  const FuzzyModel model = FuzzyModel::from_text(kHandRules, "hand.fll");
  // pamp = 30: "high" fires at 0.3, "low" at 0.7; min-implication clips the
  // rectangles, max aggregates: 0.7 on [0, 0.5), 0.3 on [0.5, 1]. Centroid:
  // (0.7 * 0.5 * 0.25 + 0.3 * 0.5 * 0.75) / (0.7 * 0.5 + 0.3 * 0.5) = 0.2 / 0.5 = 0.4.
  EXPECT_NEAR(model.anomaly({30, 0, 0}), 0.4, 1e-3);
  // pamp = 80: (0.2 * 0.125 + 0.8 * 0.375) / 0.5 = 0.65.
  EXPECT_NEAR(model.anomaly({80, 55, 12}), 0.65, 1e-3);
}

TEST(FuzzyModel, TheShippedRulesFindTheShortPinkObject) {
  const FuzzyModel model = FuzzyModel::from_file(DCABOT_SOURCE_DIR "/classify/rules/default.fll");
  EXPECT_GT(model.anomaly({90, 60, 0}), 0.5);   // pink, nothing tall ahead
  EXPECT_LT(model.anomaly({90, 60, 90}), 0.5);  // pink and tall: the laser sees it
  EXPECT_LT(model.anomaly({0, 10, 0}), 0.5);    // nothing
  auto c = make_deciding(make_fuzzy(model));
  const auto m = test::mcavs(*c, test::known_stream());
  EXPECT_EQ(m.at(1), 1.0);
  EXPECT_EQ(m.at(2), 0.0);
  EXPECT_EQ(m.at(3), 0.0);
}

TEST(FuzzyModel, DecidersWorkOnTheirOwnEngines) {
  const FuzzyModel model = FuzzyModel::from_text(kHandRules, "hand.fll");
  auto a = make_fuzzy(model, 0.5), b = make_fuzzy(model, 0.5);
  EXPECT_FALSE(a->anomalous({30, 0, 0}));
  EXPECT_TRUE(b->anomalous({80, 0, 0}));
  EXPECT_FALSE(a->anomalous({30, 0, 0}));  // b's inputs did not leak into a
  EXPECT_NEAR(model.anomaly({30, 0, 0}), 0.4, 1e-3);
}

TEST(FuzzyModel, BadRuleBasesAreInputErrorsNamingTheFile) {
  EXPECT_THROW(FuzzyModel::from_text("Engine: x\nInputVariable: pamp\n  range: 0 100\n", "a.fll"),
               InputError);
  std::string no_safe = kHandRules;
  no_safe.replace(no_safe.find("InputVariable: safe"), 19, "InputVariable: calm");
  try {
    FuzzyModel::from_text(no_safe, "b.fll");
    FAIL() << "accepted a rule base without 'safe'";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("b.fll: InputVariable safe: missing"), std::string::npos)
        << e.what();
  }
  EXPECT_THROW(FuzzyModel::from_file("/nonexistent.fll"), InputError);
}

}  // namespace
}  // namespace dcabot::classify
