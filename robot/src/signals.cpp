#include "dcabot/robot/signals.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

namespace dcabot::robot {
namespace {

constexpr double kDegPerRad = 180.0 / std::numbers::pi;
// Beam angles are sums of floating increments; allow a hair past the edge.
constexpr double kFieldEdgeTolDeg = 1e-6;

bool valid_range(double range_m) { return std::isfinite(range_m) && range_m >= 0.0; }

}  // namespace

double lut_strength(const std::vector<config::LutPoint>& lut, double distance_mm) {
  if (lut.empty()) throw std::invalid_argument("lut_strength: empty table");
  if (distance_mm <= lut.front().distance_mm) return lut.front().strength;
  for (std::size_t i = 1; i < lut.size(); ++i) {
    const config::LutPoint& a = lut[i - 1];
    const config::LutPoint& b = lut[i];
    if (distance_mm <= b.distance_mm) {
      const double span = b.distance_mm - a.distance_mm;
      if (span <= 0.0) return b.strength;
      return a.strength + (b.strength - a.strength) * (distance_mm - a.distance_mm) / span;
    }
  }
  return lut.back().strength;
}

std::optional<double> closest_in_field_m(const LaserScan& scan, double fov_half_deg) {
  std::optional<double> closest;
  for (std::size_t i = 0; i < scan.range_m.size(); ++i) {
    const double angle_deg =
        (scan.angle_min_rad + static_cast<double>(i) * scan.angle_increment_rad) * kDegPerRad;
    if (std::abs(angle_deg) > fov_half_deg + kFieldEdgeTolDeg) continue;
    const double range = scan.range_m[i];
    if (!valid_range(range)) continue;
    if (!closest || range < *closest) closest = range;
  }
  return closest;
}

SignalProcessor::SignalProcessor(const config::SignalSpec& spec, int transducers)
    : spec_(spec), sonar_m_(static_cast<std::size_t>(std::max(transducers, 0))) {
  if (spec_.lut.empty()) throw std::invalid_argument("SignalProcessor: empty LUT");
}

void SignalProcessor::update(const SensorFrame& frame) {
  if (frame.laser) laser_ = *frame.laser;
  for (const SonarEcho& echo : frame.sonar) {
    if (echo.index < 0 || static_cast<std::size_t>(echo.index) >= sonar_m_.size()) continue;
    if (!valid_range(echo.range_m)) continue;
    sonar_m_[static_cast<std::size_t>(echo.index)] = echo.range_m;
  }
}

std::optional<double> SignalProcessor::closest_laser_m() const {
  if (!laser_) return std::nullopt;
  return closest_in_field_m(*laser_, spec_.fov_half_deg);
}

std::optional<double> SignalProcessor::closest_danger_sonar_m() const {
  std::optional<double> closest;
  for (int index : spec_.danger_sonars) {
    if (index < 0 || static_cast<std::size_t>(index) >= sonar_m_.size()) continue;
    const auto& range = sonar_m_[static_cast<std::size_t>(index)];
    if (range && (!closest || *range < *closest)) closest = range;
  }
  return closest;
}

double SignalProcessor::safe() const {
  const auto range = closest_laser_m();
  return range ? lut_strength(spec_.lut, *range * 1000.0) : 0.0;
}

double SignalProcessor::danger() const {
  const auto range = closest_danger_sonar_m();
  return range ? lut_strength(spec_.lut, *range * 1000.0) : 0.0;
}

}  // namespace dcabot::robot
