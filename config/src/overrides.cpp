// YAML parsing with positioned errors, duplicate-key detection, and the
// command line's `--set key.path=value` overrides.
#include <fmt/format.h>

#include <set>
#include <sstream>

#include "dcabot/common/error.hpp"
#include "readers.hpp"

namespace dcabot::config::detail {
namespace {

void reject_duplicate_keys(const YAML::Node& node, const std::string& name) {
  if (node.IsMap()) {
    std::set<std::string> keys;
    for (const auto& entry : node) {
      const std::string key = entry.first.Scalar();
      if (!keys.insert(key).second) {
        const auto mark = entry.first.Mark();
        throw InputError(located(name, mark.line + 1, mark.column + 1, key, "duplicate key"));
      }
      reject_duplicate_keys(entry.second, name);
    }
  } else if (node.IsSequence()) {
    for (const auto& item : node) reject_duplicate_keys(item, name);
  }
}

}  // namespace

YAML::Node parse_yaml(std::string_view text, const std::string& name) {
  try {
    YAML::Node root = YAML::Load(std::string(text));
    reject_duplicate_keys(root, name);
    if (root.IsDefined() && !root.IsNull() && !root.IsMap())
      throw InputError(located(name, 1, 1, "", "expected a mapping of keys at the top level"));
    return root;
  } catch (const YAML::ParserException& e) {
    throw InputError(
        located(name, e.mark.line + 1, e.mark.column + 1, "", "invalid YAML: " + e.msg));
  }
}

std::set<std::string> apply_overrides(YAML::Node& root, const std::vector<std::string>& overrides) {
  std::set<std::string> paths;
  for (const std::string& text : overrides) {
    const auto eq = text.find('=');
    if (eq == std::string::npos || eq == 0)
      throw InputError(fmt::format("--set {}: expected key.path=value", text));
    const std::string path = text.substr(0, eq);
    YAML::Node value;
    try {
      value = YAML::Load(text.substr(eq + 1));
    } catch (const YAML::ParserException& e) {
      throw InputError(fmt::format("--set {}: invalid YAML value: {}", text, e.msg));
    }
    std::vector<std::string> keys;
    std::stringstream split(path);
    for (std::string key; std::getline(split, key, '.');) {
      if (key.empty()) throw InputError(fmt::format("--set {}: empty key in '{}'", text, path));
      keys.push_back(key);
    }
    YAML::Node node;
    node.reset(root);
    for (std::size_t i = 0; i + 1 < keys.size(); ++i) {
      YAML::Node child = node[keys[i]];
      if (!child.IsMap()) {
        if (child.IsDefined() && !child.IsNull())
          throw InputError(fmt::format("--set {}: '{}' is not a section", text, keys[i]));
        node[keys[i]] = YAML::Node(YAML::NodeType::Map);
      }
      YAML::Node next = node[keys[i]];
      node.reset(next);
    }
    node[keys.back()] = value;
    paths.insert(path);
  }
  return paths;
}

}  // namespace dcabot::config::detail
