#pragma once
// Angle units and the heading wrap, in one place (every module converts the
// same way, so a degree means the same bits everywhere).
#include <cmath>
#include <numbers>

namespace dcabot {

inline constexpr double kRadPerDeg = std::numbers::pi / 180.0;
inline constexpr double kDegPerRad = 180.0 / std::numbers::pi;

constexpr double deg_to_rad(double deg) { return deg * kRadPerDeg; }
constexpr double rad_to_deg(double rad) { return rad * kDegPerRad; }

/// A heading in degrees wrapped into [0, 360).
inline double wrap_deg_360(double deg) {
  double wrapped = std::fmod(deg, 360.0);
  if (wrapped < 0) wrapped += 360.0;
  return wrapped >= 360.0 ? 0.0 : wrapped;  // fmod of -tiny + 360 rounds to 360
}

}  // namespace dcabot
