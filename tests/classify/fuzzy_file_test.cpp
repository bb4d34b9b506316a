// Rule bases that fuzzylite loads but that cannot classify: each one refused
// with the file, the variable, term or rule, and the reason (issue 24, class 7).
#include <gtest/gtest.h>

#include <string>

#include "dcabot/classify/fuzzy.hpp"
#include "dcabot/common/error.hpp"
#include "dcabot/common/files.hpp"

// fuzzylite 6.0 leaks on its error paths (the proposition it was building
// when a rule does not parse, a defuzzifier it replaces, ...): library bugs
// of paths dcabot only takes to refuse the file. LeakSanitizer ignores leaks
// allocated inside libfuzzylite; dcabot owns the engine it returns at once.
extern "C" const char* __lsan_default_suppressions();
extern "C" const char* __lsan_default_suppressions() { return "leak:libfuzzylite.so\n"; }

namespace dcabot::classify {
namespace {

std::string shipped() { return read_file(DCABOT_SOURCE_DIR "/classify/rules/default.fll"); }

/// The shipped rule base with the first `from` replaced by `to`.
std::string edited(const std::string& from, const std::string& to) {
  std::string text = shipped();
  const auto at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  return text.replace(at, from.size(), to);
}

/// The message of the InputError from_text throws, or "" when it loads.
std::string refusal(const std::string& text) {
  try {
    FuzzyModel::from_text(text, "rules.fll");
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

void expect_refused(const std::string& text, const std::string& says) {
  const std::string why = refusal(text);
  EXPECT_EQ(why.rfind("rules.fll: ", 0), 0U) << why;
  EXPECT_NE(why.find(says), std::string::npos) << "expected '" << says << "' in: " << why;
}

TEST(FuzzyFile, TheShippedRulesLoad) { EXPECT_EQ(refusal(shipped()), ""); }

TEST(FuzzyFile, ResolutionOutsideItsRangeIsRefused) {
  // 1e9 made a 2 s run hang; 0 gave no centroid at all (never anomalous).
  for (const char* resolution : {"1000000000", "0", "9", "10001", "-5"})
    expect_refused(edited("Centroid 200", std::string("Centroid ") + resolution),
                   "OutputVariable anomaly, defuzzifier: resolution");
  EXPECT_EQ(refusal(edited("Centroid 200", "Centroid 10")), "");
  EXPECT_EQ(refusal(edited("Centroid 200", "Bisector 10000")), "");
  expect_refused(edited("Centroid 200", "MeanOfMaximum 3"), "resolution 3: expected 10..10000");
}

TEST(FuzzyFile, DisabledVariablesAndRuleBlocksAreRefused) {
  for (const char* input : {"pamp", "danger", "safe"})
    expect_refused(edited(std::string("InputVariable: ") + input + "\n  enabled: true",
                          std::string("InputVariable: ") + input + "\n  enabled: false"),
                   std::string("InputVariable ") + input + ": enabled: false");
  expect_refused(edited("OutputVariable: anomaly\n  enabled: true",
                        "OutputVariable: anomaly\n  enabled: false"),
                 "OutputVariable anomaly: enabled: false");
  expect_refused(
      edited("RuleBlock: mamdani\n  enabled: true", "RuleBlock: mamdani\n  enabled: false"),
      "RuleBlock: no rule in an enabled rule block");
}

TEST(FuzzyFile, ARuleFuzzyliteCannotParseIsRefusedNotDropped) {
  // fuzzylite logs "[syntax error]" and drops such a rule; the rest would run.
  expect_refused(edited("then anomaly is high", "then anomaly is enormous"),
                 "rule 'if pamp is high and safe is low then anomaly is enormous': fuzzylite "
                 "cannot parse it");
  expect_refused(edited("if safe is high", "if calm is high"), "rule 'if calm is high");
  expect_refused(edited("if safe is high then", "if safe is high and then"), "cannot parse it");
  expect_refused(edited("then anomaly is low\n  rule: if safe is medium",
                        "then anomaly is low with 2.0\n  rule: if safe is medium"),
                 "its weight must be in 0..1");
  std::string no_rules = shipped();
  no_rules.erase(no_rules.find("  rule: "));
  expect_refused(no_rules, "no rule in an enabled rule block");
}

TEST(FuzzyFile, DegenerateRangesAndTermsAreRefused) {
  expect_refused(edited("range: 0.000 1.000", "range: 1.000 1.000"),
                 "OutputVariable anomaly: its range must be two finite numbers");
  expect_refused(edited("range: 0.000 1.000", "range: 0.000 inf"), "its range must be");
  expect_refused(edited("term: high Ramp 50.000 100.000", "term: high Ramp nan 100.000"),
                 "variable pamp, term high: parameter nan: expected finite numbers");
  expect_refused(edited("term: low Ramp 0.500 0.000", "term: low Ramp 0.500 -inf"),
                 "variable anomaly, term low: parameter -inf");
  expect_refused(edited("term: medium Triangle 0.250 0.500 0.750",
                        "term: medium Triangle 0.250 0.500 0.750 2.0"),
                 "variable anomaly, term medium: its membership is not a number in 0..1");
  expect_refused(edited("range: 0.000 100.000", "range: 0.000 50.000"),
                 "InputVariable pamp: its range must be 0 100");
}

TEST(FuzzyFile, TheEngineMustBeReady) {
  expect_refused(edited("  defuzzifier: Centroid 200\n", ""), "the rule base is not complete");
  expect_refused(edited("  implication: Minimum\n", ""), "the rule base is not complete");
  expect_refused(edited("  conjunction: Minimum\n", ""), "the rule base is not complete");
}

}  // namespace
}  // namespace dcabot::classify
