// The model of normal: samples of (pose, reading), OpenCV's KNearest for the
// neighbours, and the model file checked field by field before use.
#include "dcabot/classify/normal_model.hpp"

#include <opencv2/core.hpp>
#include <opencv2/ml.hpp>

#include <cmath>
#include <stdexcept>

#include "dcabot/common/error.hpp"
#include "dcabot/common/files.hpp"
#include "dcabot/common/units.hpp"
#include "mlp_file.hpp"
#include "mlp_text.hpp"

namespace dcabot::classify {

struct NormalModel::Impl {
  std::vector<float> poses;     ///< x_m, y_m, heading_deg per sample
  std::vector<float> readings;  ///< features.outputs() per sample
  int outputs{0};
  cv::Ptr<cv::ml::KNearest> search;  ///< over (x, y, w cos h, w sin h); responses: row numbers
};

namespace {

constexpr const char* kWhat = "model of normal";

cv::Mat search_row(double x_m, double y_m, double heading_deg, double weight_m) {
  const double h = deg_to_rad(heading_deg);
  return (cv::Mat_<float>(1, 4) << static_cast<float>(x_m), static_cast<float>(y_m),
          static_cast<float>(weight_m * std::cos(h)), static_cast<float>(weight_m * std::sin(h)));
}

/// The search over the samples' poses; each response is its sample's row number.
cv::Ptr<cv::ml::KNearest> make_search(const std::vector<float>& poses, double weight_m, int k) {
  const int n = static_cast<int>(poses.size() / 3);
  cv::Mat rows(n, 4, CV_32F), index(n, 1, CV_32F);
  for (int i = 0; i < n; ++i) {
    const auto at = static_cast<std::size_t>(3 * i);
    search_row(poses[at], poses[at + 1], poses[at + 2], weight_m).copyTo(rows.row(i));
    index.at<float>(i) = static_cast<float>(i);  // exact: n is far below 2^24
  }
  cv::Ptr<cv::ml::KNearest> search = cv::ml::KNearest::create();
  search->setDefaultK(k);
  search->setIsClassifier(false);
  search->train(rows, cv::ml::ROW_SAMPLE, index);
  return search;
}

using detail::fail;  // the MLP's model file checks, shared
using detail::int_field;

double real_field(const cv::FileNode& node, const std::string& name, const std::string& field,
                  double lo, double hi) {
  if (node.empty()) fail(name, field, "missing");
  const double v = node.isReal() || node.isInt() ? static_cast<double>(node) : NAN;
  if (!(v >= lo && v <= hi))
    fail(name, field, "expected a number in " + format_double(lo) + ".." + format_double(hi));
  return v;
}

using detail::fail;  // the MLP's model file checks, shared
using detail::int_field;

/// A list of exactly `count` numbers, each within lo..hi, as floats.
std::vector<float> float_list(const cv::FileNode& node, const std::string& name,
                              const std::string& field, std::size_t count, double lo, double hi) {
  if (node.empty()) fail(name, field, "missing");
  if (!node.isSeq() || node.size() != count)
    fail(name, field, "expected a list of " + std::to_string(count) + " numbers");
  std::vector<float> out;
  out.reserve(count);
  std::size_t i = 0;
  for (auto it = node.begin(); it != node.end(); ++it, ++i) {
    const cv::FileNode v = *it;
    const double value = v.isReal() || v.isInt() ? static_cast<double>(v) : NAN;
    if (!(value >= lo && value <= hi))
      fail(name, field + "[" + std::to_string(i) + "]",
           "expected a number in " + format_double(lo) + ".." + format_double(hi));
    out.push_back(static_cast<float>(value));
  }
  return out;
}

NormalFeatures features_field(const cv::FileNode& node, const std::string& name) {
  if (!node.isMap()) fail(name, "features", "missing (how a reading is made from the sensors)");
  NormalFeatures f;
  f.beams = int_field(node["beams"], name, "features.beams", 1, kMaxNormalBeams);
  f.fov_half_deg = real_field(node["fov_half_deg"], name, "features.fov_half_deg", 0, 180);
  f.range_max_m = real_field(node["range_max_m"], name, "features.range_max_m", 0.01, 1000);
  f.area_full_px = real_field(node["area_full_px"], name, "features.area_full_px", 1, 1e8);
  return f;
}

}  // namespace

NormalModel NormalModel::train(const NormalSet& set, const NormalTrainParams& params) {
  const std::size_t n = set.samples.size();
  if (params.neighbours < 1 || n < static_cast<std::size_t>(params.neighbours))
    throw std::invalid_argument("NormalModel::train: fewer samples than neighbours");
  if (n > kMaxNormalSamples) throw std::invalid_argument("NormalModel::train: too many samples");
  auto impl = std::make_shared<Impl>();
  impl->outputs = set.features.outputs();
  for (const NormalSample& s : set.samples) {
    if (s.reading.size() != static_cast<std::size_t>(impl->outputs))
      throw std::invalid_argument("NormalModel::train: a reading of the wrong size");
    for (double v : {s.x_m, s.y_m, s.heading_deg}) impl->poses.push_back(static_cast<float>(v));
    for (double v : s.reading) impl->readings.push_back(static_cast<float>(v));
  }
  impl->search = make_search(impl->poses, params.heading_weight_m, params.neighbours);
  NormalModel model;
  model.impl_ = std::move(impl);
  model.features_ = set.features;
  model.params_ = params;
  model.training_seeds_ = set.run_seeds;
  model.description_ = set.description;
  return model;
}

void NormalModel::save(const std::filesystem::path& file) const {
  cv::FileStorage fs(file.string(), cv::FileStorage::WRITE);
  if (!fs.isOpened()) throw std::runtime_error("cannot write " + file.string());
  fs << "format" << kNormalFormat << "description" << description_;
  fs << "training_seeds"
     << "[:";
  for (std::uint64_t seed : training_seeds_) fs << std::to_string(seed);  // FileStorage has no u64
  fs << "]";
  fs << "features"
     << "{"
     << "beams" << features_.beams << "fov_half_deg" << features_.fov_half_deg << "range_max_m"
     << features_.range_max_m << "area_full_px" << features_.area_full_px << "}";
  fs << "neighbours" << params_.neighbours << "heading_weight_m" << params_.heading_weight_m;
  fs << "samples" << static_cast<int>(samples());
  fs << "poses"
     << "[:";
  for (float v : impl_->poses) fs << v;  // x_m, y_m, heading_deg of each sample
  fs << "]"
     << "readings"
     << "[:";
  for (float v : impl_->readings) fs << v;
  fs << "]";
}

NormalModel NormalModel::load(const std::filesystem::path& file) {
  if (!std::filesystem::is_regular_file(file))
    throw InputError(file.string() +
                     ": model of normal not found (make one with dcabot train "
                     "--normal)");
  return from_text(detail::read_model_file(file, kWhat), file.string());
}

NormalModel NormalModel::from_text(const std::string& yaml, const std::string& name) {
  detail::check_model_text(yaml, name, kWhat);  // before FileStorage: it loops on some input
  try {
    const cv::FileStorage fs(yaml, cv::FileStorage::READ | cv::FileStorage::MEMORY);
    if (!fs.isOpened()) throw InputError(name + ": cannot read the model of normal");
    const cv::FileNode root = fs.root();
    if (!root.isMap())
      fail(name, "", std::string("not a dcabot model of normal (format ") + kNormalFormat + ")");
    const cv::FileNode format = root["format"];
    if (!format.isString() || static_cast<std::string>(format) != kNormalFormat)
      fail(name, "format",
           std::string("not a dcabot model of normal (expected ") + kNormalFormat + ")");
    NormalModel model;
    const cv::FileNode description = root["description"];
    if (!description.empty() && !description.isString())
      fail(name, "description", "expected a text");
    model.description_ = static_cast<std::string>(description);
    model.training_seeds_ = detail::training_seeds_field(root["training_seeds"], name);
    model.features_ = features_field(root["features"], name);
    const int n =
        int_field(root["samples"], name, "samples", 1, static_cast<int>(kMaxNormalSamples));
    model.params_.neighbours =
        int_field(root["neighbours"], name, "neighbours", 1, std::min(kMaxNeighbours, n));
    model.params_.heading_weight_m =
        real_field(root["heading_weight_m"], name, "heading_weight_m", 0, 100);
    auto impl = std::make_shared<Impl>();
    impl->outputs = model.features_.outputs();
    const auto count = static_cast<std::size_t>(n);
    impl->poses = float_list(root["poses"], name, "poses", 3 * count, -1e4, 1e4);
    impl->readings = float_list(root["readings"], name, "readings",
                                count * static_cast<std::size_t>(impl->outputs), 0, 1);
    impl->search =
        make_search(impl->poses, model.params_.heading_weight_m, model.params_.neighbours);
    model.impl_ = std::move(impl);
    return model;
  } catch (const cv::Exception& e) {
    throw InputError(name + ": cannot read the model of normal: " + e.msg);
  } catch (const InputError&) {
    throw;
  } catch (const std::exception& e) {
    throw InputError(name + ": cannot read the model of normal: " + e.what());
  }
}

std::size_t NormalModel::samples() const { return impl_->poses.size() / 3; }

std::vector<double> NormalModel::predict(double x_m, double y_m, double heading_deg) const {
  const Impl& m = *impl_;
  const int k = params_.neighbours;
  cv::Mat result, neighbours;
  m.search->findNearest(search_row(x_m, y_m, heading_deg, params_.heading_weight_m), k, result,
                        neighbours);
  std::vector<double> mean(static_cast<std::size_t>(m.outputs), 0.0);
  for (int j = 0; j < k; ++j) {
    const auto row = static_cast<std::size_t>(neighbours.at<float>(0, j));
    for (std::size_t o = 0; o < mean.size(); ++o) mean[o] += m.readings[row * mean.size() + o];
  }
  for (double& v : mean) v /= k;
  return mean;
}

double normal_error(const std::vector<double>& observed, const std::vector<double>& predicted) {
  if (observed.size() != predicted.size() || observed.empty())
    throw std::invalid_argument("normal_error: readings of different sizes");
  double sum = 0;
  for (std::size_t i = 0; i < observed.size(); ++i) {
    const double d = observed[i] - predicted[i];
    sum += d * d;
  }
  return std::sqrt(sum / static_cast<double>(observed.size()));
}

}  // namespace dcabot::classify
