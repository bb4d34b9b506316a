// The loader's limits on hostile YAML: refused with a location, at once.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <string>

#include "dcabot/config/load.hpp"

namespace dcabot::config {
namespace {

const std::filesystem::path kRoot = DCABOT_SOURCE_DIR;
using ::testing::HasSubstr;

std::string rejection(const std::string& yaml) {
  try {
    parse_config(yaml, "x.yaml", kRoot);
  } catch (const InputError& e) {
    return e.what();
  }
  return "accepted";
}

/// The "billion laughs": each level an alias list of ten of the one before.
std::string laughs(int levels) {
  std::string text = "a0: &a0 [lol]\n";
  for (int i = 1; i <= levels; ++i) {
    text += "a" + std::to_string(i) + ": &a" + std::to_string(i) + " [";
    for (int j = 0; j < 10; ++j) text += (j ? ", *a" : "*a") + std::to_string(i - 1);
    text += "]\n";
  }
  return text;
}

TEST(YamlGuard, AliasCyclesAreRefused) {
  EXPECT_EQ(rejection("a: &a [*a]\n"),
            "x.yaml:1:8: an alias inside the node it refers to (a cycle)");
  EXPECT_EQ(rejection("dca: &d {cells: 10, migration: *d}\n"),
            "x.yaml:1:32: an alias inside the node it refers to (a cycle)");
}

TEST(YamlGuard, AliasExpansionIsCapped) {
  EXPECT_THAT(rejection(laughs(9)), HasSubstr("more than 200000 values"));
  EXPECT_THAT(rejection(laughs(10)), HasSubstr("more than 200000 values"));
  EXPECT_THAT(rejection(laughs(4)), HasSubstr("a0: unknown key"));  // 11111 values: read
}

TEST(YamlGuard, NestingDepthIsCapped) {
  const std::string deep = "dca: " + std::string(100, '[') + std::string(100, ']') + "\n";
  EXPECT_THAT(rejection(deep), HasSubstr("nested more than 64 deep"));
  const std::string deeper = "dca: " + std::string(100000, '[') + "\n";
  EXPECT_THAT(rejection(deeper), HasSubstr("x.yaml:1:"));
}

TEST(YamlGuard, AQuotedValueRunningAcrossLinesIsRefused) {
  EXPECT_EQ(rejection("experiment:\n  name: \"abc\n  seed: 1\nscenario: \"scenarios/x.yaml\"\n"),
            "x.yaml:2:9: a quoted value runs across lines (is its closing quote missing?)");
  EXPECT_THAT(rejection("experiment: {name: 'it''s\n  on'}\n"),
              HasSubstr("a quoted value runs across lines"));
  EXPECT_EQ(rejection("experiment: {name: \"a \\\"b\\\" c\", output: 'it''s'}\n"), "accepted");
  EXPECT_THAT(rejection("experiment:\n  name: |\n    two\n    lines\n"),
              HasSubstr("a value of more than one line"));
}

TEST(YamlGuard, OneDocumentOnly) {
  EXPECT_THAT(rejection("dca: {cells: 3}\n---\ndca: {cells: 4}\n"),
              HasSubstr("x.yaml:2:1: a second YAML document (---)"));
}

TEST(YamlGuard, KeysMustBeNames) {
  EXPECT_THAT(rejection("? [a, b]\n: 1\n"), HasSubstr("expected a key name, got a list"));
}

TEST(YamlGuard, AnAliasOfASectionIsReadLikeTheSection) {
  const Config c = parse_config(
      "sensors:\n  laser: &l {rate_hz: 5}\n  camera: {rate_hz: 5}\n"
      "robot: {controller: {rate_hz: 5}}\nsim: {physics_rate_hz: 50}\n",
      "x.yaml", kRoot);
  EXPECT_EQ(c.sensors.laser.rate_hz, 5);
}

}  // namespace
}  // namespace dcabot::config
