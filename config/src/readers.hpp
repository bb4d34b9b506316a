#pragma once
// Section readers shared by the experiment and scenario loaders.
#include "dcabot/config/spec.hpp"
#include "yaml_reader.hpp"

namespace dcabot::config::detail {

void read_colour(MapReader& r, const char* key, Rgb& out);
ScenarioSpec read_scenario(MapReader& r);
/// Parses YAML text; syntax errors become InputError with the position.
YAML::Node parse_yaml(std::string_view text, const std::string& name);
/// Applies `key.path=value` overrides to the tree; returns the paths set.
std::set<std::string> apply_overrides(YAML::Node& root, const std::vector<std::string>& overrides);

}  // namespace dcabot::config::detail
