#pragma once
// A fleet's robots (the experiment file's `robots:` list, patrol_spec.hpp).
#include <string>
#include <vector>

#include "dcabot/config/spec.hpp"

namespace dcabot::config {

/// The robots of a run: the first patrol.robots entries of `robots:` (all
/// with 0); empty for a one-robot run.
std::vector<FleetRobot> fleet_robots(const Config& c);

/// The configuration of one robot of `c`'s fleet: `c` with the robot's
/// device, robot, sensors and p3dx sections, its start pose as the
/// scenario's start, and no robots list (a one-robot run's configuration).
Config robot_config(const Config& c, const FleetRobot& r);

/// `robots:` and its entries as written (one flow line each), for config.yaml; "" without.
std::string robots_yaml(const Config& c);

}  // namespace dcabot::config
