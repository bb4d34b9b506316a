#pragma once
// PAMP from the camera (the paper's 4.2): HSV conversion, back-projection of
// the hue-saturation histogram of one training image, threshold, a small
// morphological opening, and the area of the largest region.
//
// "Area" here is the pixel count of the largest 8-connected region of the
// thresholded mask (not cv::contourArea, which undercounts small blobs by
// about half a pixel per boundary pixel and is 0 for one-pixel-wide regions).
//
// The first three steps are one lookup per pixel in VisionModel's colour
// table; the opening and the labelling run only on the box around the pixels
// that matched, which holds every region (the rest of the mask is zero).
//
// OpenCV stays behind vision.cpp: cv::Mat is only named (vision_model.hpp),
// for the training image and mask(), which callers holding OpenCV use.
#include <memory>

#include "dcabot/config/spec.hpp"
#include "dcabot/robot/vision_model.hpp"
#include "dcabot/robot_io/device.hpp"

namespace dcabot::robot {

struct VisionResult {
  double area_px{0};  ///< pixels in the largest matching region (0 below min_region_px)
  double pamp{0};     ///< area_px * pamp_scale, clipped to 0..100
};

/// The per-run half: buffers reused from frame to frame (no per-frame
/// allocation once the first frame has set their size) and a shared model.
class Vision {
 public:
  explicit Vision(std::shared_ptr<const VisionModel> model);
  /// Builds a model of its own (see VisionModel for the image and the errors).
  Vision(const config::VisionSpec& spec, const cv::Mat& training_bgr);
  /// A model of its own from spec.training_image; InputError if unreadable.
  static Vision from_file(const config::VisionSpec& spec);
  /// from_file(config.robot.vision), its errors located at robot.vision.training_image.
  static Vision from_config(const config::Config& config);

  /// A copy shares the (immutable) model and gets buffers of its own, so a
  /// Vision held by a sweep's compiled model can seed every run's.
  Vision(const Vision& other);
  Vision& operator=(const Vision& other);
  Vision(Vision&&) noexcept;
  Vision& operator=(Vision&&) noexcept;
  ~Vision();

  /// The thresholded, cleaned mask (CV_8U, 255 = matches the training
  /// colour). It is this object's buffer: valid until the next call.
  const cv::Mat& mask(const CameraImage& image);

  VisionResult analyse(const CameraImage& image);

  /// Largest 8-connected region of a mask, in pixels.
  static double largest_region_px(const cv::Mat& mask);

  const config::VisionSpec& spec() const { return model_->spec(); }
  const VisionModel& model() const { return *model_; }

 private:
  struct Buffers;  ///< the mask, the opening's kernel, the labelling's buffers

  std::shared_ptr<const VisionModel> model_;
  std::unique_ptr<Buffers> buffers_;
};

/// PAMP from an area: area_px * scale, clipped to 0..100.
double pamp_from_area(double area_px, double pamp_scale);

}  // namespace dcabot::robot
