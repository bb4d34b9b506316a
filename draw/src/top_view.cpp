// The top-down map of `dcabot sense`, drawn with OpenCV (BGR, y up on paper).
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "dcabot/common/files.hpp"
#include "dcabot/draw/snapshot_png.hpp"
#include "dcabot/media/media.hpp"

namespace dcabot::draw {

using sim::Snapshot;
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;
constexpr int kLongSidePx = 800;
constexpr int kMarginPx = 60;
constexpr int kLegendPx = 250;  ///< strip on the right for the legend

/// Pen metres to canvas pixels (sub-pixel, cv::LINE_AA shift 4).
struct Frame {
  double min_x, max_y, px_per_m;
  cv::Point at(double x_m, double y_m) const {
    return {int(std::lround((kMarginPx + (x_m - min_x) * px_per_m) * 16)),
            int(std::lround((kMarginPx + (max_y - y_m) * px_per_m) * 16))};
  }
  cv::Point plain(double x_m, double y_m) const { return at(x_m, y_m) / 16; }
};

cv::Scalar bgr(const config::Rgb& c) { return {c.b * 255, c.g * 255, c.r * 255}; }
const cv::Scalar kInk{40, 40, 40}, kLaser{60, 60, 230}, kSonar{200, 120, 30};

void fill_rotated(cv::Mat& img, const Frame& f, double cx, double cy, double sx, double sy,
                  double yaw_rad, const cv::Scalar& fill) {
  std::vector<cv::Point> pts;
  for (auto [a, b] : {std::pair{-1, -1}, {1, -1}, {1, 1}, {-1, 1}}) {
    const double lx = a * sx / 2, ly = b * sy / 2;
    pts.push_back(f.at(cx + lx * std::cos(yaw_rad) - ly * std::sin(yaw_rad),
                       cy + lx * std::sin(yaw_rad) + ly * std::cos(yaw_rad)));
  }
  if (fill[0] >= 0) cv::fillConvexPoly(img, pts, fill, cv::LINE_AA, 4);
  cv::polylines(img, pts, true, kInk, 1, cv::LINE_AA, 4);
}

void label(cv::Mat& img, const std::string& text, cv::Point at, double scale = 0.45) {
  cv::putText(img, text, at, cv::FONT_HERSHEY_SIMPLEX, scale, kInk, 1, cv::LINE_AA);
}

void draw_obstacles(cv::Mat& img, const Frame& f, const config::ScenarioSpec& s) {
  for (const auto& w : s.walls) {
    const double dx = w.x1_m - w.x0_m, dy = w.y1_m - w.y0_m;
    fill_rotated(img, f, (w.x0_m + w.x1_m) / 2, (w.y0_m + w.y1_m) / 2, std::hypot(dx, dy),
                 w.thickness_m, std::atan2(dy, dx), bgr(w.colour) * 0.7);
  }
  for (const auto& b : s.boxes) {
    if (!b.present) continue;
    fill_rotated(img, f, b.x_m, b.y_m, b.size_x_m, b.size_y_m, b.yaw_deg * kDeg, bgr(b.colour));
    label(img, b.name + " h " + format_fixed(b.height_m, 2) + " m",
          f.plain(b.x_m + b.size_x_m / 2 + 0.03, b.y_m));
  }
  for (const auto& c : s.cylinders) {
    if (!c.present) continue;
    const int r = int(std::lround(c.radius_m * f.px_per_m * 16));
    cv::circle(img, f.at(c.x_m, c.y_m), r, bgr(c.colour), cv::FILLED, cv::LINE_AA, 4);
    cv::circle(img, f.at(c.x_m, c.y_m), r, kInk, 1, cv::LINE_AA, 4);
    label(img, c.name + " h " + format_fixed(c.height_m, 2) + " m" + (c.anomalous ? " (!)" : ""),
          f.plain(c.x_m + c.radius_m + 0.03, c.y_m - 0.03));
  }
}

void draw_sonar(cv::Mat& img, const Frame& f, const config::Config& cfg, const Snapshot& snap) {
  cv::Mat overlay = img.clone();
  std::vector<std::vector<cv::Point>> arcs;
  const double h = snap.pose.heading_deg * kDeg, half = cfg.sensors.sonar.cone_deg / 2;
  for (const auto& e : snap.sonar) {
    const auto& t = cfg.sensors.sonar.transducers.at(std::size_t(e.index));
    const double ox = snap.pose.x_m + t.x_m * std::cos(h) - t.y_m * std::sin(h);
    const double oy = snap.pose.y_m + t.x_m * std::sin(h) + t.y_m * std::cos(h);
    std::vector<cv::Point> wedge{f.at(ox, oy)};
    for (double a = -half; a <= half + 1e-9; a += half / 8) {
      const double dir = h + (t.heading_deg + a) * kDeg;
      wedge.push_back(f.at(ox + e.range_m * std::cos(dir), oy + e.range_m * std::sin(dir)));
    }
    cv::fillConvexPoly(overlay, wedge, kSonar, cv::LINE_AA, 4);
    arcs.emplace_back(wedge.begin() + 1, wedge.end());
  }
  cv::addWeighted(overlay, 0.22, img, 0.78, 0, img);
  cv::polylines(img, arcs, false, kSonar, 1, cv::LINE_AA, 4);  // the echo ranges
}

void draw_laser(cv::Mat& img, const Frame& f, const config::Config& cfg, const Snapshot& snap) {
  const double h = snap.pose.heading_deg * kDeg, mx = cfg.sensors.laser.mount_x_m;
  const double ox = snap.pose.x_m + mx * std::cos(h), oy = snap.pose.y_m + mx * std::sin(h);
  const auto& scan = snap.laser;
  for (std::size_t i = 0; i < scan.range_m.size(); ++i) {
    const double a = h + scan.angle_min_rad + double(i) * scan.angle_increment_rad;
    const cv::Point end =
        f.at(ox + scan.range_m[i] * std::cos(a), oy + scan.range_m[i] * std::sin(a));
    if (i % 2 == 0)
      cv::line(img, f.at(ox, oy), end, kLaser * 0.4 + cv::Scalar(150, 150, 150), 1, cv::LINE_AA, 4);
    if (scan.range_m[i] < scan.range_max_m)
      cv::circle(img, end, 2 * 16, kLaser, cv::FILLED, cv::LINE_AA, 4);
  }
}

void draw_robot(cv::Mat& img, const Frame& f, const config::BodySpec& body,
                const config::Pose2& p) {
  const double h = p.heading_deg * kDeg, off = body.front_m - body.length_m / 2;
  fill_rotated(img, f, p.x_m + off * std::cos(h), p.y_m + off * std::sin(h), body.length_m,
               body.width_m, h, {-1, -1, -1});
  const double tip = body.front_m + 0.12;
  cv::arrowedLine(img, f.at(p.x_m, p.y_m),
                  f.at(p.x_m + tip * std::cos(h), p.y_m + tip * std::sin(h)), kInk, 2, cv::LINE_AA,
                  4, 0.25);
  cv::circle(img, f.at(p.x_m, p.y_m), 3 * 16, kInk, cv::FILLED, cv::LINE_AA, 4);
}

void draw_legend(cv::Mat& img, const Frame& f, const config::Config& cfg, const Snapshot& snap) {
  const int x = img.cols - kLegendPx + 10;
  int y = kMarginPx;
  label(img, cfg.scenario.name, {x, y}, 0.55);
  label(img,
        "pose " + format_fixed(snap.pose.x_m, 2) + ", " + format_fixed(snap.pose.y_m, 2) + ", " +
            format_fixed(snap.pose.heading_deg, 1) + " deg",
        {x, y += 22});
  const cv::Scalar beam = kLaser * 0.4 + cv::Scalar(150, 150, 150);
  y += 24;
  cv::line(img, {x, y}, {x + 24, y}, beam, 1);
  cv::circle(img, {x + 24, y}, 2, kLaser, cv::FILLED);
  label(img, "laser beam, hit", {x + 32, y + 4});
  y += 24;
  cv::rectangle(img, {x, y - 6}, {x + 24, y + 6}, kSonar * 0.3 + cv::Scalar(178, 178, 178),
                cv::FILLED);
  label(img, "sonar cone to echo", {x + 32, y + 4});
  y += 24;
  cv::rectangle(img, {x, y - 6}, {x + 24, y + 6}, kInk, 1);
  label(img, "robot body, heading", {x + 32, y + 4});
  const char* notes[] = {"(!) anomalous object", "h: height above floor"};
  y += 8;
  for (const char* note : notes) label(img, note, {x, y += 20});
  label(img, "laser plane " + format_fixed(cfg.sensors.laser.height_m, 2) + " m", {x, y + 20});
  label(img, "sonar " + format_fixed(cfg.sensors.sonar.height_m, 2) + " m", {x, y + 40});
  // Scale bar: one metre.
  const cv::Point a{kMarginPx, img.rows - 25};
  const cv::Point b{kMarginPx + int(std::lround(f.px_per_m)), img.rows - 25};
  cv::line(img, a, b, kInk, 3);
  label(img, "1 m", {b.x + 8, b.y + 5});
  label(img, "x ->, y ^ (pen frame)", {b.x + 60, b.y + 5});
}

}  // namespace

std::vector<std::uint8_t> map_png(const config::Config& cfg, const Snapshot& snap) {
  const auto& s = cfg.scenario;
  const double pad_m = 0.1, span_x = s.max_x_m - s.min_x_m + 2 * pad_m,
               span_y = s.max_y_m - s.min_y_m + 2 * pad_m;
  const double px_per_m = (kLongSidePx - 2 * kMarginPx) / std::max(span_x, span_y);
  const Frame f{s.min_x_m - pad_m, s.max_y_m + pad_m, px_per_m};
  cv::Mat img(int(span_y * px_per_m) + 2 * kMarginPx,
              int(span_x * px_per_m) + 2 * kMarginPx + kLegendPx, CV_8UC3,
              cv::Scalar(255, 255, 255));
  cv::rectangle(img, f.at(s.min_x_m, s.max_y_m), f.at(s.max_x_m, s.min_y_m),
                bgr(s.floor_colour) * 0.35 + cv::Scalar(165, 165, 165), cv::FILLED, cv::LINE_AA, 4);
  draw_sonar(img, f, cfg, snap);
  draw_laser(img, f, cfg, snap);
  draw_obstacles(img, f, s);
  draw_robot(img, f, cfg.robot.body, snap.pose);
  draw_legend(img, f, cfg, snap);
  return media::encode_image(".png", img);
}

}  // namespace dcabot::draw
