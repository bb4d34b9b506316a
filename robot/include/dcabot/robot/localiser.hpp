#pragma once
// robot.localisation in the controller: the pose the robot believes (the
// antigen's). dead_reckoning passes the odometry through; mcl runs a particle
// filter (mcl.hpp) on the laser and the scenario's map, fed by the same
// odometry (encoders in simulation, the SIP pose on a real P3-DX).
#include <cstdint>
#include <memory>
#include <optional>

#include "dcabot/config/spec.hpp"
#include "dcabot/robot/laser_map.hpp"
#include "dcabot/robot/mcl.hpp"
#include "dcabot/robot/odometry.hpp"
#include "dcabot/robot_io/device.hpp"

namespace dcabot::robot {

/// robot.localisation's MCL keys as the filter takes them.
MclParams mcl_params(const config::LocalisationSpec& spec);
/// The laser's geometry (sensors.laser) as the sensor model needs it.
LaserMount laser_mount(const config::LaserSpec& laser);

/// What MCL needs of a scenario, built once and shared read-only by every run
/// of it: the map the laser plane sees and its likelihood field. Not movable
/// (the field refers to the map).
class LocalisationMap {
 public:
  explicit LocalisationMap(const config::Config& config);
  LocalisationMap(const LocalisationMap&) = delete;
  LocalisationMap& operator=(const LocalisationMap&) = delete;
  const LaserMap& map() const { return map_; }
  const LikelihoodField& field() const { return field_; }

 private:
  LaserMap map_;
  LikelihoodField field_;
};

/// A believed pose in the pen frame.
struct Estimate {
  double x_m{0};
  double y_m{0};
  double heading_deg{0};  ///< [0, 360)
};

class Localiser {
 public:
  /// With method mcl the filter uses `map` (built from the same configuration;
  /// it must outlive the localiser), or builds its own when `map` is null.
  /// `seed`: derive_seed(run seed, "localisation", ...); dead reckoning draws nothing.
  Localiser(const config::Config& config, const LocalisationMap* map, std::uint64_t seed);

  /// After the odometry took this frame: the filter's step on its pose and the frame's laser.
  void update(const DeadReckoning& odometry, const SensorFrame& frame);
  Estimate estimate(const DeadReckoning& odometry) const;
  /// The filter, or null with dead reckoning.
  const Mcl* mcl() const { return mcl_ ? &*mcl_ : nullptr; }

 private:
  std::unique_ptr<const LocalisationMap> own_map_;
  std::optional<Mcl> mcl_;
};

}  // namespace dcabot::robot
