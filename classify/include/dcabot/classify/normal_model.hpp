#pragma once
// A model of normal (robot.pamp.source normal_model): from a pose in the pen
// to what the sensors read there in the unchanged scenario. A k-nearest-
// neighbour regression (OpenCV's cv::ml::KNearest finds the neighbours): the
// prediction at a pose is the mean reading of the k training samples nearest
// to it in (x, y, w cos heading, w sin heading), w = heading_weight_m. The
// readings (normal_reading in robot/normal.hpp) are each 0..1: laser ranges
// at `beams` angles across the camera's field, then the pink area. Saved with
// OpenCV's FileStorage; read back only after the text passed the YAML check
// that the MLP's file passes (OpenCV 4.6's reader loops on some input).
#include <cstdint>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

namespace dcabot::classify {

/// The `format:` of a model file.
inline constexpr const char* kNormalFormat = "dcabot-normal-1";
/// What a model file may hold.
inline constexpr int kMaxNormalBeams = 64;
inline constexpr int kMaxNeighbours = 100;
inline constexpr std::size_t kMaxNormalSamples = 1000000;

/// How a reading is made from the sensors (the same at training and at run time).
struct NormalFeatures {
  int beams{5};               ///< laser beams sampled evenly over -fov_half_deg..+fov_half_deg
  double fov_half_deg{24.0};  ///< the camera's half field (sensors.camera.hfov_deg / 2)
  double range_max_m{8.0};    ///< a range is min(range, range_max_m) / range_max_m
  double area_full_px{5000};  ///< the pink reading is min(area_px / area_full_px, 1)
  int outputs() const { return beams + 1; }
};

/// One training sample: the pose the robot believed, and what it read there.
struct NormalSample {
  double x_m{0};
  double y_m{0};
  double heading_deg{0};
  std::vector<double> reading;  ///< features.outputs() values, each 0..1
};

struct NormalSet {
  NormalFeatures features{};
  std::vector<NormalSample> samples;
  std::vector<std::uint64_t> run_seeds;  ///< world seeds of the runs the samples came from
  std::string description;               ///< how it was made (for the model file)
};

struct NormalTrainParams {
  int neighbours{5};             ///< k
  double heading_weight_m{0.3};  ///< a radian of heading counts as this many metres
};

class NormalModel {
 public:
  /// std::invalid_argument for fewer samples than neighbours, or a reading of the wrong size.
  static NormalModel train(const NormalSet& set, const NormalTrainParams& params);
  /// InputError naming the file and the field when it is missing or not a
  /// whole dcabot model of normal (format, features, neighbours, weight,
  /// training_seeds, and inputs and readings of matching sizes, all finite,
  /// the readings within 0..1).
  static NormalModel load(const std::filesystem::path& file);
  /// The same from the file's text (`name` stands for the file in errors).
  static NormalModel from_text(const std::string& yaml, const std::string& name);
  void save(const std::filesystem::path& file) const;

  /// The mean reading of the k samples nearest to the pose.
  std::vector<double> predict(double x_m, double y_m, double heading_deg) const;
  const NormalFeatures& features() const { return features_; }
  const NormalTrainParams& params() const { return params_; }
  std::size_t samples() const;
  const std::vector<std::uint64_t>& training_seeds() const { return training_seeds_; }
  const std::string& description() const { return description_; }

  struct Impl;  ///< the samples and OpenCV's search (normal_model.cpp)

 private:
  NormalModel() = default;
  std::shared_ptr<const Impl> impl_;
  NormalFeatures features_{};
  NormalTrainParams params_{};
  std::vector<std::uint64_t> training_seeds_;
  std::string description_;
};

/// The root mean square of observed - predicted (equal sizes, else std::invalid_argument).
double normal_error(const std::vector<double>& observed, const std::vector<double>& predicted);

}  // namespace dcabot::classify
