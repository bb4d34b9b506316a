#pragma once
// A small multilayer perceptron (OpenCV's cv::ml::ANN_MLP). Unlike the DCA it
// is SUPERVISED: it is trained on labelled cycles (the theoretical class of
// the true pose's antigen) from training runs whose seeds are disjoint from
// every evaluation run's. Inputs: PAMP, danger and safe scaled to 0..1, for
// the current cycle and `history` cycles before it. Saved and loaded with
// OpenCV's FileStorage, with the training set's description beside the weights.
#include <cstdint>
#include <deque>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "dcabot/classify/classifier.hpp"
#include "dcabot/common/schema.hpp"

namespace cv {
class FileStorage;
namespace ml {
class ANN_MLP;
}
}  // namespace cv

namespace dcabot::classify {

/// The `format:` of a model file.
inline constexpr const char* kMlpFormat = "dcabot-mlp-1";
/// What a model file may hold (and dcabot train may make): cycles of history,
/// neurons per hidden layer (OpenCV's ANN_MLP needs two or more), hidden layers.
inline constexpr int kMaxHistory = 100;
inline constexpr int kMinNeurons = 2;
inline constexpr int kMaxNeurons = 1000;
inline constexpr int kMaxHiddenLayers = 16;

/// The input row of one cycle: (pamp, danger, safe) / 100 for the current
/// cycle first, then each earlier one; cycles before the first count as all zero.
class FeatureWindow {
 public:
  explicit FeatureWindow(int history);
  /// Pushes one cycle's signals; returns its row (3 * (history + 1) values).
  const std::vector<float>& push(const dca::Signals& signals);
  int width() const { return static_cast<int>(row_.size()); }

 private:
  int history_;
  std::deque<dca::Signals> past_;
  std::vector<float> row_;
};

struct TrainingSet {
  int history{0};                        ///< cycles of history per row
  std::vector<float> rows;               ///< row-major, 3 * (history + 1) per sample
  std::vector<int> labels;               ///< 1 anomalous, 0 normal, one per row
  std::vector<std::uint64_t> run_seeds;  ///< world seeds of the runs the rows came from
  std::string description;               ///< how it was made (for the model file)
  std::size_t samples() const { return labels.size(); }
};

/// The defaults here, the ranges in visit() (the schema `dcabot train`'s options come from).
struct MlpTrainParams {
  std::vector<int> hidden{8};  ///< neurons per hidden layer
  int max_iterations{300};
  double epsilon{1e-5};        ///< RPROP stops when the error changes less than this
  bool balance_classes{true};  ///< weight samples so both classes weigh the same in total
};

template <class Archive>
void visit(Archive& a, MlpTrainParams& p) {
  a(p.hidden, "hidden", {.range = {1, 1000}, .size = {1, 16}, .help = "neurons per hidden layer"});
  a(p.max_iterations, "max_iterations",
    {.range = {1, 1000000}, .help = "RPROP iterations at most"});
  a(p.epsilon, "epsilon",
    {.range = {.min = 0, .min_open = true}, .help = "RPROP stops when the error changes less"});
  a(p.balance_classes, "balance_classes", {.help = "both classes weigh the same in total"});
}

class MlpModel {
 public:
  /// Trains with RPROP on one thread. OpenCV draws the initial weights from a
  /// generator of its own with a fixed seed, so the same set gives the same network.
  /// std::invalid_argument for an empty set or a set with one class only.
  static MlpModel train(const TrainingSet& set, const MlpTrainParams& params);
  /// InputError naming the file and the field when it is missing or not a
  /// whole dcabot MLP model: format, history (0..kMaxHistory), training_seeds
  /// (at least one, each an unsigned integer), and a network whose layer sizes
  /// are 3 x (history + 1), 1..kMaxHiddenLayers hidden layers of
  /// kMinNeurons..kMaxNeurons, one output, with every scale and weight there and finite.
  static MlpModel load(const std::filesystem::path& file);
  /// The same from the file's text (`name` stands for the file in errors).
  static MlpModel from_text(const std::string& yaml, const std::string& name);
  void save(const std::filesystem::path& file) const;

  /// The network's output for one row (> 0: anomalous).
  double output(const std::vector<float>& row) const;
  int history() const { return history_; }
  const std::vector<std::uint64_t>& training_seeds() const { return training_seeds_; }
  const std::string& description() const { return description_; }

 private:
  MlpModel() = default;
  static MlpModel from_storage(const cv::FileStorage& fs, const std::string& name);
  std::shared_ptr<cv::ml::ANN_MLP> net_;  // cv::Ptr is a std::shared_ptr in OpenCV 4
  int history_{0};
  std::vector<std::uint64_t> training_seeds_;
  std::string description_;
};

/// Anomalous when the network's output for the cycle's window is > 0.
std::unique_ptr<Decider> make_mlp(const MlpModel& model);

}  // namespace dcabot::classify
