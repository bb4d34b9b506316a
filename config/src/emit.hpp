#pragma once
// The small YAML writers every section's emitter uses.
#include <yaml-cpp/yaml.h>

#include "dcabot/common/files.hpp"

namespace dcabot::config::detail {

/// Shortest round-trip text, so reading the file back gives the same doubles.
inline YAML::Emitter& num(YAML::Emitter& out, const char* key, double value) {
  return out << YAML::Key << key << YAML::Value << format_double(value);
}

template <class T>
YAML::Emitter& kv(YAML::Emitter& out, const char* key, const T& value) {
  return out << YAML::Key << key << YAML::Value << value;
}

inline YAML::Emitter& begin(YAML::Emitter& out, const char* key) {
  return out << YAML::Key << key << YAML::Value << YAML::BeginMap;
}

/// A flow list of doubles, e.g. `medians: [15, 30]`.
inline void numbers(YAML::Emitter& out, const char* key, const auto& values) {
  out << YAML::Key << key << YAML::Value << YAML::Flow << YAML::BeginSeq;
  for (double v : values) out << format_double(v);
  out << YAML::EndSeq;
}

}  // namespace dcabot::config::detail
