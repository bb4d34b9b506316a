// The classifier section: defaults, paths resolved against the file, and
// every bad key named at its file:line:column (exit status 2 in the CLI).
#include <gtest/gtest.h>

#include "dcabot/config/load.hpp"

namespace dcabot::config {
namespace {

const std::filesystem::path kRoot = DCABOT_SOURCE_DIR;

std::string rejection(const std::string& yaml) {
  try {
    parse_config(yaml, "exp.yaml", kRoot);
  } catch (const InputError& e) {
    return e.what();
  }
  return "accepted";
}

TEST(ClassifierSpec, DefaultsAreTheDcaAndTheShippedRules) {
  const Config c = parse_config("", "exp.yaml", kRoot);
  EXPECT_EQ(c.classifier.kind, ClassifierKind::dca);
  EXPECT_EQ(c.classifier.fuzzy.rules, (kRoot / "classify/rules/default.fll").string());
  EXPECT_EQ(c.classifier.mlp.model, "");
  EXPECT_EQ(c.classifier.threshold.pamp_min, 20);
}

TEST(ClassifierSpec, PathsAreRelativeToTheFile) {
  const Config c =
      parse_config("classifier:\n  kind: mlp\n  fuzzy: {rules: r/my.fll}\n  mlp: {model: m.yml}\n",
                   "exp.yaml", "/data/study");
  EXPECT_EQ(c.classifier.kind, ClassifierKind::mlp);
  EXPECT_EQ(c.classifier.fuzzy.rules, "/data/study/r/my.fll");
  EXPECT_EQ(c.classifier.mlp.model, "/data/study/m.yml");
  // The resolved configuration reads back as itself (an empty model stays empty).
  const Config d = parse_config(to_yaml(parse_config("", "exp.yaml", kRoot)), "again", "/x");
  EXPECT_EQ(d.classifier.mlp.model, "");
}

TEST(ClassifierSpec, BadKeysAreNamedAtTheirLocation) {
  EXPECT_EQ(rejection("classifier:\n  kind: neural\n"),
            "exp.yaml:2:9: classifier.kind: expected one of dca, ddca, threshold, fuzzy, mlp, "
            "got neural");
  EXPECT_EQ(rejection("classifier:\n  threshold:\n    pamp_min: 300\n"),
            "exp.yaml:3:15: classifier.threshold.pamp_min: expected a number in 0..100, got 300");
  EXPECT_EQ(rejection("classifier:\n  kind: mlp\n"),
            "exp.yaml:2:3: classifier.mlp.model: kind mlp needs a trained model (dcabot train ... "
            "--out model.yml)");
  EXPECT_EQ(rejection("classifier:\n  fuzzy: {decision: 2}\n"),
            "exp.yaml:2:21: classifier.fuzzy.decision: expected a number in 0..1, got 2");
  EXPECT_EQ(rejection("classifier:\n  knd: dca\n"),
            "exp.yaml:2:3: classifier.knd: unknown key (did you mean 'kind'?)");
}

TEST(ClassifierSpec, AStreamReplayMayVaryEveryClassifierKey) {
  const Config base = parse_config("", "exp.yaml", kRoot);
  Config c = base;
  c.classifier.kind = ClassifierKind::fuzzy;
  c.classifier.fuzzy.rules = "/elsewhere.fll";
  c.classifier.threshold.safe_max = 3;
  EXPECT_EQ(replay_text(c, schema::Replay::stream), replay_text(base, schema::Replay::stream));
  // Left out entirely, so hashes of runs made before the section existed do not move.
  EXPECT_EQ(replay_text(c, schema::Replay::stream).find("classifier"), std::string::npos);
}

}  // namespace
}  // namespace dcabot::config
