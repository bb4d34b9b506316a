// The experiment file: read, written and hashed through the schema of spec.hpp.
#include <yaml-cpp/yaml.h>

#include <filesystem>
#include <memory>

#include "dcabot/common/files.hpp"
#include "dcabot/config/load.hpp"
#include "fleet_read.hpp"
#include "study_read.hpp"
#include "yaml_read.hpp"
#include "yaml_write.hpp"

namespace dcabot::config {
namespace {

namespace fs = std::filesystem;

std::string emit(Config& c, std::vector<std::string> omit) {
  // One robot with the patrol at its defaults: config.yaml as before fleets.
  if (c.robots.empty() && c.patrol == PatrolSpec{}) omit.push_back("patrol");
  YAML::Emitter out;
  out.SetIndent(2);
  out << YAML::BeginMap;
  detail::Writer writer(out, &omit, "");
  visit(writer, c);
  out << YAML::EndMap;
  return std::string("# dcabot resolved configuration: every default filled in.\n") + out.c_str() +
         "\n";
}

}  // namespace

Config parse_config(std::string_view yaml, const std::string& name, const fs::path& base_dir,
                    const std::vector<std::string>& overrides) {
  YAML::Node root = detail::parse_yaml(yaml, name);
  if (root.IsDefined() && !root.IsNull() && !root.IsMap())
    throw InputError(located(name, 1, 1, "", "expected a mapping of keys at the top level"));
  if (!root.IsMap()) root = YAML::Node(YAML::NodeType::Map);
  return detail::read_config(root, name, base_dir, overrides);
}

namespace detail {

Config read_config(YAML::Node& root, const std::string& name, const fs::path& base_dir,
                   const std::vector<std::string>& overrides) {
  auto locations = std::make_shared<KeyLocations>();
  locations->file = name;
  detail::Context ctx{name, base_dir, detail::apply_overrides(root, overrides), locations.get(),
                      ""};
  const std::optional<detail::StudyNodes> study = detail::take_study(root, ctx);
  const std::optional<YAML::Node> robots = detail::take_robots(root);
  Config c;
  detail::Reader reader(root, ctx, "");
  visit(reader, c);
  reader.finish();
  c.locations = locations;
  if (robots) c.robots = detail::read_robots(root, ctx, *robots, c);
  if (study) {
    detail::check_levels(root, ctx, *study);
    c.study = study->study;
  }
  c.locations = std::move(locations);
  return c;
}

}  // namespace detail

Config load_config(const fs::path& file, const std::vector<std::string>& overrides) {
  const std::string text = detail::read_yaml_file(file, "experiment file");
  Config c = parse_config(text, file.string(), fs::absolute(file).parent_path(), overrides);
  c.source_file = fs::absolute(file).lexically_normal().string();
  return c;
}

std::string to_yaml(const Config& config, EmitKeys keys) {
  Config c = config;  // visit() takes a mutable struct
  std::string text = emit(
      c, keys == EmitKeys::stable ? schema::new_keys_at_default(c) : std::vector<std::string>{});
  text += robots_yaml(config);
  if (config.study) text += study_yaml(*config.study);  // sweep layout: after the run's keys
  return text;
}

std::string replay_text(const Config& config, schema::Replay level) {
  Config c = config;
  const std::vector<std::string> omit = schema::reset_for_replay(c, level);
  return emit(c, omit);
}

const std::vector<schema::KeyInfo>& config_keys() {
  static const std::vector<schema::KeyInfo> keys = schema::keys_of<Config>();
  return keys;
}

const std::vector<schema::KeyInfo>& scenario_keys() {
  static const std::vector<schema::KeyInfo> keys = schema::keys_of<ScenarioSpec>();
  return keys;
}

const schema::KeyInfo* find_config_key(std::string_view path) {
  for (const auto& k : config_keys())
    if (k.path == path) return &k;
  return nullptr;
}

std::string keys_at_level(schema::Replay level) {
  std::string out;
  for (const auto& k : config_keys()) {
    if (k.level != level) continue;
    const auto dot = k.path.rfind('.');
    const schema::KeyInfo* parent =
        dot == std::string::npos ? nullptr : find_config_key(k.path.substr(0, dot));
    if (parent && parent->level == level) continue;  // `parent.*` says it
    out += (out.empty() ? "" : ", ") + k.path + (k.kind == schema::Kind::section ? ".*" : "");
  }
  return out;
}

}  // namespace dcabot::config
