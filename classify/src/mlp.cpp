#include "dcabot/classify/mlp.hpp"

#include <opencv2/core.hpp>
#include <opencv2/ml.hpp>

#include <stdexcept>

#include "dcabot/common/error.hpp"
#include "mlp_file.hpp"
#include "mlp_text.hpp"

namespace dcabot::classify {
namespace {

/// Restores OpenCV's thread count when training ends, however it ends.
struct SingleThread {
  SingleThread() : previous(cv::getNumThreads()) { cv::setNumThreads(1); }
  ~SingleThread() { cv::setNumThreads(previous); }
  SingleThread(const SingleThread&) = delete;
  SingleThread& operator=(const SingleThread&) = delete;
  int previous;
};

}  // namespace

FeatureWindow::FeatureWindow(int history)
    : history_(history), row_(static_cast<std::size_t>(3 * (history + 1)), 0.0F) {
  if (history < 0) throw std::invalid_argument("FeatureWindow: history must be >= 0");
}

const std::vector<float>& FeatureWindow::push(const dca::Signals& s) {
  past_.push_front(s);
  if (static_cast<int>(past_.size()) > history_ + 1) past_.pop_back();
  std::fill(row_.begin(), row_.end(), 0.0F);
  for (std::size_t k = 0; k < past_.size(); ++k) {
    row_[3 * k] = static_cast<float>(past_[k].pamp / 100.0);
    row_[3 * k + 1] = static_cast<float>(past_[k].danger / 100.0);
    row_[3 * k + 2] = static_cast<float>(past_[k].safe / 100.0);
  }
  return row_;
}

MlpModel MlpModel::train(const TrainingSet& set, const MlpTrainParams& params) {
  const int width = 3 * (set.history + 1);
  const auto n = static_cast<int>(set.samples());
  if (n == 0 || set.rows.size() != static_cast<std::size_t>(n) * static_cast<std::size_t>(width))
    throw std::invalid_argument("MlpModel::train: empty training set or rows of the wrong width");
  int positives = 0;
  for (int label : set.labels) positives += label == 1 ? 1 : 0;
  if (positives == 0 || positives == n)
    throw std::invalid_argument("MlpModel::train: the training set holds one class only");
  const cv::Mat rows(n, width, CV_32F, const_cast<float*>(set.rows.data()));
  cv::Mat targets(n, 1, CV_32F), weights(n, 1, CV_32F);
  for (int i = 0; i < n; ++i) {
    const bool anomalous = set.labels[static_cast<std::size_t>(i)] == 1;
    targets.at<float>(i) = anomalous ? 1.0F : -1.0F;  // inside SIGMOID_SYM's range
    const int of_class = anomalous ? positives : n - positives;
    weights.at<float>(i) = params.balance_classes ? 0.5F * static_cast<float>(n) / of_class : 1.0F;
  }
  std::vector<int> layers{width};
  layers.insert(layers.end(), params.hidden.begin(), params.hidden.end());
  layers.push_back(1);
  cv::Ptr<cv::ml::ANN_MLP> net = cv::ml::ANN_MLP::create();
  net->setLayerSizes(layers);
  net->setActivationFunction(cv::ml::ANN_MLP::SIGMOID_SYM);
  net->setTrainMethod(cv::ml::ANN_MLP::RPROP);
  net->setTermCriteria(cv::TermCriteria(cv::TermCriteria::MAX_ITER + cv::TermCriteria::EPS,
                                        params.max_iterations, params.epsilon));
  const SingleThread one_thread;
  net->train(cv::ml::TrainData::create(rows, cv::ml::ROW_SAMPLE, targets, cv::noArray(),
                                       cv::noArray(), weights));
  MlpModel model;
  model.net_ = net;
  model.history_ = set.history;
  model.training_seeds_ = set.run_seeds;
  model.description_ = set.description;
  return model;
}

void MlpModel::save(const std::filesystem::path& file) const {
  cv::FileStorage fs(file.string(), cv::FileStorage::WRITE);
  if (!fs.isOpened()) throw std::runtime_error("cannot write " + file.string());
  fs << "format" << kMlpFormat << "history" << history_ << "description" << description_;
  fs << "training_seeds"
     << "[:";
  for (std::uint64_t seed : training_seeds_) fs << std::to_string(seed);  // FileStorage has no u64
  fs << "]"
     << "network"
     << "{";
  net_->write(fs);
  fs << "}";
}

namespace {

/// Every value of every layer's matrix is finite (what OpenCV read is what was checked).
bool finite_weights(const cv::ml::ANN_MLP& net, int layers) {
  for (int k = 0; k < layers + 2; ++k) {
    const cv::Mat w = net.getWeights(k);
    if (w.empty() || !cv::checkRange(w)) return false;
  }
  return true;
}

}  // namespace

MlpModel MlpModel::from_storage(const cv::FileStorage& fs, const std::string& name) {
  detail::ModelFields fields = detail::check_model_file(fs.root(), name);
  MlpModel model;
  model.history_ = fields.history;
  model.description_ = std::move(fields.description);
  model.training_seeds_ = std::move(fields.training_seeds);
  cv::Ptr<cv::ml::ANN_MLP> net = cv::ml::ANN_MLP::create();
  net->read(fs["network"]);
  const cv::Mat sizes = net->getLayerSizes();
  if (!net->isTrained() || sizes.total() < 3 || sizes.at<int>(0) != 3 * (model.history_ + 1) ||
      !finite_weights(*net, static_cast<int>(sizes.total())))
    throw InputError(name + ": network: OpenCV did not read the network the file describes");
  model.net_ = net;
  return model;
}

MlpModel MlpModel::load(const std::filesystem::path& file) {
  if (!std::filesystem::is_regular_file(file))
    throw InputError(file.string() + ": MLP model not found (make one with dcabot train)");
  return from_text(detail::read_model_file(file), file.string());
}

MlpModel MlpModel::from_text(const std::string& yaml, const std::string& name) {
  detail::check_model_text(yaml, name);
  try {
    const cv::FileStorage fs(yaml, cv::FileStorage::READ | cv::FileStorage::MEMORY);
    if (!fs.isOpened()) throw InputError(name + ": cannot read the MLP model");
    return from_storage(fs, name);
  } catch (const cv::Exception& e) {
    throw InputError(name + ": cannot read the MLP model: " + e.msg);
  } catch (const InputError&) {
    throw;
  } catch (const std::exception& e) {
    throw InputError(name + ": cannot read the MLP model: " + e.what());
  }
}

double MlpModel::output(const std::vector<float>& row) const {
  const cv::Mat input(1, static_cast<int>(row.size()), CV_32F, const_cast<float*>(row.data()));
  cv::Mat out;
  net_->predict(input, out);
  return out.at<float>(0);
}

namespace {

class Mlp final : public Decider {
 public:
  explicit Mlp(const MlpModel& model) : model_(model), window_(model.history()) {}
  bool anomalous(const dca::Signals& s) override { return model_.output(window_.push(s)) > 0; }

 private:
  const MlpModel& model_;
  FeatureWindow window_;
};

}  // namespace

std::unique_ptr<Decider> make_mlp(const MlpModel& model) { return std::make_unique<Mlp>(model); }

}  // namespace dcabot::classify
