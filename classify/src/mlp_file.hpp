#pragma once
// The checks a model file passes before OpenCV reads its network: every field
// present, of the right type and size, every number finite, so that
// ANN_MLP::read never meets an empty, short or inconsistent network.
#include <cstdint>
#include <string>
#include <vector>

namespace cv {
class FileNode;
}

namespace dcabot::classify::detail {

/// InputError naming the model file `name` and its `field`.
[[noreturn]] void fail(const std::string& name, const std::string& field, const std::string& why);

/// An integer field within lo..hi; InputError naming `name` and `field` otherwise.
int int_field(const cv::FileNode& node, const std::string& name, const std::string& field, int lo,
              int hi);

/// The fields of a dcabot model file other than the network's weights.
struct ModelFields {
  int history{0};
  std::string description;
  std::vector<std::uint64_t> training_seeds;
};

/// A model's `training_seeds` (at least one unsigned 64-bit seed, each
/// written as text); InputError naming `name` and the field otherwise.
std::vector<std::uint64_t> training_seeds_field(const cv::FileNode& node, const std::string& name);

/// Checks `root` (the whole file) field by field; InputError naming `name`
/// and the field otherwise.
ModelFields check_model_file(const cv::FileNode& root, const std::string& name);

}  // namespace dcabot::classify::detail
