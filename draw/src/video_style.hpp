#pragma once
// The colours, scale and small helpers the panels of a video frame share.
#include <opencv2/imgproc.hpp>

#include <cmath>
#include <numbers>
#include <optional>
#include <string>

#include "dcabot/common/files.hpp"
#include "dcabot/config/spec.hpp"
#include "dcabot/robot/behaviours.hpp"

namespace dcabot::draw::video {

inline constexpr double kRadPerDegree = std::numbers::pi / 180.0;
inline constexpr int kViewMarginPx = 24;
inline constexpr double kPadM = 0.1;
inline constexpr int kShift = 4;  ///< sub-pixel bits of the drawing calls
inline const cv::Scalar kInkBgr{40, 40, 40}, kWhite{255, 255, 255}, kDeadReckoned{148, 50, 123},
    kEstimate{150, 130, 0}, kPamp{180, 60, 230}, kDanger{40, 40, 214}, kSafe{200, 120, 30},
    kRegion{0, 255, 255};

inline cv::Scalar to_bgr(const config::Rgb& c) { return {c.b * 255, c.g * 255, c.r * 255}; }
inline cv::Scalar to_bgr(long rgb) {
  return {double(rgb & 0xff), double((rgb >> 8) & 0xff), double((rgb >> 16) & 0xff)};
}

inline cv::Point fixed(const cv::Point2d& p) {
  return {int(std::lround(p.x * (1 << kShift))), int(std::lround(p.y * (1 << kShift)))};
}

inline void text(cv::Mat& img, const std::string& s, cv::Point at, double scale = 0.45,
                 const cv::Scalar& colour = kInkBgr) {
  cv::putText(img, s, at, cv::FONT_HERSHEY_SIMPLEX, scale, colour, 1, cv::LINE_AA);
}

inline cv::Scalar behaviour_colour(int id) {
  switch (static_cast<robot::BehaviourId>(id)) {
    case robot::BehaviourId::teleop:
      return {200, 200, 0};
    case robot::BehaviourId::recovery:
      return {120, 0, 120};
    case robot::BehaviourId::stop:
      return {40, 40, 214};
    case robot::BehaviourId::avoid:
      return {14, 127, 255};
    case robot::BehaviourId::wander:
      return {44, 160, 44};
    case robot::BehaviourId::bumpers:
      return {0, 0, 128};
    case robot::BehaviourId::route:
      return {180, 119, 31};
    case robot::BehaviourId::none:
      break;
  }
  return {190, 190, 190};
}

inline std::string behaviour_text(int id) {
  return std::string(robot::behaviour_name(static_cast<robot::BehaviourId>(id)));
}

inline std::string rate_label(const std::optional<double>& r) {
  return r ? format_fixed(*r, 3) : "-";
}

}  // namespace dcabot::draw::video
