#pragma once
// Reading the study section out of an experiment file's tree (study.cpp).
#include <yaml-cpp/yaml.h>

#include <optional>
#include <vector>

#include "dcabot/config/study.hpp"
#include "yaml_read.hpp"

namespace dcabot::config::detail {

struct StudyNodes {
  StudySpec study;
  std::vector<std::vector<YAML::Node>> levels;  ///< per factor, each level's node (its place)
};

/// Removes `study` from the root and reads it (factor keys checked, levels kept
/// as nodes); nothing when there is none.
std::optional<StudyNodes> take_study(YAML::Node& root, const Context& ctx);

/// Reads the configuration once per level with the level in place, so a
/// level of the wrong type fails where it is written, as its key would.
void check_levels(const YAML::Node& root, const Context& ctx, const StudyNodes& nodes);

}  // namespace dcabot::config::detail
