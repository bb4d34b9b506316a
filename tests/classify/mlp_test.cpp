// The neural classifier: it learns a separable rule, saves and loads without
// change, trains reproducibly, and its history window is what it says.
#include "dcabot/classify/mlp.hpp"

#include <gtest/gtest.h>

#include <unistd.h>

#include <cstdio>
#include <filesystem>

#include "dcabot/common/error.hpp"
#include "dcabot/common/rng.hpp"
#include "stream.hpp"

namespace dcabot::classify {
namespace {

/// Random signals labelled by the rule "PAMP > 40 and safe < 40".
TrainingSet separable(std::uint64_t seed, int n, int history = 0) {
  TrainingSet set;
  set.history = history;
  set.run_seeds = {seed};
  set.description = "synthetic: pamp > 40 and safe < 40";
  Rng rng(seed);
  FeatureWindow window(history);
  for (int i = 0; i < n; ++i) {
    const dca::Signals s{rng.uniform(0, 100), rng.uniform(0, 100), rng.uniform(0, 100)};
    const auto& row = window.push(s);
    set.rows.insert(set.rows.end(), row.begin(), row.end());
    set.labels.push_back(s.pamp > 40 && s.safe < 40 ? 1 : 0);
  }
  return set;
}

double accuracy(const MlpModel& model, const TrainingSet& test_set) {
  const int width = 3 * (test_set.history + 1);
  int right = 0;
  for (std::size_t i = 0; i < test_set.samples(); ++i) {
    const std::vector<float> row(test_set.rows.begin() + static_cast<long>(i) * width,
                                 test_set.rows.begin() + static_cast<long>(i + 1) * width);
    right += (model.output(row) > 0) == (test_set.labels[i] == 1) ? 1 : 0;
  }
  return static_cast<double>(right) / static_cast<double>(test_set.samples());
}

TEST(Mlp, LearnsASeparableRuleAndClassifiesTheKnownStream) {
  const MlpModel model = MlpModel::train(separable(1, 3000), {});
  EXPECT_GT(accuracy(model, separable(2, 2000)), 0.95);
  auto c = make_deciding(make_mlp(model));
  const auto m = test::mcavs(*c, test::known_stream());
  EXPECT_GT(m.at(1), 0.6);
  EXPECT_LE(m.at(2), 0.6);
  EXPECT_LE(m.at(3), 0.6);
}

TEST(Mlp, SaveAndLoadRoundTrip) {
  const auto file =
      std::filesystem::temp_directory_path() / ("dcabot_mlp_" + std::to_string(getpid()) + ".yml");
  TrainingSet set = separable(3, 1000, 2);
  set.run_seeds = {18446744073709551615ULL, 7};  // u64 seeds survive FileStorage
  const MlpModel trained = MlpModel::train(set, {.hidden = {6, 4}});
  trained.save(file);
  const MlpModel loaded = MlpModel::load(file);
  std::filesystem::remove(file);
  EXPECT_EQ(loaded.history(), 2);
  EXPECT_EQ(loaded.training_seeds(), set.run_seeds);
  EXPECT_EQ(loaded.description(), set.description);
  FeatureWindow window(2);
  Rng rng(9);
  for (int i = 0; i < 200; ++i) {
    const auto& row = window.push({rng.uniform(0, 100), rng.uniform(0, 100), rng.uniform(0, 100)});
    EXPECT_EQ(loaded.output(row), trained.output(row));
  }
}

TEST(Mlp, TheSameSetGivesTheSameNetwork) {
  const TrainingSet set = separable(4, 800);
  const MlpModel a = MlpModel::train(set, {}), b = MlpModel::train(set, {});
  const MlpModel c = MlpModel::train(separable(5, 800), {});
  const std::vector<float> row{0.5F, 0.2F, 0.1F};
  EXPECT_EQ(a.output(row), b.output(row));
  EXPECT_NE(a.output(row), c.output(row));
}

TEST(Mlp, RefusesOneClassAndBadFiles) {
  TrainingSet one = separable(5, 100);
  for (int& label : one.labels) label = 0;
  EXPECT_THROW(MlpModel::train(one, {}), std::invalid_argument);
  EXPECT_THROW(MlpModel::load("/nonexistent/model.yml"), InputError);
  const auto file = std::filesystem::temp_directory_path() /
                    ("dcabot_not_mlp_" + std::to_string(getpid()) + ".yml");
  {
    std::FILE* f = std::fopen(file.c_str(), "w");
    std::fputs("%YAML:1.0\n---\nformat: something-else\n", f);
    std::fclose(f);
  }
  EXPECT_THROW(MlpModel::load(file), InputError);
  std::filesystem::remove(file);
}

TEST(FeatureWindow, CurrentCycleFirstThenHistoryThenZeros) {
  FeatureWindow w(2);
  EXPECT_EQ(w.width(), 9);
  EXPECT_EQ(w.push({10, 20, 30}), (std::vector<float>{0.1F, 0.2F, 0.3F, 0, 0, 0, 0, 0, 0}));
  w.push({40, 50, 60});
  EXPECT_EQ(w.push({70, 80, 90}),
            (std::vector<float>{0.7F, 0.8F, 0.9F, 0.4F, 0.5F, 0.6F, 0.1F, 0.2F, 0.3F}));
  EXPECT_EQ(w.push({0, 0, 100})[6], 0.4F);  // the oldest has left the window
}

}  // namespace
}  // namespace dcabot::classify
