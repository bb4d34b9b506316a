#pragma once
// Reading the `robots:` list out of an experiment file's tree (fleet_read.cpp).
#include <yaml-cpp/yaml.h>

#include <optional>
#include <vector>

#include "dcabot/config/fleet.hpp"
#include "yaml_read.hpp"

namespace dcabot::config::detail {

/// Removes `robots` from the root; its node, or nothing when there is none.
std::optional<YAML::Node> take_robots(YAML::Node& root);

/// Each entry read against `root` (the file's tree, overrides applied, study
/// and robots out) with its overrides merged in; names unique, starts clear
/// of the scenario and of each other.
std::vector<FleetRobot> read_robots(const YAML::Node& root, Context& ctx, const YAML::Node& list,
                                    const Config& base);

}  // namespace dcabot::config::detail
