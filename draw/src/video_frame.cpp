// The frames of `dcabot video`, drawn with OpenCV (BGR; the pen's y up).
#include "dcabot/draw/video_frame.hpp"

#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>

#include "dcabot/robot_io/antigen.hpp"
#include "video_style.hpp"

namespace dcabot::draw {
using namespace video;

FrameLayout frame_layout(int width_px, int height_px, int camera_width_px, int camera_height_px) {
  FrameLayout l;
  const int side = std::min(height_px, width_px * 9 / 16);
  l.top_view = {0, 0, side, side};
  const int right_x = side, right_w = width_px - side;
  const double scale =
      std::min(double(right_w - 20) / camera_width_px, 0.45 * height_px / camera_height_px);
  const int cw = int(camera_width_px * scale), ch = int(camera_height_px * scale);
  l.camera = {right_x + (right_w - cw) / 2, 26, cw, ch};
  const int chart_y = l.camera.y + ch + 48;
  l.chart = {right_x + 44, chart_y, right_w - 54, height_px - chart_y - 22};
  return l;
}

VideoCanvas::VideoCanvas(const config::Config& config, const analysis::TheoreticalModel& theory,
                         int width_px, int height_px)
    : config_(&config),
      theory_(&theory),
      layout_(frame_layout(width_px, height_px, config.sensors.camera.width_px,
                           config.sensors.camera.height_px)),
      frame_(height_px, width_px, CV_8UC3) {
  const auto& s = config.scenario;
  const double span_m = std::max(s.max_x_m - s.min_x_m, s.max_y_m - s.min_y_m) + 2 * kPadM;
  min_x_m_ = s.min_x_m - kPadM;
  max_y_m_ = s.max_y_m + kPadM;
  px_per_m_ = (layout_.top_view.width - 2 * kViewMarginPx) / span_m;
  background_ = cv::Mat(layout_.top_view.size(), CV_8UC3, kWhite);
  cv::rectangle(background_, fixed(top_view_px(s.min_x_m, s.max_y_m)),
                fixed(top_view_px(s.max_x_m, s.min_y_m)),
                to_bgr(s.floor_colour) * 0.35 + cv::Scalar(165, 165, 165), cv::FILLED, cv::LINE_8,
                kShift);
  const double square_m = config.robot.antigen.square_mm / 1000.0;
  for (double x = std::ceil(s.min_x_m / square_m) * square_m; x <= s.max_x_m + 1e-9; x += square_m)
    cv::line(background_, fixed(top_view_px(x, s.min_y_m)), fixed(top_view_px(x, s.max_y_m)),
             {205, 205, 205}, 1, cv::LINE_8, kShift);
  for (double y = std::ceil(s.min_y_m / square_m) * square_m; y <= s.max_y_m + 1e-9; y += square_m)
    cv::line(background_, fixed(top_view_px(s.min_x_m, y)), fixed(top_view_px(s.max_x_m, y)),
             {205, 205, 205}, 1, cv::LINE_8, kShift);
  // Each segment a pie sector of its square, as the sweep's maps draw it.
  const double segment_deg = 360.0 / robot::segment_count(config.robot.antigen);
  const double radius_m = 0.46 * square_m;
  for (const auto& e : theory.entries) {
    const double cx = (e.square_x + 0.5) * square_m, cy = (e.square_y + 0.5) * square_m;
    std::vector<cv::Point> poly{fixed(top_view_px(cx, cy))};
    for (int i = 0; i <= 6; ++i) {
      const double a = (e.segment + i / 6.0) * segment_deg * kRadPerDegree;
      poly.push_back(fixed(top_view_px(cx + radius_m * std::cos(a), cy + radius_m * std::sin(a))));
    }
    sectors_.push_back(std::move(poly));
  }
}

cv::Point2d VideoCanvas::top_view_px(double x_m, double y_m) const {
  return {layout_.top_view.x + kViewMarginPx + (x_m - min_x_m_) * px_per_m_,
          layout_.top_view.y + kViewMarginPx + (max_y_m_ - y_m) * px_per_m_};
}

const cv::Mat& VideoCanvas::draw(const FrameState& state) {
  frame_.setTo(kWhite);
  draw_top_view(state);
  draw_camera(state);
  draw_chart(state);
  return frame_;
}

}  // namespace dcabot::draw
