#include "dcabot/robot/schedule.hpp"

#include <cmath>

namespace dcabot::robot {
namespace {

constexpr double kEdgeM = 1e-9;  ///< a point this close to an edge is on it

bool on_segment(const config::ZonePoint& a, const config::ZonePoint& b, double x, double y) {
  const double dx = b.x_m - a.x_m, dy = b.y_m - a.y_m;
  const double length2 = dx * dx + dy * dy;
  const double t = length2 > 0 ? ((x - a.x_m) * dx + (y - a.y_m) * dy) / length2 : 0;
  if (t < 0 || t > 1) return false;
  return std::hypot(a.x_m + t * dx - x, a.y_m + t * dy - y) <= kEdgeM;
}

}  // namespace

bool in_zone(const std::vector<config::ZonePoint>& zone, double x_m, double y_m) {
  if (zone.empty()) return true;
  bool inside = false;
  for (std::size_t i = 0, j = zone.size() - 1; i < zone.size(); j = i++) {
    const config::ZonePoint &a = zone[i], &b = zone[j];
    if (on_segment(a, b, x_m, y_m)) return true;
    // Even-odd rule: edges crossing the horizontal ray to the right of the point.
    if ((a.y_m > y_m) != (b.y_m > y_m) &&
        x_m < (b.x_m - a.x_m) * (y_m - a.y_m) / (b.y_m - a.y_m) + a.x_m)
      inside = !inside;
  }
  return inside;
}

bool in_window(const config::ScheduleRule& rule, double t_s) {
  const double t = rule.period_s > 0 ? std::fmod(t_s, rule.period_s) : t_s;
  return t >= rule.from_s && t < rule.to_s;
}

SignalScales schedule_scales(const std::vector<config::ScheduleRule>& schedule, double x_m,
                             double y_m, double t_s) {
  SignalScales s;
  for (const config::ScheduleRule& rule : schedule)
    if (in_window(rule, t_s) && in_zone(rule.zone, x_m, y_m)) {
      s.safe *= rule.safe;
      s.danger *= rule.danger;
      s.pamp *= rule.pamp;
    }
  return s;
}

}  // namespace dcabot::robot
