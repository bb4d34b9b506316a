// The three panels of a video frame: top view, camera, strip chart.
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>
#include <string>

#include "dcabot/analysis/outcome_colours.hpp"
#include "dcabot/draw/video_frame.hpp"
#include "video_style.hpp"

namespace dcabot::draw {
using namespace video;
namespace {

void body_outline(cv::Mat& img, const VideoCanvas& c, const config::BodySpec& body,
                  const config::Pose2& p, const cv::Scalar& colour, int thickness) {
  const double h = p.heading_deg * kRadPerDegree, off = body.front_m - body.length_m / 2;
  const double cx = p.x_m + off * std::cos(h), cy = p.y_m + off * std::sin(h);
  std::vector<cv::Point> pts;
  for (auto [a, b] : {std::pair{-1, -1}, {1, -1}, {1, 1}, {-1, 1}}) {
    const double lx = a * body.length_m / 2, ly = b * body.width_m / 2;
    pts.push_back(fixed(c.top_view_px(cx + lx * std::cos(h) - ly * std::sin(h),
                                      cy + lx * std::sin(h) + ly * std::cos(h))));
  }
  cv::polylines(img, pts, true, colour, thickness, cv::LINE_AA, kShift);
  const double tip = body.front_m + 0.1;
  cv::arrowedLine(img, fixed(c.top_view_px(p.x_m, p.y_m)),
                  fixed(c.top_view_px(p.x_m + tip * std::cos(h), p.y_m + tip * std::sin(h))),
                  colour, thickness, cv::LINE_AA, kShift, 0.25);
}

void trail(cv::Mat& img, const VideoCanvas& c, const std::deque<ChartSample>* samples,
           cv::Point2d ChartSample::*position, const cv::Scalar& colour) {
  if (samples == nullptr || samples->size() < 2) return;
  std::vector<cv::Point> px;
  px.reserve(samples->size());
  for (const auto& sample : *samples) {
    const cv::Point2d& p = sample.*position;
    px.push_back(fixed(c.top_view_px(p.x, p.y)));
  }
  cv::polylines(img, px, false, colour, 1, cv::LINE_AA, kShift);
}

void obstacles(cv::Mat& img, const VideoCanvas& c, const config::ScenarioSpec& s) {
  for (const auto& w : s.walls) {
    const double dx = w.x1_m - w.x0_m, dy = w.y1_m - w.y0_m, len = std::hypot(dx, dy);
    const double nx = -dy / len * w.thickness_m / 2, ny = dx / len * w.thickness_m / 2;
    const std::vector<cv::Point> pts{fixed(c.top_view_px(w.x0_m + nx, w.y0_m + ny)),
                                     fixed(c.top_view_px(w.x1_m + nx, w.y1_m + ny)),
                                     fixed(c.top_view_px(w.x1_m - nx, w.y1_m - ny)),
                                     fixed(c.top_view_px(w.x0_m - nx, w.y0_m - ny))};
    cv::fillConvexPoly(img, pts, to_bgr(w.colour) * 0.7, cv::LINE_AA, kShift);
  }
  for (const auto& b : s.boxes) {
    if (!b.present) continue;  // an object that enters later (scenario events)
    const double h = b.yaw_deg * kRadPerDegree;
    std::vector<cv::Point> pts;
    for (auto [u, v] : {std::pair{-1, -1}, {1, -1}, {1, 1}, {-1, 1}}) {
      const double lx = u * b.size_x_m / 2, ly = v * b.size_y_m / 2;
      pts.push_back(fixed(c.top_view_px(b.x_m + lx * std::cos(h) - ly * std::sin(h),
                                        b.y_m + lx * std::sin(h) + ly * std::cos(h))));
    }
    cv::fillConvexPoly(img, pts, to_bgr(b.colour), cv::LINE_AA, kShift);
  }
  const double px_per_m = c.top_view_px(1, 0).x - c.top_view_px(0, 0).x;
  for (const auto& cyl : s.cylinders) {
    if (!cyl.present) continue;
    const int r = int(std::lround(cyl.radius_m * px_per_m * (1 << kShift)));
    cv::circle(img, fixed(c.top_view_px(cyl.x_m, cyl.y_m)), r, to_bgr(cyl.colour), cv::FILLED,
               cv::LINE_AA, kShift);
    cv::circle(img, fixed(c.top_view_px(cyl.x_m, cyl.y_m)), r, kInkBgr, 1, cv::LINE_AA, kShift);
  }
}

void swatch(cv::Mat& img, cv::Point at, const cv::Scalar& colour, const std::string& name) {
  cv::rectangle(img, {at.x, at.y - 9}, {at.x + 14, at.y + 1}, colour, cv::FILLED);
  text(img, name, {at.x + 18, at.y}, 0.4);
}

void top_legend(cv::Mat& img, const FrameLayout& l, const FrameState& s) {
  text(img, "t = " + format_fixed(s.t_s, 1) + " s", {l.top_view.x + kViewMarginPx, 17}, 0.5);
  int x = l.top_view.x + kViewMarginPx;
  const int y = l.top_view.br().y - 6;
  for (auto [colour, name] : {std::pair{analysis::kTpColour, "TP"},
                              {analysis::kFpColour, "FP"},
                              {analysis::kTnColour, "TN"},
                              {analysis::kFnColour, "FN"},
                              {analysis::kUnseenColour, "not presented"}}) {
    swatch(img, {x, y}, to_bgr(colour), name);
    x += colour == analysis::kUnseenColour ? 130 : 50;
  }
  // The poses on the top line, beside the time.
  x = l.top_view.x + kViewMarginPx + 140;
  swatch(img, {x, 17}, kInkBgr, s.ground_truth ? "true" : "reported");
  swatch(img, {x + 60, 17}, kDeadReckoned, "dead reckoning");
  if (s.estimate) swatch(img, {x + 190, 17}, kEstimate, "estimate");
}

/// A series of 0..`top` values against time in `r` (time window [t0, t1]).
template <class Value>
void series(cv::Mat& img, const cv::Rect& r, const std::deque<ChartSample>& d, double t0, double t1,
            double top, const cv::Scalar& colour, Value value) {
  std::vector<cv::Point> run;
  const auto flush = [&] {
    if (run.size() > 1) cv::polylines(img, run, false, colour, 1, cv::LINE_AA, kShift);
    run.clear();
  };
  for (const auto& sample : d) {
    const std::optional<double> v = value(sample);
    if (!v) {
      flush();
      continue;
    }
    const double x = r.x + (sample.t_s - t0) / (t1 - t0) * r.width;
    const double y = r.y + r.height * (1.0 - std::clamp(*v / top, 0.0, 1.0));
    run.push_back(fixed({x, y}));
  }
  flush();
}

void frame_box(cv::Mat& img, const cv::Rect& r, const std::string& top, const std::string& bottom) {
  cv::rectangle(img, r, {200, 200, 200}, 1);
  text(img, top, {r.x - 40, r.y + 10}, 0.38);
  text(img, bottom, {r.x - 40, r.br().y}, 0.38);
}

}  // namespace

void VideoCanvas::draw_top_view(const FrameState& s) {
  background_.copyTo(frame_(layout_.top_view));
  if (s.mcav != nullptr) {
    const double threshold = config_->analysis.mcav_threshold;
    for (std::size_t i = 0; i < sectors_.size(); ++i) {
      const analysis::TheoreticalEntry* epoch =
          s.theory ? s.theory->find(theory_->entries[i].antigen) : nullptr;
      const long rgb =
          analysis::outcome_colour(*s.mcav, epoch ? *epoch : theory_->entries[i], threshold);
      // Without anti-aliasing: a sector's inside has exactly its class's colour.
      cv::fillConvexPoly(frame_, sectors_[i], to_bgr(rgb), cv::LINE_8, kShift);
    }
  }
  obstacles(frame_, *this, s.scenario ? *s.scenario : config_->scenario);
  trail(frame_, *this, s.chart, &ChartSample::dead_reckoned_m, kDeadReckoned);
  if (s.ground_truth) trail(frame_, *this, s.chart, &ChartSample::true_m, kInkBgr);
  const auto& body = config_->robot.body;
  body_outline(frame_, *this, body, s.dead_reckoned, kDeadReckoned, 1);
  if (s.estimate) body_outline(frame_, *this, body, *s.estimate, kEstimate, 1);
  if (s.ground_truth) body_outline(frame_, *this, body, s.true_pose, kInkBgr, 2);
  top_legend(frame_, layout_, s);
}

void VideoCanvas::draw_camera(const FrameState& s) {
  const cv::Rect& r = layout_.camera;
  text(frame_, "camera", {r.x, r.y - 8}, 0.5);
  if (s.camera == nullptr || s.camera->rgb.empty()) {
    cv::rectangle(frame_, r, {120, 120, 120}, cv::FILLED);
    text(frame_, "no camera image in this run", {r.x + 20, r.y + r.height / 2}, 0.55, kWhite);
    return;
  }
  const cv::Mat rgb(s.camera->height_px, s.camera->width_px, CV_8UC3,
                    const_cast<std::uint8_t*>(s.camera->rgb.data()));
  cv::Mat bgr_image;
  cv::cvtColor(rgb, bgr_image, cv::COLOR_RGB2BGR);
  cv::resize(bgr_image, frame_(r), r.size(), 0, 0, cv::INTER_NEAREST);
  if (s.region != nullptr && !s.region->empty()) {
    std::vector<std::vector<cv::Point>> contours;
    cv::findContours(*s.region, contours, cv::RETR_EXTERNAL, cv::CHAIN_APPROX_NONE);
    const double sx = double(r.width) / s.camera->width_px,
                 sy = double(r.height) / s.camera->height_px;
    for (auto& contour : contours)
      for (auto& p : contour) p = fixed({r.x + (p.x + 0.5) * sx, r.y + (p.y + 0.5) * sy});
    cv::polylines(frame_, contours, true, kRegion, 2, cv::LINE_AA, kShift);
  }
  std::string line = "largest pink region " + format_fixed(s.area_px, 0) + " px";
  cv::Scalar colour = kInkBgr;
  if (s.recorded_area_px) {
    const bool same = *s.recorded_area_px == s.area_px;
    line += same ? " = recorded" : " != recorded " + format_fixed(*s.recorded_area_px, 0);
    if (!same) colour = {0, 0, 200};
  }
  text(frame_, line, {r.x, r.br().y + 18}, 0.45, colour);
}

void VideoCanvas::draw_chart(const FrameState& s) {
  const cv::Rect& r = layout_.chart;
  if (s.chart == nullptr || r.height < 60) return;
  const int band_h = 14, gap = 8;
  const int signals_h = (r.height - band_h - 2 * gap) * 3 / 5;
  const cv::Rect sig{r.x, r.y, r.width, signals_h};
  const cv::Rect band{r.x, sig.br().y + gap, r.width, band_h};
  const cv::Rect rates{r.x, band.br().y + gap, r.width, r.br().y - band.br().y - gap};
  const double t1 = std::max(s.t_s, s.chart_window_s), t0 = t1 - s.chart_window_s;
  frame_box(frame_, sig, "100", "0");
  frame_box(frame_, rates, "1", "0");
  text(frame_, "beh.", {band.x - 40, band.br().y - 2}, 0.38);
  const auto& d = *s.chart;
  series(frame_, sig, d, t0, t1, 100, kPamp,
         [](const ChartSample& c) { return std::optional(c.pamp); });
  series(frame_, sig, d, t0, t1, 100, kDanger,
         [](const ChartSample& c) { return std::optional(c.danger); });
  series(frame_, sig, d, t0, t1, 100, kSafe,
         [](const ChartSample& c) { return std::optional(c.safe); });
  for (std::size_t i = 0; i < d.size(); ++i) {
    const double a = d[i].t_s, b = i + 1 < d.size() ? d[i + 1].t_s : s.t_s;
    const int xa = r.x + int((a - t0) / (t1 - t0) * r.width);
    const int xb = std::max(xa + 1, r.x + int((b - t0) / (t1 - t0) * r.width));
    cv::rectangle(frame_, {xa, band.y}, {std::min(xb, band.br().x), band.br().y},
                  behaviour_colour(d[i].behaviour), cv::FILLED);
  }
  series(frame_, rates, d, t0, t1, 1, to_bgr(analysis::kFpColour),
         [](const ChartSample& c) { return c.fp_rate; });
  series(frame_, rates, d, t0, t1, 1, to_bgr(analysis::kFnColour),
         [](const ChartSample& c) { return c.fn_rate; });
  const ChartSample now = d.empty() ? ChartSample{} : d.back();
  const int y = r.y - 10;
  text(frame_, "PAMP " + format_fixed(now.pamp, 1), {r.x, y}, 0.42, kPamp);
  text(frame_, "danger " + format_fixed(now.danger, 1), {r.x + 100, y}, 0.42, kDanger);
  text(frame_, "safe " + format_fixed(now.safe, 1), {r.x + 215, y}, 0.42, kSafe);
  text(frame_, behaviour_text(now.behaviour), {r.x + 315, y}, 0.42,
       behaviour_colour(now.behaviour));
  text(frame_, "FP rate " + rate_label(now.fp_rate), {rates.x + 6, rates.y + 14}, 0.42,
       to_bgr(analysis::kFpColour));
  text(frame_, "FN rate " + rate_label(now.fn_rate), {rates.x + 120, rates.y + 14}, 0.42,
       to_bgr(analysis::kFnColour));
  text(frame_, format_fixed(t0, 0) + " s", {r.x - 10, r.br().y + 16}, 0.38);
  text(frame_, format_fixed(t1, 0) + " s", {r.br().x - 40, r.br().y + 16}, 0.38);
}

}  // namespace dcabot::draw
