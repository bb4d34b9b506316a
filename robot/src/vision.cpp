#include "dcabot/robot/vision.hpp"

#include <algorithm>
#include <cstring>
#include <utility>

#include <opencv2/imgproc.hpp>

#include "dcabot/common/error.hpp"
#include "dcabot/config/locations.hpp"
#include "regions.hpp"

namespace dcabot::robot {

double pamp_from_area(double area_px, double pamp_scale) {
  return std::clamp(area_px * pamp_scale, 0.0, 100.0);
}

Vision::Vision(std::shared_ptr<const VisionModel> model)
    : model_(std::move(model)),
      kernel_(cv::getStructuringElement(cv::MORPH_RECT, cv::Size(3, 3))),
      largest_(std::make_unique<detail::LargestRegion>()) {}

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

Vision::Matched Vision::threshold(const CameraImage& image) {
  const int w = image.width_px, h = image.height_px;
  const auto expected = static_cast<std::size_t>(w) * static_cast<std::size_t>(h) * 3U;
  if (w <= 0 || h <= 0 || image.rgb.size() != expected) {
    mask_.create(std::max(h, 1), std::max(w, 1), CV_8U);
    mask_.setTo(0);
    return {};
  }
  mask_.create(h, w, CV_8U);
  const VisionModel& model = *model_;
  Matched out;
  int x0 = w, x1 = -1, y0 = h, y1 = -1;
  for (int y = 0; y < h; ++y) {
    const std::uint8_t* px = image.rgb.data() + static_cast<std::size_t>(y) * std::size_t(w) * 3;
    std::uint8_t* row = mask_.ptr<std::uint8_t>(y);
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
cv::Rect Vision::open(const cv::Rect& box) {
  const cv::Rect grown = cv::Rect(box.x - 1, box.y - 1, box.width + 2, box.height + 2) &
                         cv::Rect(0, 0, mask_.cols, mask_.rows);
  cv::Mat view = mask_(grown);
  cv::morphologyEx(view, view, cv::MORPH_OPEN, kernel_);
  return grown;
}

const cv::Mat& Vision::mask(const CameraImage& image) {
  const Matched matched = threshold(image);
  if (matched.count > 0) open(matched.box);
  return mask_;
}

double Vision::largest_region_px(const cv::Mat& mask) {
  detail::LargestRegion largest;
  return static_cast<double>(largest(mask, cv::Rect(0, 0, mask.cols, mask.rows)));
}

VisionResult Vision::analyse(const CameraImage& image) {
  const config::VisionSpec& spec = model_->spec();
  const Matched matched = threshold(image);
  double area = 0.0;
  // The opening only clears pixels, so no region is larger than the count.
  if (matched.count > 0 && !(matched.count < spec.min_region_px)) {
    area = static_cast<double>((*largest_)(mask_, open(matched.box)));
  }
  if (area < spec.min_region_px) area = 0.0;
  return {area, pamp_from_area(area, spec.pamp_scale)};
}

}  // namespace dcabot::robot
