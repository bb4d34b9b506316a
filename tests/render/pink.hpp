#pragma once
// Test helpers: the pink pixels of a frame by OpenCV's HSV conversion, and the
// convex polygon geometry used for the analytic silhouette.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include "dcabot/render/renderer.hpp"

namespace dcabot::render::test {

/// Pink cylinder colour of the scenarios (RGB 255, 105, 181: OpenCV hue 165).
inline constexpr Colour kPink{1.0f, 0.41f, 0.71f};

/// OpenCV HSV of a frame (H 0..180, S and V 0..255).
inline cv::Mat to_hsv(const Image& image) {
  const cv::Mat rgb(image.height_px, image.width_px, CV_8UC3,
                    const_cast<std::uint8_t*>(image.rgb.data()));
  cv::Mat hsv;
  cv::cvtColor(rgb, hsv, cv::COLOR_RGB2HSV);
  return hsv;
}

inline bool is_pink(const cv::Vec3b& hsv) {
  return hsv[0] >= 150 && hsv[0] <= 178 && hsv[1] >= 80 && hsv[2] >= 50;
}

struct PixelXY {
  int col{0}, row{0};
};

inline std::vector<PixelXY> pink_pixels(const Image& image) {
  const cv::Mat hsv = to_hsv(image);
  std::vector<PixelXY> out;
  for (int row = 0; row < hsv.rows; ++row) {
    for (int col = 0; col < hsv.cols; ++col) {
      if (is_pink(hsv.at<cv::Vec3b>(row, col))) out.push_back({col, row});
    }
  }
  return out;
}

struct Point2 {
  double x{0}, y{0};
};

inline double cross(const Point2& o, const Point2& a, const Point2& b) {
  return (a.x - o.x) * (b.y - o.y) - (a.y - o.y) * (b.x - o.x);
}

/// Convex hull, counter-clockwise in (x, y) (monotone chain).
inline std::vector<Point2> convex_hull(std::vector<Point2> points) {
  std::sort(points.begin(), points.end(), [](const Point2& a, const Point2& b) {
    return a.x < b.x || (a.x == b.x && a.y < b.y);
  });
  std::vector<Point2> hull(2 * points.size());
  std::size_t k = 0;
  for (const Point2& p : points) {
    while (k >= 2 && cross(hull[k - 2], hull[k - 1], p) <= 0) --k;
    hull[k++] = p;
  }
  for (std::size_t i = points.size() - 1, lower = k + 1; i-- > 0;) {
    while (k >= lower && cross(hull[k - 2], hull[k - 1], points[i]) <= 0) --k;
    hull[k++] = points[i];
  }
  hull.resize(k - 1);
  return hull;
}

/// Shoelace area of a simple polygon.
inline double polygon_area(const std::vector<Point2>& polygon) {
  double twice = 0;
  for (std::size_t i = 0; i < polygon.size(); ++i) {
    const Point2& a = polygon[i];
    const Point2& b = polygon[(i + 1) % polygon.size()];
    twice += a.x * b.y - b.x * a.y;
  }
  return 0.5 * std::abs(twice);
}

/// Signed distance of p inside a counter-clockwise convex polygon (negative outside).
inline double inside_distance(const std::vector<Point2>& hull, const Point2& p) {
  double worst = 1e300;
  for (std::size_t i = 0; i < hull.size(); ++i) {
    const Point2& a = hull[i];
    const Point2& b = hull[(i + 1) % hull.size()];
    const double length = std::hypot(b.x - a.x, b.y - a.y);
    worst = std::min(worst, cross(a, b, p) / length);
  }
  return worst;
}

}  // namespace dcabot::render::test
