// The command line's `--set key.path=value`: the key must be one the schema
// declares (else "did you mean"), and the value is YAML placed in the tree
// before the strict reader sees it, so it meets the same checks as the file.
#include <set>
#include <sstream>

#include "dcabot/common/error.hpp"
#include "dcabot/config/load.hpp"
#include "yaml_read.hpp"

namespace dcabot::config::detail {
namespace {

/// Throws unless `path` is a key or section of an experiment file.
void check_key(const std::string& path, const std::string& text) {
  if (find_config_key(path)) return;
  std::string known;  // the longest prefix of `path` that names a section
  std::stringstream split(path);
  for (std::string key; std::getline(split, key, '.');) {
    if (key.empty()) throw InputError("--set " + text + ": empty key in '" + path + "'");
    const std::string candidate = schema::join(known, key);
    const schema::KeyInfo* info = find_config_key(candidate);
    if (!info) {
      std::vector<std::string> children;
      for (const auto& k : config_keys()) {
        const std::string prefix = known.empty() ? "" : known + ".";
        if (k.path.rfind(prefix, 0) == 0 && k.path.find('.', prefix.size()) == std::string::npos)
          children.push_back(k.path.substr(prefix.size()));
      }
      const std::string best = schema::nearest(key, children);
      throw InputError(
          located("--set", 0, 0, candidate,
                  best.empty() ? "unknown key" : "unknown key (did you mean '" + best + "'?)"));
    }
    if (info->kind != schema::Kind::section)
      throw InputError(located("--set", 0, 0, path, candidate + " takes a value, not keys"));
    known = candidate;
  }
}

}  // namespace

std::set<std::string> apply_overrides(YAML::Node& root, const std::vector<std::string>& overrides) {
  std::set<std::string> paths;
  for (const std::string& text : overrides) {
    const auto eq = text.find('=');
    if (eq == std::string::npos || eq == 0)
      throw InputError("--set " + text + ": expected key.path=value");
    const std::string path = text.substr(0, eq);
    // study.factors.KEY: KEY is one mapping key (dots and all); study.cpp checks it.
    std::vector<std::string> keys;
    if (path.rfind("study.factors.", 0) == 0 && path.size() > 14) {
      keys = {"study", "factors", path.substr(14)};
    } else if (path == "study.runs") {
      keys = {"study", "runs"};
    } else {
      check_key(path, text);
    }
    // An empty value is YAML's null: the reader refuses it ("got nothing"), never a default.
    const YAML::Node value = parse_yaml(text.substr(eq + 1), "--set " + path);
    std::stringstream split(path);
    if (keys.empty())
      for (std::string key; std::getline(split, key, '.');) keys.push_back(key);
    YAML::Node node;
    node.reset(root);
    for (std::size_t i = 0; i + 1 < keys.size(); ++i) {
      YAML::Node child = node[keys[i]];
      if (!child.IsMap()) {
        if (child.IsDefined() && !child.IsNull())
          throw InputError("--set " + text + ": '" + keys[i] +
                           "' is not a section in the file (it holds " + describe(child) + ")");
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
