#pragma once
// The signal processor (the paper's 4.2): safe from the laser, danger from the
// sonar, both through Table 1's look-up table with linear interpolation.
#include <optional>
#include <vector>

#include "dcabot/config/spec.hpp"
#include "dcabot/robot_io/device.hpp"

namespace dcabot::robot {

/// Table 1 with linear interpolation between points (sorted by distance);
/// before the first point its strength, beyond the last the last point's.
/// Throws std::invalid_argument for an empty table.
double lut_strength(const std::vector<config::LutPoint>& lut, double distance_mm);

/// Closest valid range among beams within -fov_half_deg..+fov_half_deg; none if no beam.
std::optional<double> closest_in_field_m(const LaserScan& scan, double fov_half_deg);

/// Keeps the latest laser scan and the latest echo of each sonar transducer
/// (echoes arrive one transducer at a time; each is valid until replaced).
class SignalProcessor {
 public:
  /// `transducers` is the number of sonar transducers (SonarSpec.transducers.size()).
  SignalProcessor(const config::SignalSpec& spec, int transducers);

  /// Takes the frame's laser scan (if any) and sonar echoes.
  void update(const SensorFrame& frame);

  /// LUT(closest laser range in the field); 0 before the first scan.
  double safe() const;
  /// LUT(closest latest echo among spec.danger_sonars); 0 if none has reported.
  double danger() const;

  std::optional<double> closest_laser_m() const;
  std::optional<double> closest_danger_sonar_m() const;

  const std::optional<LaserScan>& laser() const { return laser_; }
  /// Latest range of each transducer, empty until it reports.
  const std::vector<std::optional<double>>& sonar_ranges_m() const { return sonar_m_; }

 private:
  config::SignalSpec spec_;
  std::optional<LaserScan> laser_;
  std::vector<std::optional<double>> sonar_m_;
};

}  // namespace dcabot::robot
