// Model files that are not whole networks: each one refused with the file and
// the field (issue 24, class 3), never a crash, a "stoull", or a network that
// answers NaN.
#include <gtest/gtest.h>

#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>

#include "dcabot/classify/mlp.hpp"
#include "dcabot/common/error.hpp"

namespace dcabot::classify {
namespace {

/// A hand-made model: history 0 (3 inputs), two hidden neurons (the second
/// with zero weights: OpenCV wants two), one output,
/// every scale 1 with shift 0. Its output for row x is the output layer
/// applied to the hidden one: out = f(wo * f(w . x + b) + bo), with OpenCV's
/// SIGMOID_SYM f(s) = beta (1 - e^(-alpha s)) / (1 + e^(-alpha s)) =
/// beta tanh(alpha s / 2); alpha = f_param1 = 2/3, beta = f_param2 = 1.7159.
/// Each weight matrix lists the inputs' rows, then the bias row.
std::string model_text(const std::string& network_tail = "") {
  return R"(%YAML:1.0
---
format: dcabot-mlp-1
history: 0
description: "hand-made"
training_seeds: [ "42", "18446744073709551615" ]
network:
   format: 3
   layer_sizes: !!opencv-matrix
      rows: 1
      cols: 3
      dt: i
      data: [ 3, 2, 1 ]
   activation_function: SIGMOID_SYM
   f_param1: 6.6666666666666663e-01
   f_param2: 1.7159000000000000e+00
   min_val: -9.4999999999999996e-01
   max_val: 9.4999999999999996e-01
   min_val1: -9.7999999999999998e-01
   max_val1: 9.7999999999999998e-01
   input_scale: [ 1., 0., 1., 0., 1., 0. ]
   output_scale: [ 1., 0. ]
   inv_output_scale: [ 1., 0. ]
   weights:
      - [ 1., 0., 0., 0., -1., 0., 0., 0. ]
      - [ 2., 0., 0. ]
)" + network_tail;
}

/// `text` with the first `from` replaced by `to`.
std::string edited(std::string text, const std::string& from, const std::string& to) {
  const auto at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  return text.replace(at, from.size(), to);
}

std::string refusal(const std::string& text) {
  try {
    MlpModel::from_text(text, "model.yml");
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

void expect_refused(const std::string& text, const std::string& says) {
  const std::string why = refusal(text);
  EXPECT_EQ(why.rfind("model.yml:", 0), 0U) << why;
  EXPECT_NE(why.find(says), std::string::npos) << "expected '" << says << "' in: " << why;
}

TEST(MlpFile, AHandMadeModelLoadsAndComputesWhatItSays) {
  const MlpModel model = MlpModel::from_text(model_text(), "model.yml");
  EXPECT_EQ(model.history(), 0);
  EXPECT_EQ(model.training_seeds(), (std::vector<std::uint64_t>{42, 18446744073709551615ULL}));
  // Row (0.5, 0.2, 0.1): first hidden s = 0.5 - 0.1 = 0.4, h = 1.7159 tanh(0.4 / 3),
  // second 0; out = 1.7159 tanh(2 h / 3), through the unit output scale.
  const double h = 1.7159 * std::tanh(0.4 / 3);
  EXPECT_NEAR(model.output({0.5F, 0.2F, 0.1F}), 1.7159 * std::tanh(2 * h / 3), 1e-5);
}

TEST(MlpFile, OnlyTheFormatLineIsRefusedNotACrash) {
  // It crashed in MlpModel::load (getLayerSizes() of an empty network).
  expect_refused("%YAML:1.0\n---\nformat: dcabot-mlp-1\n", "model.yml: history: missing");
  const std::string no_network = model_text().substr(0, model_text().find("network:"));
  expect_refused(no_network, "network: missing");
  expect_refused(edited(model_text(), "format: dcabot-mlp-1", "format: dcabot-mlp-2"),
                 "format: not a dcabot MLP model");
}

TEST(MlpFile, TrainingSeedsMustBeThereAndBeUnsignedIntegers) {
  const std::string seeds = R"(training_seeds: [ "42", "18446744073709551615" ])";
  expect_refused(
      edited(model_text(), seeds, R"(training_seeds: [ "abc" ])"),
      "training_seeds[0]: expected an unsigned 64-bit integer (a world seed), got 'abc'");
  expect_refused(edited(model_text(), seeds, ""), "training_seeds: missing");
  expect_refused(edited(model_text(), seeds, "training_seeds: []"), "at least one world seed");
  expect_refused(edited(model_text(), seeds, R"(training_seeds: [ "1", "18446744073709551616" ])"),
                 "training_seeds[1]");
  expect_refused(edited(model_text(), seeds, "training_seeds: [ -3 ]"), "got -3");
  expect_refused(edited(model_text(), seeds, R"(training_seeds: [ "12x" ])"), "got '12x'");
  expect_refused(edited(model_text(), seeds, "training_seeds: 7"), "expected a list");
  EXPECT_EQ(refusal(edited(model_text(), seeds, "training_seeds: [ 7 ]")), "");
}

TEST(MlpFile, NonFiniteWeightsAndScalesAreRefused) {
  expect_refused(edited(model_text(), "- [ 1., 0., 0., 0., -1., 0., 0., 0. ]",
                        "- [ .nan, .nan, .nan, .nan, .nan, .nan, .nan, .nan ]"),
                 "network.weights[0][0]: expected a finite number");
  expect_refused(edited(model_text(), "- [ 2., 0., 0. ]", "- [ 2., .inf, 0. ]"),
                 "network.weights[1][1]: expected a finite number");
  expect_refused(edited(model_text(), "input_scale: [ 1., 0.,", "input_scale: [ -.inf, 0.,"),
                 "network.input_scale[0]");
  expect_refused(edited(model_text(), "output_scale: [ 1., 0. ]", "output_scale: [ 1., x ]"),
                 "network.output_scale[1]");
  expect_refused(edited(model_text(), "f_param2: 1.7159000000000000e+00", "f_param2: .nan"),
                 "network.f_param2");
}

TEST(MlpFile, AnOutputScaleBeyondAFloatIsRefused) {
  // The fuzzer's input: finite as a double, 1.7159 x 1.9e115 is inf as predict()'s float.
  expect_refused(edited(model_text(), "output_scale: [ 1., 0. ]", "output_scale: [ 1.9e115, 0. ]"),
                 "network.output_scale: the network's output would not fit a float");
  expect_refused(edited(model_text(), "output_scale: [ 1., 0. ]", "output_scale: [ 1., -3.5e38 ]"),
                 "network.output_scale: the network's output would not fit a float");
  // 1.7159 x 1e38 = 1.7e38 fits.
  EXPECT_EQ(refusal(edited(model_text(), "output_scale: [ 1., 0. ]", "output_scale: [ 1e38, 0. ]")),
            "");
}

TEST(MlpFile, LayerSizesMustMatchTheHistoryAndTheWeights) {
  expect_refused(edited(model_text(), "history: 0", "history: 2"),
                 "network.layer_sizes[0]: 3 inputs, but history 2 gives 3 x (history + 1) = 9");
  expect_refused(edited(model_text(), "history: 0", "history: -1"), "history: expected an integer");
  expect_refused(edited(model_text(), "history: 0", "history: 101"),
                 "history: expected an integer");
  expect_refused(edited(model_text(), "data: [ 3, 2, 1 ]", "data: [ 3, 2, 2 ]"),
                 "the last layer must be one output");
  expect_refused(edited(model_text(), "data: [ 3, 2, 1 ]", "data: [ 3, 1, 1 ]"),
                 "network.layer_sizes[1]: expected an integer in 2..1000");
  expect_refused(edited(model_text(), "data: [ 3, 2, 1 ]", "data: [ 3, 2000000000, 1 ]"),
                 "network.layer_sizes[1]: expected an integer in 2..1000");
  expect_refused(edited(model_text(), "cols: 3", "cols: 4"), "rows x cols");
  expect_refused(
      edited(edited(model_text(), "cols: 3", "cols: 2"), "data: [ 3, 2, 1 ]", "data: [ 3, 2 ]"),
      "expected a list of 3 to 18 layer sizes");
  expect_refused(edited(model_text(), "dt: i", "dt: d"), "network.layer_sizes.dt");
  expect_refused(edited(model_text(), "- [ 2., 0., 0. ]\n", ""),
                 "network.weights: expected 2 weight matrices");
  expect_refused(edited(model_text(), "- [ 1., 0., 0., 0., -1., 0., 0., 0. ]", "- [ 1., 0. ]"),
                 "network.weights[0]: expected a list of 8 numbers");
  expect_refused(edited(model_text(), "input_scale: [ 1., 0., 1., 0., 1., 0. ]", "input_scale: []"),
                 "network.input_scale: expected a list of 6 numbers");
  expect_refused(
      edited(model_text(), "activation_function: SIGMOID_SYM", "activation_function: RELU"),
      "network.activation_function: expected SIGMOID_SYM");
}

TEST(MlpFile, MalformedYamlIsRefusedBeforeOpenCvsParserLoopsOnIt) {
  // Each of these (from fuzz/mlp_model_fuzz, minimised) kept OpenCV 4.6's
  // FileStorage in an endless loop; now yaml-cpp refuses them with a line.
  expect_refused(std::string("%YAML:1.0\n  x: 1\nzz--1\nb"), "model.yml:3:");
  expect_refused(std::string("%YAML:1.0\n  os: 4\not--1\nstoK\n"), "model.yml:3:");
  expect_refused(std::string("%YAML:1.\n    os: 4\not--1\nstoK"),
                 "model.yml:1:1: an MLP model opens with the line %YAML:1.0");
  std::string with_nul = model_text();
  with_nul.insert(with_nul.find("network:") + 9, std::string(" \0\0  :x", 8));
  expect_refused(with_nul, "a NUL byte");
  expect_refused(std::string("%YAML:1.0\n---\n- 1\n- 2\n"), "expected a mapping");
  // yaml-cpp 0.7's LoadAll never returned on this one (so the check asks
  // for a second document once rather than loading them all).
  expect_refused(std::string("%YAML:1.0\n---\n!fo.0\n, 1., 0. ]\n ]%\x0e"), "model.yml:");
}

TEST(MlpFile, LoadNamesTheFile) {
  const auto file = std::filesystem::temp_directory_path() /
                    ("dcabot_mlp_file_" + std::to_string(getpid()) + ".yml");
  std::ofstream(file) << "%YAML:1.0\n---\nformat: dcabot-mlp-1\n";
  try {
    MlpModel::load(file);
    ADD_FAILURE() << "a model of one line loaded";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()), file.string() + ": history: missing");
  }
  std::ofstream(file) << "format: [unclosed\n";
  EXPECT_THROW(MlpModel::load(file), InputError);
  std::filesystem::remove(file);
}

}  // namespace
}  // namespace dcabot::classify
