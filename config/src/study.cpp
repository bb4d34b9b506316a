// The study section: read strictly (file:line:column errors), each level
// checked by reading the whole configuration with it in place, and written.
#include "dcabot/config/study.hpp"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <climits>

#include "dcabot/common/error.hpp"
#include "dcabot/config/load.hpp"
#include "study_read.hpp"
#include "yaml_read.hpp"

namespace dcabot::config {
namespace detail {
namespace {

std::string flow_text(const YAML::Node& node) {
  YAML::Emitter out;
  out << YAML::Flow << node;
  return out.c_str();
}

/// Why `key` cannot be a factor, or "".
std::string factor_key_problem(const std::string& key) {
  const schema::KeyInfo* info = find_config_key(key);
  if (!info) return "unknown key: a factor must be a configuration key";
  if (info->kind == schema::Kind::section) return "a section, not a key: name one of its keys";
  if (key == "experiment.medians") return "not a factor: vary dca.migration.median";
  if (info->level == schema::Replay::sweep) return "sweep layout, not a run's: cannot be a factor";
  return {};
}

Factor read_factor(const Context& ctx, const std::string& key, const YAML::Node& levels,
                   const YAML::Node& key_node, std::vector<YAML::Node>& nodes) {
  const std::string full = "study.factors." + key;
  if (const std::string problem = factor_key_problem(key); !problem.empty())
    fail_at(ctx, key_node, full, problem);
  if (!levels.IsSequence() || levels.size() == 0)
    fail_at(ctx, levels, full,
            "expected a list of at least one level, got " +
                (levels.IsSequence() ? std::string("an empty list") : describe(levels)));
  Factor factor{key, {}};
  for (std::size_t i = 0; i < levels.size(); ++i) {
    const YAML::Node level = levels[i];
    const std::string item = full + "[" + std::to_string(i) + "]";
    if (level.IsNull()) fail_at(ctx, level, item, "expected a level, got nothing");
    const std::string text = flow_text(level);
    for (const std::string& earlier : factor.levels)
      if (earlier == text) fail_at(ctx, level, item, text + " is listed twice");
    factor.levels.push_back(text);
    nodes.push_back(level);
    if (ctx.locations) {  // for errors found later (the design's folder names)
      const bool set = ctx.overridden.count(full) > 0;
      const YAML::Mark mark = level.Mark();
      ctx.locations->by_key[item] = set || mark.is_null()
                                        ? Location{set ? "--set" : ctx.file, 0, 0}
                                        : Location{ctx.file, mark.line + 1, mark.column + 1};
    }
  }
  return factor;
}

void read_runs(const Context& ctx, const YAML::Node& n, StudySpec& study) {
  long long runs = 0;
  if (!n.IsScalar() || !parse_integer(n.Scalar(), runs) || runs < 1 || runs > 100000)
    fail_at(ctx, n, "study.runs", "expected an integer in 1..100000, got " + describe(n));
  study.runs = static_cast<int>(runs);
}

}  // namespace

std::optional<StudyNodes> take_study(YAML::Node& root, const Context& ctx) {
  const YAML::Node section = root["study"];
  if (!section.IsDefined()) return std::nullopt;
  root.remove("study");
  if (!section.IsMap())
    fail_at(ctx, section, "study", "expected a mapping of keys, got " + describe(section));
  StudyNodes out;
  for (const auto& entry : section) {
    const std::string name = entry.first.Scalar();
    if (name == "runs") {
      read_runs(ctx, entry.second, out.study);
    } else if (name == "factors") {
      if (!entry.second.IsMap())
        fail_at(ctx, entry.second, "study.factors",
                "expected a mapping of key: [levels], got " + describe(entry.second));
      for (const auto& f : entry.second) {
        std::vector<YAML::Node> nodes;
        out.study.factors.push_back(read_factor(ctx, f.first.Scalar(), f.second, f.first, nodes));
        out.levels.push_back(std::move(nodes));
      }
    } else {
      fail_at(ctx, entry.first, "study." + name, "unknown key (a study has factors and runs)");
    }
  }
  return out;
}

void check_levels(const YAML::Node& root, const Context& ctx, const StudyNodes& nodes) {
  for (std::size_t f = 0; f < nodes.study.factors.size(); ++f) {
    const std::string& key = nodes.study.factors[f].key;
    std::vector<std::string> values;  ///< the configuration each earlier level gives
    for (const YAML::Node& level : nodes.levels[f]) {
      YAML::Node tree = YAML::Clone(root);
      YAML::Node at;
      at.reset(tree);
      std::vector<std::string> keys;
      for (std::size_t start = 0;;) {
        const auto dot = key.find('.', start);
        keys.push_back(key.substr(start, dot - start));
        if (dot == std::string::npos) break;
        start = dot + 1;
      }
      for (std::size_t i = 0; i + 1 < keys.size(); ++i) {
        if (!at[keys[i]].IsMap()) at[keys[i]] = YAML::Node(YAML::NodeType::Map);
        YAML::Node next = at[keys[i]];
        at.reset(next);
      }
      at[keys.back()] = level;
      Context inner{ctx.file, ctx.base_dir, {}, nullptr, ""};
      if (ctx.overridden.count("study.factors." + key)) inner.overridden.insert(key);
      Config c;
      Reader reader(tree, inner, "");
      visit(reader, c);
      reader.finish();
      // Levels are compared by value: [0.5, 0.50], [0.3, 3e-1] and [30, 30.0]
      // give one configuration, so the second is a repeated level.
      std::string resolved = to_yaml(c);
      for (std::size_t j = 0; j < values.size(); ++j)
        if (values[j] == resolved)
          fail_at(ctx, level, "study.factors." + key + "[" + std::to_string(values.size()) + "]",
                  nodes.study.factors[f].levels[values.size()] + " is the same value as " +
                      nodes.study.factors[f].levels[j] + " (level " + std::to_string(j) +
                      "): a level is listed twice");
      values.push_back(std::move(resolved));
    }
  }
}

}  // namespace detail

/// The base emitted and parsed once; each cell clones the tree.
struct LevelApplier::Tree {
  Config base;  ///< the study left out
  YAML::Node root;
  std::string name;
  std::filesystem::path base_dir;
};

LevelApplier::LevelApplier(const Config& base) {
  auto tree = std::make_shared<Tree>();
  tree->base = base;
  tree->base.study.reset();
  tree->name = base.source_file.empty() ? "study" : base.source_file;
  tree->base_dir = std::filesystem::path(base.scenario_file).parent_path();
  tree->root = detail::parse_yaml(to_yaml(tree->base), tree->name);
  tree_ = std::move(tree);
}

Config LevelApplier::operator()(
    const std::vector<std::pair<std::string, std::string>>& levels) const {
  if (levels.empty()) return tree_->base;
  std::vector<std::string> overrides;
  for (const auto& [key, level] : levels) overrides.push_back(key + "=" + level);
  YAML::Node root = YAML::Clone(tree_->root);
  Config c = detail::read_config(root, tree_->name, tree_->base_dir, overrides);
  c.source_file = tree_->base.source_file;
  // Where the keys were written is the base's (a level's place is its factor's):
  // one table for every cell, not one per cell.
  if (tree_->base.locations) c.locations = tree_->base.locations;
  return c;
}

Config with_levels(const Config& base,
                   const std::vector<std::pair<std::string, std::string>>& levels) {
  return LevelApplier(base)(levels);
}

double study_runs(const Config& config) {
  double cells = 1;
  bool median = false;
  if (config.study)
    for (const Factor& f : config.study->factors) {
      cells *= static_cast<double>(f.levels.size());
      median = median || f.key == kMedianKey;
    }
  if (!median) cells *= static_cast<double>(config.experiment.medians.size());
  const int runs = config.study && config.study->runs > 0 ? config.study->runs
                                                          : config.experiment.runs_per_median;
  return cells * runs;
}

int study_run_count(const Config& config) {
  return static_cast<int>(std::min(study_runs(config), double{INT_MAX}));
}

std::string study_yaml(const StudySpec& study) {
  YAML::Emitter out;
  out.SetIndent(2);
  out << YAML::BeginMap << YAML::Key << "study" << YAML::Value << YAML::BeginMap;
  if (!study.factors.empty()) {
    out << YAML::Key << "factors" << YAML::Value << YAML::BeginMap;
    for (const Factor& f : study.factors) {
      out << YAML::Key << f.key << YAML::Value << YAML::Flow << YAML::BeginSeq;
      for (const std::string& level : f.levels) out << YAML::Load(level);
      out << YAML::EndSeq;
    }
    out << YAML::EndMap;
  }
  if (study.runs > 0) out << YAML::Key << "runs" << YAML::Value << study.runs;
  out << YAML::EndMap << YAML::EndMap;
  return std::string(out.c_str()) + "\n";
}

}  // namespace dcabot::config
