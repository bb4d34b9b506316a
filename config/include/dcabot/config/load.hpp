#pragma once
// Strict loading: unknown keys, wrong types, out-of-range values and missing
// files throw dcabot::InputError with file:line:column, key path and reason.
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "dcabot/common/error.hpp"
#include "dcabot/config/spec.hpp"

namespace dcabot::config {

/// Loads an experiment file. `overrides` are `key.path=value` strings (the
/// CLI's --set), applied on top of the file before validation. Relative paths
/// inside the file resolve against the file's folder.
Config load_config(const std::filesystem::path& file,
                   const std::vector<std::string>& overrides = {});

/// The same from text; `name` stands for the file in messages and `base_dir`
/// resolves relative paths.
Config parse_config(std::string_view yaml, const std::string& name,
                    const std::filesystem::path& base_dir,
                    const std::vector<std::string>& overrides = {});

ScenarioSpec load_scenario(const std::filesystem::path& file);
ScenarioSpec parse_scenario(std::string_view yaml, const std::string& name);

/// The fully resolved configuration (defaults filled in, the scenario inline,
/// paths absolute) as YAML; parse_config of it gives back the same Config.
std::string to_yaml(const Config& config);

/// Checks a scenario's geometry (overlaps, start pose); throws InputError naming objects.
void validate_scenario(const ScenarioSpec& scenario, const std::string& name);

/// Throws InputError unless the robot (as a circle it sweeps turning in place)
/// at `pose` is inside the arena and clear of every wall and obstacle.
void check_pose(const ScenarioSpec& scenario, const Pose2& pose, const std::string& name,
                const std::string& what, double robot_radius_m = 0.25);

}  // namespace dcabot::config
