#include "dcabot/robot/localiser.hpp"

#include <cmath>

#include "dcabot/common/files.hpp"
#include "dcabot/common/rng.hpp"
#include "dcabot/common/units.hpp"
#include "dcabot/config/locations.hpp"

namespace dcabot::robot {

MclParams mcl_params(const config::LocalisationSpec& s) {
  MclParams p;
  p.particles = s.particles;
  p.alpha1 = s.alpha1;
  p.alpha2 = s.alpha2;
  p.alpha3 = s.alpha3;
  p.alpha4 = s.alpha4;
  p.z_hit = s.z_hit;
  p.z_rand = s.z_rand;
  p.sigma_hit = s.sigma_hit;
  p.laser_max_beams = s.laser_max_beams;
  p.update_min_d = s.update_min_d;
  p.update_min_a = s.update_min_a;
  p.initial_sigma_xy = s.initial_sigma_xy;
  p.initial_sigma_heading = s.initial_sigma_heading;
  p.recovery_alpha_slow = s.recovery_alpha_slow;
  p.recovery_alpha_fast = s.recovery_alpha_fast;
  return p;
}

LaserMount laser_mount(const config::LaserSpec& laser) {
  return {.x_m = laser.mount_x_m, .range_max_m = laser.range_max_m};
}

namespace {
LaserMapOptions map_options(const config::Config& c) {
  LaserMapOptions o;
  o.resolution_m = c.robot.localisation.map_resolution_m;
  o.scan_height_m = c.sensors.laser.height_m;
  o.max_distance_m = c.robot.localisation.laser_likelihood_max_dist;
  // LaserMap's own bound, named by the key that sets it (the pen is checked already).
  const double cells =
      std::ceil((c.scenario.max_x_m - c.scenario.min_x_m + 2 * o.margin_m) / o.resolution_m) *
      std::ceil((c.scenario.max_y_m - c.scenario.min_y_m + 2 * o.margin_m) / o.resolution_m);
  if (!(cells <= kMaxLaserMapCells))
    throw config::located_error(
        c, "robot.localisation.map_resolution_m",
        format_double(o.resolution_m) + " m gives the MCL map of this pen (with a " +
            format_double(o.margin_m) + " m margin) " + format_double(std::round(cells)) +
            " cells, more than the 1e8 allowed: use a coarser resolution");
  return o;
}
}  // namespace

LocalisationMap::LocalisationMap(const config::Config& c)
    : map_(c.scenario, map_options(c)),
      field_(map_, mcl_params(c.robot.localisation), laser_mount(c.sensors.laser)) {}

Localiser::Localiser(const config::Config& c, const LocalisationMap* map, std::uint64_t seed) {
  if (c.robot.localisation.method != config::LocalisationMethod::mcl) return;
  if (map == nullptr) {
    own_map_ = std::make_unique<const LocalisationMap>(c);
    map = own_map_.get();
  }
  mcl_.emplace(map->field(), mcl_params(c.robot.localisation), laser_mount(c.sensors.laser),
               c.scenario.start, Rng(seed));
}

void Localiser::update(const DeadReckoning& odometry, const SensorFrame& frame) {
  if (!mcl_) return;
  mcl_->update(odometry.x_m(), odometry.y_m(), odometry.heading_rad(),
               frame.laser ? &*frame.laser : nullptr);
}

Estimate Localiser::estimate(const DeadReckoning& odometry) const {
  if (!mcl_) return {odometry.x_m(), odometry.y_m(), odometry.heading_deg()};
  const PoseRad p = mcl_->estimate();
  return {p.x_m, p.y_m, wrap_deg_360(rad_to_deg(p.heading_rad))};
}

}  // namespace dcabot::robot
