// The model of normal: k-nearest-neighbour means checked by hand, the RMS
// error, a save/load round trip, and bad model files refused with the field.
#include "dcabot/classify/normal_model.hpp"

#include <gtest/gtest.h>

#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>

#include "dcabot/common/error.hpp"

namespace dcabot::classify {
namespace {

/// Four samples, one beam (two outputs): at the corners of a 1 m square, heading 0.
NormalSet corners() {
  NormalSet set;
  set.features.beams = 1;
  set.samples = {
      {0, 0, 0, {0.1, 0.0}}, {1, 0, 0, {0.3, 0.5}}, {0, 1, 0, {0.5, 0.0}}, {1, 1, 0, {0.7, 1.0}}};
  set.run_seeds = {7};
  set.description = "hand-made";
  return set;
}

TEST(NormalModel, PredictsTheMeanOfTheNearestSamples) {
  const NormalModel one = NormalModel::train(corners(), {.neighbours = 1, .heading_weight_m = 0.3});
  EXPECT_EQ(one.samples(), 4U);
  // k = 1: the reading of the nearest corner, exactly (floats of 0.3 and 0.5).
  const std::vector<double> near_10 = one.predict(0.9, 0.2, 0);
  ASSERT_EQ(near_10.size(), 2U);
  EXPECT_DOUBLE_EQ(near_10[0], static_cast<double>(0.3F));
  EXPECT_DOUBLE_EQ(near_10[1], 0.5);
  // k = 2 at (0.1, 0.8): (0, 1) is 0.224 m away, (0, 0) 0.806 m, (1, 1) 0.922 m.
  const NormalModel two = NormalModel::train(corners(), {.neighbours = 2, .heading_weight_m = 0.3});
  const std::vector<double> mean = two.predict(0.1, 0.8, 0);
  EXPECT_NEAR(mean[0], (0.5 + 0.1) / 2, 1e-7);
  EXPECT_NEAR(mean[1], 0.0, 1e-7);
  // k = 4: every sample.
  const NormalModel all = NormalModel::train(corners(), {.neighbours = 4, .heading_weight_m = 0.3});
  EXPECT_NEAR(all.predict(5, 5, 0)[0], 0.4, 1e-7);
  EXPECT_NEAR(all.predict(5, 5, 0)[1], 0.375, 1e-7);
}

TEST(NormalModel, HeadingCountsAsDistanceByItsWeight) {
  NormalSet set = corners();
  set.samples = {{0, 0, 0, {0.2, 0}}, {0.5, 0, 180, {0.8, 0}}};
  // At (0, 0) facing 180 deg: sample 0 is 0 m away in x, y but 2 w in (w cos, w sin);
  // sample 1 is 0.5 m away and 0 in heading. w = 0.3: 0.6 > 0.5, sample 1 is nearer.
  const auto near = NormalModel::train(set, {.neighbours = 1, .heading_weight_m = 0.3});
  EXPECT_NEAR(near.predict(0, 0, 180)[0], 0.8, 1e-7);
  // w = 0.2: 0.4 < 0.5, sample 0 is nearer.
  const auto light = NormalModel::train(set, {.neighbours = 1, .heading_weight_m = 0.2});
  EXPECT_NEAR(light.predict(0, 0, 180)[0], 0.2, 1e-7);
}

TEST(NormalModel, ErrorIsTheRootMeanSquare) {
  EXPECT_DOUBLE_EQ(normal_error({0.5, 0.5}, {0.5, 0.5}), 0);
  // differences 0.3 and 0.4: sqrt((0.09 + 0.16) / 2) = sqrt(0.125)
  EXPECT_DOUBLE_EQ(normal_error({0.3, 0.0}, {0.0, 0.4}), std::sqrt(0.125));
  EXPECT_THROW(normal_error({0.1}, {0.1, 0.2}), std::invalid_argument);
}

TEST(NormalModel, TrainRefusesTooFewSamplesOrWrongReadings) {
  EXPECT_THROW(NormalModel::train(corners(), {.neighbours = 5}), std::invalid_argument);
  NormalSet bad = corners();
  bad.samples[2].reading = {0.1};
  EXPECT_THROW(NormalModel::train(bad, {.neighbours = 1}), std::invalid_argument);
}

std::filesystem::path temp_file(const std::string& name) {
  return std::filesystem::temp_directory_path() /
         ("dcabot_normal_" + std::to_string(::getpid()) + "_" + name);
}

std::string text_of(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

TEST(NormalModel, SavesAndLoadsTheSameModel) {
  const auto file = temp_file("round.yml");
  const NormalModel trained =
      NormalModel::train(corners(), {.neighbours = 2, .heading_weight_m = 0.25});
  trained.save(file);
  const NormalModel loaded = NormalModel::load(file);
  EXPECT_EQ(loaded.samples(), 4U);
  EXPECT_EQ(loaded.features().beams, 1);
  EXPECT_EQ(loaded.params().neighbours, 2);
  EXPECT_DOUBLE_EQ(loaded.params().heading_weight_m, 0.25);
  EXPECT_EQ(loaded.training_seeds(), std::vector<std::uint64_t>{7});
  EXPECT_EQ(loaded.description(), "hand-made");
  for (double x : {0.0, 0.3, 0.8, 2.0})
    EXPECT_EQ(loaded.predict(x, 0.4, 30), trained.predict(x, 0.4, 30)) << x;
  std::filesystem::remove(file);
}

/// The saved text of the corners model with `from` replaced by `to`.
std::string edited_model(const std::string& from, const std::string& to) {
  const auto file = temp_file("edit.yml");
  NormalModel::train(corners(), {.neighbours = 2}).save(file);
  std::string text = text_of(file);
  std::filesystem::remove(file);
  const auto at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from << "\n" << text;
  return at == std::string::npos ? text : text.replace(at, from.size(), to);
}

void expect_refused(const std::string& text, const std::string& message) {
  try {
    NormalModel::from_text(text, "normal.yml");
    ADD_FAILURE() << "accepted:\n" << text;
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(message), std::string::npos) << e.what();
  }
}

TEST(NormalModel, RefusesBadFilesNamingTheField) {
  expect_refused("format: dcabot-normal-1\n", "normal.yml:1:1: a model of normal opens with");
  expect_refused(edited_model("dcabot-normal-1", "dcabot-mlp-1"), "normal.yml: format:");
  expect_refused(edited_model("neighbours: 2", "neighbours: 9"), "normal.yml: neighbours:");
  expect_refused(edited_model("samples: 4", "samples: 5"),
                 "normal.yml: poses: expected a list of 15");
  expect_refused(edited_model("beams: 1", "beams: 2"),
                 "normal.yml: readings: expected a list of 12");
  expect_refused(edited_model("beams: 1", "beams: 0"), "normal.yml: features.beams:");
  expect_refused(edited_model("training_seeds", "seeds"), "normal.yml: training_seeds: missing");
  const std::string first = "readings: [ 1.0000000149011612e-01";  // 0.1F
  expect_refused(edited_model(first, "readings: [ 1.5"),
                 "normal.yml: readings[0]: expected a number in 0..1");
  expect_refused(edited_model(first, "readings: [ .nan"), "normal.yml: readings[0]:");
  expect_refused(edited_model(first, "readings: [ \"x\""), "normal.yml: readings[0]:");
  expect_refused(edited_model("heading_weight_m:", "heading_weight_m: [1]\nx:"),
                 "normal.yml: heading_weight_m:");
  expect_refused(edited_model("format:", "  format:"), "normal.yml:");
  EXPECT_THROW(NormalModel::load(temp_file("absent.yml")), InputError);
}

}  // namespace
}  // namespace dcabot::classify
