// The model file's fields, checked one by one before OpenCV sees the network.
#include "mlp_file.hpp"

#include <opencv2/core.hpp>

#include <charconv>
#include <cmath>
#include <limits>

#include "dcabot/classify/mlp.hpp"
#include "dcabot/common/error.hpp"

namespace dcabot::classify::detail {

[[noreturn]] void fail(const std::string& name, const std::string& field, const std::string& why) {
  throw InputError(located(name, 0, 0, field, why));
}

int int_field(const cv::FileNode& node, const std::string& name, const std::string& field, int lo,
              int hi) {
  if (node.empty()) fail(name, field, "missing");
  if (!node.isInt() || static_cast<int>(node) < lo || static_cast<int>(node) > hi)
    fail(name, field, "expected an integer in " + std::to_string(lo) + ".." + std::to_string(hi));
  return static_cast<int>(node);
}

namespace {

std::uint64_t seed_of(const cv::FileNode& node, const std::string& name, const std::string& field) {
  // save() writes them as text: FileStorage has no 64-bit integers.
  if (node.isInt()) {
    const int value = static_cast<int>(node);
    if (value < 0)
      fail(name, field,
           "expected an unsigned integer (a world seed), got " + std::to_string(value));
    return static_cast<std::uint64_t>(value);
  }
  const std::string text = node.isString() ? static_cast<std::string>(node) : std::string();
  std::uint64_t seed = 0;
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), seed);
  if (text.empty() || ec != std::errc() || end != text.data() + text.size())
    fail(name, field, "expected an unsigned 64-bit integer (a world seed), got '" + text + "'");
  return seed;
}

std::vector<std::uint64_t> seeds_field(const cv::FileNode& node, const std::string& name) {
  const std::string field = "training_seeds";
  if (node.empty())
    fail(name, field,
         "missing: a model names the world seeds it was trained on, so that no evaluation run "
         "is one of them (dcabot train writes them)");
  if (!node.isSeq() || node.size() == 0)
    fail(name, field, "expected a list of at least one world seed");
  std::vector<std::uint64_t> seeds;
  for (int i = 0; i < static_cast<int>(node.size()); ++i)
    seeds.push_back(seed_of(node[i], name, field + "[" + std::to_string(i) + "]"));
  return seeds;
}

/// network.layer_sizes, as FileStorage writes a Mat of int or as a plain list.
std::vector<int> layer_sizes(const cv::FileNode& node, const std::string& name) {
  const std::string field = "network.layer_sizes";
  cv::FileNode list = node;
  if (node.isMap()) {
    if (static_cast<std::string>(node["dt"]) != "i")
      fail(name, field + ".dt", "expected i (a matrix of integers)");
    list = node["data"];
  }
  const int most = kMaxHiddenLayers + 2;
  if (!list.isSeq() || list.size() < 3 || list.size() > static_cast<std::size_t>(most))
    fail(name, field,
         "expected a list of 3 to " + std::to_string(most) +
             " layer sizes (inputs, at least one hidden layer, one output)");
  if (node.isMap() &&
      static_cast<long long>(static_cast<int>(node["rows"])) * static_cast<int>(node["cols"]) !=
          static_cast<long long>(list.size()))
    fail(name, field, "rows x cols is not the number of values in data");
  std::vector<int> sizes;
  const int last = static_cast<int>(list.size()) - 1;
  for (int i = 0; i <= last; ++i)  // OpenCV wants two neurons or more in a hidden layer
    sizes.push_back(int_field(list[i], name, field + "[" + std::to_string(i) + "]",
                              i == 0 || i == last ? 1 : kMinNeurons, kMaxNeurons));
  return sizes;
}

/// A list of exactly `count` finite numbers.
void finite_reals(const cv::FileNode& node, const std::string& name, const std::string& field,
                  std::size_t count) {
  if (node.empty()) fail(name, field, "missing");
  if (!node.isSeq() || node.size() != count)
    fail(name, field, "expected a list of " + std::to_string(count) + " numbers");
  for (int i = 0; i < static_cast<int>(count); ++i) {
    const cv::FileNode v = node[i];
    if (!(v.isReal() || v.isInt()) || !std::isfinite(static_cast<double>(v)))
      fail(name, field + "[" + std::to_string(i) + "]", "expected a finite number");
  }
}

void check_network(const cv::FileNode& net, int history, const std::string& name) {
  if (!net.isMap()) fail(name, "network", "missing (the trained weights)");
  const std::vector<int> sizes = layer_sizes(net["layer_sizes"], name);
  const int inputs = 3 * (history + 1);
  if (sizes.front() != inputs)
    fail(name, "network.layer_sizes[0]",
         std::to_string(sizes.front()) + " inputs, but history " + std::to_string(history) +
             " gives 3 x (history + 1) = " + std::to_string(inputs));
  if (sizes.back() != 1) fail(name, "network.layer_sizes", "the last layer must be one output");
  if (static_cast<std::string>(net["activation_function"]) != "SIGMOID_SYM")
    fail(name, "network.activation_function", "expected SIGMOID_SYM (what dcabot trains)");
  for (const char* p : {"f_param1", "f_param2"}) {
    const cv::FileNode v = net[p];
    if (!(v.isReal() || v.isInt()) || !std::isfinite(static_cast<double>(v)))
      fail(name, std::string("network.") + p, "expected a finite number");
  }
  finite_reals(net["input_scale"], name, "network.input_scale", 2U * static_cast<unsigned>(inputs));
  finite_reals(net["output_scale"], name, "network.output_scale", 2);
  finite_reals(net["inv_output_scale"], name, "network.inv_output_scale", 2);
  // predict() returns a float: SIGMOID_SYM's output, at most |f_param2|, scaled
  // and shifted by output_scale, must fit one (else the verdict is inf > 0).
  const cv::FileNode out = net["output_scale"];
  const double largest =
      std::abs(static_cast<double>(net["f_param2"])) * std::abs(static_cast<double>(out[0])) +
      std::abs(static_cast<double>(out[1]));
  if (!(largest <= std::numeric_limits<float>::max()))
    fail(name, "network.output_scale",
         "the network's output would not fit a float (|f_param2| x |scale| + |shift| above "
         "3.4e38)");
  const cv::FileNode weights = net["weights"];
  if (!weights.isSeq() || weights.size() != sizes.size() - 1)
    fail(name, "network.weights",
         "expected " + std::to_string(sizes.size() - 1) +
             " weight matrices, one per layer after "
             "the inputs");
  for (std::size_t k = 1; k < sizes.size(); ++k)
    finite_reals(weights[static_cast<int>(k - 1)], name,
                 "network.weights[" + std::to_string(k - 1) + "]",
                 static_cast<std::size_t>(sizes[k - 1] + 1) * static_cast<std::size_t>(sizes[k]));
}

}  // namespace

std::vector<std::uint64_t> training_seeds_field(const cv::FileNode& node, const std::string& name) {
  return seeds_field(node, name);
}

ModelFields check_model_file(const cv::FileNode& root, const std::string& name) {
  if (!root.isMap()) fail(name, "", "not a dcabot MLP model (a YAML map with format dcabot-mlp-1)");
  const cv::FileNode format = root["format"];
  if (!format.isString() || static_cast<std::string>(format) != kMlpFormat)
    fail(name, "format", std::string("not a dcabot MLP model (expected ") + kMlpFormat + ")");
  ModelFields fields;
  fields.history = int_field(root["history"], name, "history", 0, kMaxHistory);
  const cv::FileNode description = root["description"];
  if (!description.empty() && !description.isString()) fail(name, "description", "expected a text");
  fields.description = static_cast<std::string>(description);
  fields.training_seeds = seeds_field(root["training_seeds"], name);
  check_network(root["network"], fields.history, name);
  return fields;
}

}  // namespace dcabot::classify::detail
