#pragma once
// Antigen = the grid square and heading segment of a pose (the paper's 4.3),
// and equation 2's number of copies per cycle.
#include <algorithm>
#include <cmath>
#include <cstdint>

#include "dcabot/config/spec.hpp"

namespace dcabot::robot {

/// Decoded antigen: square indices (may be negative when drift leaves the pen)
/// and heading segment (0 covers [0, segment_deg) counter-clockwise from +x).
struct AntigenCell {
  int square_x{0};
  int square_y{0};
  int segment{0};
  bool operator==(const AntigenCell&) const = default;
};

/// Ids are decimal-readable: (sx + 1000) * 1e7 + (sy + 1000) * 1e3 + segment,
/// four digits per square index and three for the segment, so 10031007005 is
/// square (3, 7), segment 5, and 9991002000 is square (-1, 2), segment 0.
/// Valid (and one-to-one) for |sx|, |sy| < 1000 and segments < 1000.
constexpr std::uint64_t kAntigenSquareOffset = 1000;

inline int segment_count(const config::AntigenSpec& spec) {
  return static_cast<int>(std::lround(360.0 / spec.segment_deg));
}

inline AntigenCell antigen_cell(const config::AntigenSpec& spec, double x_m, double y_m,
                                double heading_deg) {
  const double square_m = spec.square_mm / 1000.0;
  const int segments = segment_count(spec);
  double wrapped = std::fmod(heading_deg, 360.0);
  if (wrapped < 0) wrapped += 360.0;
  const int segment =
      std::min(segments - 1, static_cast<int>(std::floor(wrapped / spec.segment_deg)));
  return {static_cast<int>(std::floor(x_m / square_m)),
          static_cast<int>(std::floor(y_m / square_m)), segment};
}

inline std::uint64_t encode_antigen(const AntigenCell& c) {
  const int offset = static_cast<int>(kAntigenSquareOffset);
  const auto sx = static_cast<std::uint64_t>(std::clamp(c.square_x, -999, 999) + offset);
  const auto sy = static_cast<std::uint64_t>(std::clamp(c.square_y, -999, 999) + offset);
  // sy + 1000 needs four digits (1..1999), so sx starts at 1e7, not 1e6.
  return sx * 10000000ULL + sy * 1000ULL + static_cast<std::uint64_t>(c.segment);
}

inline AntigenCell decode_antigen(std::uint64_t id) {
  const int offset = static_cast<int>(kAntigenSquareOffset);
  return {static_cast<int>(id / 10000000ULL) - offset,
          static_cast<int>(id / 1000ULL % 10000ULL) - offset, static_cast<int>(id % 1000ULL)};
}

inline std::uint64_t antigen_id(const config::AntigenSpec& spec, double x_m, double y_m,
                                double heading_deg) {
  return encode_antigen(antigen_cell(spec, x_m, y_m, heading_deg));
}

/// Equation 2: W = 75(1 - |v/v_max|) + 1 + 25(1 - |w/w_max|) + 1, ratios
/// clipped to 1, rounded to the nearest integer: 2 at full speed and turn, 102 still.
inline int antigen_copies(double v_mps, double omega_dps, double v_max_mps, double omega_max_dps) {
  const double rv = std::min(1.0, std::abs(v_mps / v_max_mps));
  const double rw = std::min(1.0, std::abs(omega_dps / omega_max_dps));
  return static_cast<int>(std::lround(75.0 * (1.0 - rv) + 1.0 + 25.0 * (1.0 - rw) + 1.0));
}

}  // namespace dcabot::robot
