#include "dcabot/robot/vision.hpp"

#include <algorithm>
#include <cstring>
#include <utility>

#include <opencv2/imgproc.hpp>

#include "dcabot/common/error.hpp"
#include "dcabot/config/locations.hpp"
#include "regions.hpp"

namespace dcabot::robot {

struct Vision::Buffers {
  cv::Mat mask;  ///< CV_8U, the image's size
  cv::Mat kernel{cv::getStructuringElement(cv::MORPH_RECT, cv::Size(3, 3))};  ///< 3x3 rectangle
  detail::LargestRegion largest;
};

double pamp_from_area(double area_px, double pamp_scale) {
  return std::clamp(area_px * pamp_scale, 0.0, 100.0);
}

Vision::Vision(std::shared_ptr<const VisionModel> model)
    : model_(std::move(model)), buffers_(std::make_unique<Buffers>()) {}

Vision::Vision(Vision&&) noexcept = default;
Vision& Vision::operator=(Vision&&) noexcept = default;
Vision::~Vision() = default;

Vision::Vision(const Vision& other) : Vision(other.model_) {}
Vision& Vision::operator=(const Vision& other) {
  if (this != &other) *this = Vision(other.model_);
  return *this;
}

Vision::Vision(const config::VisionSpec& spec, const cv::Mat& training_bgr)
    : Vision(std::make_shared<const VisionModel>(spec, training_bgr)) {}

Vision Vision::from_file(const config::VisionSpec& spec) {
  return Vision(std::make_shared<const VisionModel>(VisionModel::from_file(spec)));
}

Vision Vision::from_config(const config::Config& config) {
  try {
    return from_file(config.robot.vision);
  } catch (const InputError& e) {
    throw config::located_error(config, "robot.vision.training_image", e.what());
  }
}

namespace {

struct Matched {
  int count{0};  ///< pixels set before the opening
  cv::Rect box;  ///< their bounding box (empty when count is 0)
};

/// The colour table's mask of `image` into `mask` and the box of its set pixels.
Matched threshold(const VisionModel& model, const CameraImage& image, cv::Mat& mask) {
  const int w = image.width_px, h = image.height_px;
  const auto expected = static_cast<std::size_t>(w) * static_cast<std::size_t>(h) * 3U;
  if (w <= 0 || h <= 0 || image.rgb.size() != expected) {
    mask.create(std::max(h, 1), std::max(w, 1), CV_8U);
    mask.setTo(0);
    return {};
  }
  mask.create(h, w, CV_8U);
  Matched out;
  int x0 = w, x1 = -1, y0 = h, y1 = -1;
  for (int y = 0; y < h; ++y) {
    const std::uint8_t* px = image.rgb.data() + static_cast<std::size_t>(y) * std::size_t(w) * 3;
    std::uint8_t* row = mask.ptr<std::uint8_t>(y);
    const int in_row = model.classify_row(px, row, w);
    if (in_row == 0) continue;
    out.count += in_row;
    y0 = std::min(y0, y);
    y1 = y;
    int first = 0, last = w - 1;  // in_row > 0: both stop on a set pixel
    while (row[first] == 0) ++first;
    while (row[last] == 0) --last;
    x0 = std::min(x0, first);
    x1 = std::max(x1, last);
  }
  if (out.count > 0) out.box = cv::Rect(x0, y0, x1 - x0 + 1, y1 - y0 + 1);
  return out;
}

// A 3x3 opening removes isolated pixels and one-pixel bridges, keeps blob
// areas. It never sets a pixel outside the box of the set ones, and inside the
// box grown by one pixel it sees exactly the neighbours the whole mask has, so
// opening that grown box alone gives the whole mask's opening.
cv::Rect open(cv::Mat& mask, const cv::Mat& kernel, const cv::Rect& box) {
  const cv::Rect grown = cv::Rect(box.x - 1, box.y - 1, box.width + 2, box.height + 2) &
                         cv::Rect(0, 0, mask.cols, mask.rows);
  cv::Mat view = mask(grown);
  cv::morphologyEx(view, view, cv::MORPH_OPEN, kernel);
  return grown;
}

}  // namespace

const cv::Mat& Vision::mask(const CameraImage& image) {
  Buffers& b = *buffers_;
  const Matched matched = threshold(*model_, image, b.mask);
  if (matched.count > 0) open(b.mask, b.kernel, matched.box);
  return b.mask;
}

double Vision::largest_region_px(const cv::Mat& mask) {
  detail::LargestRegion largest;
  return static_cast<double>(largest(mask, cv::Rect(0, 0, mask.cols, mask.rows)));
}

VisionResult Vision::analyse(const CameraImage& image) {
  const config::VisionSpec& spec = model_->spec();
  Buffers& b = *buffers_;
  const Matched matched = threshold(*model_, image, b.mask);
  double area = 0.0;
  // The opening only clears pixels, so no region is larger than the count.
  if (matched.count > 0 && !(matched.count < spec.min_region_px)) {
    area = static_cast<double>(b.largest(b.mask, open(b.mask, b.kernel, matched.box)));
  }
  if (area < spec.min_region_px) area = 0.0;
  return {area, pamp_from_area(area, spec.pamp_scale)};
}

}  // namespace dcabot::robot
