// robot::Classifier runs the kind config.classifier.kind names: kind dca is
// the DCA of before, ddca the dDCA whatever dca.variant says, and the
// deciding kinds present each cycle's copies with their verdict (cell -1).
#include "dcabot/robot/classifier.hpp"

#include <gtest/gtest.h>

#include <unistd.h>

#include <filesystem>
#include <map>
#include <string>

#include "dcabot/common/files.hpp"
#include "dcabot/config/load.hpp"
#include "dcabot/dca/mcav.hpp"

namespace dcabot::robot {
namespace {

const std::filesystem::path kRoot = DCABOT_SOURCE_DIR;

config::Config config_with(const std::string& yaml) {
  return config::parse_config(yaml, "exp.yaml", kRoot);
}

/// Three antigen types of known class, in turns of 20 cycles: 1 pink with
/// nothing tall ahead (anomalous), 2 pink and tall (normal), 3 a wall (normal).
struct Cycle {
  double t_s;
  dca::Signals s;
  dca::AntigenType antigen;
  int copies;
};
std::vector<Cycle> known_stream() {
  const dca::Signals kinds[] = {{90, 60, 0}, {90, 60, 90}, {0, 40, 70}};
  std::vector<Cycle> out;
  for (int k = 0; k < 300; ++k) {
    const int type = (k / 20) % 3;
    out.push_back({0.1 * k, kinds[type], static_cast<dca::AntigenType>(type + 1), 2 + k % 5});
  }
  return out;
}

std::vector<dca::Presentation> run(Classifier& c) {
  std::vector<dca::Presentation> all;
  std::uint64_t origin = 0;
  for (const Cycle& x : known_stream()) {
    const auto& p = c.cycle(x.t_s, x.s, x.antigen, x.copies, origin++);
    all.insert(all.end(), p.begin(), p.end());
  }
  const auto& p = c.finish(30);
  all.insert(all.end(), p.begin(), p.end());
  return all;
}

bool same(const std::vector<dca::Presentation>& a, const std::vector<dca::Presentation>& b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i)
    if (a[i].t_s != b[i].t_s || a[i].cell != b[i].cell || a[i].antigen != b[i].antigen ||
        a[i].origin != b[i].origin || a[i].context != b[i].context)
      return false;
  return true;
}

std::map<dca::AntigenType, double> mcavs(const std::vector<dca::Presentation>& ps) {
  dca::McavTable table;
  for (const auto& p : ps) table.add(p);
  std::map<dca::AntigenType, double> out;
  for (const auto& [type, e] : table.entries()) out[type] = e.mcav();
  return out;
}

TEST(RobotClassifier, KindDcaIsTheDcaOfTheDcaSection) {
  for (const char* variant : {"classic", "deterministic"}) {
    const config::Config c =
        config_with(std::string("dca: {cells: 30, variant: ") + variant + "}\n");
    Classifier by_kind(c, 11), direct(c.dca, 11);
    const auto a = run(by_kind), b = run(direct);
    EXPECT_GT(a.size(), 100U);
    EXPECT_TRUE(same(a, b)) << variant;
  }
}

TEST(RobotClassifier, KindDdcaIsTheDeterministicDcaWhateverTheVariant) {
  const config::Config c = config_with("classifier: {kind: ddca}\ndca: {variant: classic}\n");
  dca::Params params = c.dca;
  params.variant = dca::Variant::deterministic;
  Classifier by_kind(c, 5), ddca(params, 5), classic(c.dca, 5);
  const auto a = run(by_kind);
  EXPECT_TRUE(same(a, run(ddca)));
  EXPECT_FALSE(same(a, run(classic)));
}

TEST(RobotClassifier, KindThresholdPresentsEveryCopyWithItsVerdict) {
  const config::Config c =
      config_with("classifier: {kind: threshold, threshold: {pamp_min: 50, safe_max: 10}}\n");
  Classifier classifier(c, 1);
  const auto ps = run(classifier);
  std::size_t copies = 0;
  for (const Cycle& x : known_stream()) copies += static_cast<std::size_t>(x.copies);
  ASSERT_EQ(ps.size(), copies);  // every copy once, in its own cycle
  for (const auto& p : ps) {
    EXPECT_EQ(p.cell, -1);
    EXPECT_EQ(p.context, p.antigen == 1 ? 1 : 0);  // PAMP 90 >= 50 and safe 0 < 10 only for 1
  }
  const auto m = mcavs(ps);
  EXPECT_EQ(m.at(1), 1.0);
  EXPECT_EQ(m.at(2), 0.0);
  EXPECT_EQ(m.at(3), 0.0);
}

TEST(RobotClassifier, KindFuzzyReadsTheRuleBaseItNames) {
  const config::Config c = config_with("classifier: {kind: fuzzy}\n");
  const ClassifierModels models = ClassifierModels::load(c);
  ASSERT_TRUE(models.fuzzy.has_value());
  EXPECT_FALSE(models.mlp.has_value());
  Classifier classifier(c, 1, &models);
  const auto m = mcavs(run(classifier));
  EXPECT_EQ(m.at(1), 1.0);
  EXPECT_EQ(m.at(2), 0.0);
  EXPECT_EQ(m.at(3), 0.0);
}

TEST(RobotClassifier, MissingFilesAreNamedAtTheirKey) {
  const auto message = [](const std::string& yaml) {
    try {
      ClassifierModels::load(config_with(yaml));
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("loaded");
  };
  EXPECT_EQ(message("classifier:\n  kind: fuzzy\n  fuzzy: {rules: none.fll}\n"),
            "exp.yaml:3:18: classifier.fuzzy.rules: " + (kRoot / "none.fll").string() +
                ": fuzzy rule base not found");
  EXPECT_EQ(message("classifier:\n  kind: mlp\n  mlp: {model: none.yml}\n"),
            "exp.yaml:3:16: classifier.mlp.model: " + (kRoot / "none.yml").string() +
                ": MLP model not found (make one with dcabot train)");
  EXPECT_EQ(message("classifier:\n  kind: threshold\n  fuzzy: {rules: none.fll}\n"), "loaded");
}

TEST(RobotClassifier, AFuzzyDecisionOutsideTheRuleBasesRangeIsRefused) {
  const auto message = [](const std::string& yaml) {
    try {
      ClassifierModels::load(config_with(yaml));
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("loaded");
  };
  // decision 1 with the shipped anomaly range 0..1: the centroid is never above it.
  EXPECT_EQ(message("classifier:\n  kind: fuzzy\n  fuzzy: {decision: 1}\n"),
            "exp.yaml:3:21: classifier.fuzzy.decision: 1 is outside the range 0 1 of the rule "
            "base's anomaly (" +
                (kRoot / "classify/rules/default.fll").string() +
                "): the classifier would always or never say anomalous");
  EXPECT_EQ(message("classifier:\n  kind: fuzzy\n  fuzzy: {decision: 0.3}\n"), "loaded");
  EXPECT_EQ(message("classifier:\n  kind: fuzzy\n  fuzzy: {decision: 0.7}\n"), "loaded");
  // Inside the range but below every centroid the rules give: always anomalous.
  EXPECT_NE(message("classifier:\n  kind: fuzzy\n  fuzzy: {decision: 0}\n")
                .find("with decision 0 it says the same (always or never anomalous)"),
            std::string::npos);
}

TEST(RobotClassifier, AFuzzyRuleBaseThatNeverSaysAnomalousIsRefused) {
  // The shipped rules with every conclusion "low": the centroid stays below 0.5.
  std::string rules = read_file(kRoot / "classify/rules/default.fll");
  for (const char* to : {"then anomaly is high", "then anomaly is medium"})
    for (auto at = rules.find(to); at != std::string::npos; at = rules.find(to))
      rules.replace(at, std::string(to).size(), "then anomaly is low");
  const auto file = std::filesystem::temp_directory_path() /
                    ("dcabot_never_" + std::to_string(::getpid()) + ".fll");
  write_file_atomic(file, rules);
  try {
    ClassifierModels::load(
        config_with("classifier: {kind: fuzzy, fuzzy: {rules: " + file.string() + "}}\n"));
    ADD_FAILURE() << "a rule base that never says anomalous loaded";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(
                  "classifier.fuzzy.rules: " + file.string() +
                  ": with decision 0.5 it says the same (always or never anomalous) for every "
                  "signal on a grid of 0, 20, ..., 100 each: it cannot classify"),
              std::string::npos)
        << e.what();
  }
  std::filesystem::remove(file);
}

}  // namespace
}  // namespace dcabot::robot
