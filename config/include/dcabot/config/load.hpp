#pragma once
// Strict loading through the schema (spec.hpp): unknown keys, wrong types,
// null or empty values, values outside their physical range and missing
// files throw dcabot::InputError with file:line:column, key path and reason.
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "dcabot/common/error.hpp"
#include "dcabot/common/schema_keys.hpp"
#include "dcabot/common/schema_replay.hpp"
#include "dcabot/config/locations.hpp"
#include "dcabot/config/spec.hpp"

namespace dcabot::config {

/// Loads an experiment file. `overrides` are `key.path=value` strings (the
/// CLI's --set), applied on top of the file before validation. Relative paths
/// inside the file resolve against the file's folder. The Config's
/// `locations` say where each key was written (locations.hpp).
Config load_config(const std::filesystem::path& file,
                   const std::vector<std::string>& overrides = {});

/// The same from text; `name` stands for the file in messages and `base_dir`
/// resolves relative paths.
Config parse_config(std::string_view yaml, const std::string& name,
                    const std::filesystem::path& base_dir,
                    const std::vector<std::string>& overrides = {});

/// A scenario file on its own; its start pose must leave a robot of
/// `robot_radius_m` room to turn (a config checks its own robot's radius).
ScenarioSpec load_scenario(const std::filesystem::path& file,
                           double robot_radius_m = BodySpec{}.radius_m);
ScenarioSpec parse_scenario(std::string_view yaml, const std::string& name,
                            double robot_radius_m = BodySpec{}.radius_m);

/// Which keys to_yaml writes: `all` (config.yaml: the whole run documented),
/// or `stable`: keys added after schema version 1 only when they differ from
/// their defaults, the form hashes are taken over, so a hash does not move
/// when a later dcabot adds keys.
enum class EmitKeys { all, stable };

/// The fully resolved configuration (defaults filled in, the scenario inline,
/// paths absolute) as YAML; parse_config of it gives back the same Config.
std::string to_yaml(const Config& config, EmitKeys keys = EmitKeys::all);

/// The text a run's configuration hash is taken over: to_yaml(EmitKeys::stable)
/// of the config with every key that a replay at `level` (Replay::stream or
/// Replay::sensors) may vary reset (schema::reset_for_replay).
std::string replay_text(const Config& config, schema::Replay level);

/// Every key of an experiment file, and of a scenario file (schema order).
const std::vector<schema::KeyInfo>& config_keys();
const std::vector<schema::KeyInfo>& scenario_keys();
/// The key `path` of an experiment file (`experiment.duration_s`), or null.
const schema::KeyInfo* find_config_key(std::string_view path);
/// The keys whose replay level is `level`, as the schema's levels say, for
/// messages and --help: a section whose keys all share it is `section.*`
/// ("dca.*, classifier.*, analysis.*, robot.antigen.*, robot.vision.pamp_scale").
std::string keys_at_level(schema::Replay level);

/// The README's configuration reference: Markdown tables of every key of an
/// experiment file and of a scenario file (`dcabot config --reference`).
std::string reference_markdown();

/// Checks a scenario's geometry (overlaps, start pose); throws InputError naming objects.
void validate_scenario(const ScenarioSpec& scenario, const std::string& name);

/// Throws InputError unless the robot (as a circle it sweeps turning in place)
/// at `pose` is inside the arena and clear of every wall and obstacle.
void check_pose(const ScenarioSpec& scenario, const Pose2& pose, const std::string& name,
                const std::string& what, double robot_radius_m = BodySpec{}.radius_m);

/// check_pose of the start pose as a schema problem (key "start").
std::optional<schema::Problem> start_pose_problem(const ScenarioSpec& scenario,
                                                  double robot_radius_m);

}  // namespace dcabot::config
