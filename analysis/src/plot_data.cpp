#include "plot_data.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "dcabot/analysis/plot.hpp"
#include "dcabot/common/files.hpp"
#include "dcabot/common/units.hpp"

namespace dcabot::analysis::plotdata {
namespace {

std::string point(double x, double y, const std::string& extra) {
  return format_fixed(x, 4) + ',' + format_fixed(y, 4) + extra + '\n';
}

std::string rgb_column(const config::Rgb& c) {
  auto channel = [](double v) {
    return static_cast<long>(std::lround(std::clamp(v, 0.0, 1.0) * 255));
  };
  return ',' + std::to_string(channel(c.r) * 65536 + channel(c.g) * 256 + channel(c.b));
}

// Closed rectangle outline about (cx, cy) with half extents and yaw.
std::string rect_block(double cx, double cy, double hx, double hy, double c, double s,
                       const std::string& extra) {
  const double corners[5][2] = {{-hx, -hy}, {hx, -hy}, {hx, hy}, {-hx, hy}, {-hx, -hy}};
  std::string out;
  for (const auto& k : corners)
    out += point(cx + c * k[0] - s * k[1], cy + s * k[0] + c * k[1], extra);
  return out + '\n';
}

}  // namespace

std::string sector_block(double cx_m, double cy_m, double radius_m, double from_deg, double to_deg,
                         const std::string& extra) {
  constexpr int kArcPoints = 6;
  std::string out = point(cx_m, cy_m, extra);
  for (int i = 0; i <= kArcPoints; ++i) {
    const double a = (from_deg + (to_deg - from_deg) * i / kArcPoints) * kRadPerDeg;
    out += point(cx_m + radius_m * std::cos(a), cy_m + radius_m * std::sin(a), extra);
  }
  return out + point(cx_m, cy_m, extra) + '\n';
}

double square_centre_m(int index, const config::AntigenSpec& antigen) {
  return (index + 0.5) * antigen.square_mm / 1000.0;
}

std::string obstacles_dat(const config::ScenarioSpec& scenario) {
  std::string out = "# x_m,y_m,rgb: closed polygons of walls, boxes and cylinders\n";
  for (const auto& w : scenario.walls) {
    const double dx = w.x1_m - w.x0_m, dy = w.y1_m - w.y0_m;
    const double length = std::max(1e-12, std::hypot(dx, dy));
    out += rect_block(0.5 * (w.x0_m + w.x1_m), 0.5 * (w.y0_m + w.y1_m), 0.5 * length,
                      0.5 * w.thickness_m, dx / length, dy / length, rgb_column(w.colour));
  }
  for (const auto& b : scenario.boxes) {
    if (!b.present) continue;
    out += rect_block(b.x_m, b.y_m, 0.5 * b.size_x_m, 0.5 * b.size_y_m,
                      std::cos(b.yaw_deg * kRadPerDeg), std::sin(b.yaw_deg * kRadPerDeg),
                      rgb_column(b.colour));
  }
  for (const auto& c : scenario.cylinders) {
    if (!c.present) continue;
    constexpr int kSides = 36;
    for (int i = 0; i <= kSides; ++i) {
      const double a = 2.0 * std::numbers::pi * i / kSides;
      out += point(c.x_m + c.radius_m * std::cos(a), c.y_m + c.radius_m * std::sin(a),
                   rgb_column(c.colour));
    }
    out += '\n';
  }
  return out;
}

std::string arena_commands(const config::ScenarioSpec& scenario,
                           const config::AntigenSpec& antigen) {
  const double margin_m = 0.15;
  std::string out = "set size ratio -1\nset style textbox opaque noborder\n";
  out += "set xrange [" + format_fixed(scenario.min_x_m - margin_m, 3) + ":" +
         format_fixed(scenario.max_x_m + margin_m, 3) + "]\n";
  out += "set yrange [" + format_fixed(scenario.min_y_m - margin_m, 3) + ":" +
         format_fixed(scenario.max_y_m + margin_m, 3) + "]\n";
  const std::string tic = format_fixed(antigen.square_mm / 1000.0, 3);
  out += "set xtics " + tic + " out nomirror\nset ytics " + tic + " out nomirror\n";
  out += "set grid front lc rgb '#bbbbbb' lw 0.5 dt 3\n";
  out += "set xlabel " + gnuplot_label("x (m)") + "\nset ylabel " + gnuplot_label("y (m)") + "\n";
  auto label = [&](const std::string& name, bool anomalous, double x, double y, double r) {
    if (name.empty()) return;
    const std::string text = anomalous ? name + " (anomalous)" : name;
    out += "set label " + gnuplot_label(text) + " at " + format_fixed(x + r + 0.03, 3) + "," +
           format_fixed(y + r + 0.03, 3) + " front boxed font ',11' textcolor rgb '#000000'\n";
  };
  for (const auto& c : scenario.cylinders)
    if (c.present) label(c.name, c.anomalous, c.x_m, c.y_m, c.radius_m);
  for (const auto& b : scenario.boxes) {
    if (!b.present) continue;
    label(b.name, b.anomalous, b.x_m, b.y_m, 0.5 * std::max(b.size_x_m, b.size_y_m));
  }
  return out;
}

}  // namespace dcabot::analysis::plotdata
