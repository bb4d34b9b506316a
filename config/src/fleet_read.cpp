// The `robots:` list of an experiment file (patrol_spec.hpp): each entry's
// overrides are merged into the file's tree and read by the one strict
// reader, so a bad override fails where it is written, as its key would.
#include <fmt/format.h>
#include <yaml-cpp/yaml.h>

#include <cmath>
#include <set>

#include "dcabot/common/error.hpp"
#include "dcabot/config/load.hpp"
#include "fleet_read.hpp"
#include "yaml_read.hpp"

namespace dcabot::config {
namespace {

using detail::fail_at;

/// The sections an entry may override for its robot alone.
constexpr const char* kOverridable[] = {"device", "robot", "sensors", "p3dx"};

/// What an entry says of itself besides its overrides.
struct EntryHead {
  std::string name;
  Pose2 start{};
};

template <class Archive>
void visit(Archive& a, EntryHead& h) {
  a(h.name, "name", {.size = {1, 64}, .required = true, .help = "the robot's name"});
  a.check(plain_name(h.name), "name", kPlainNameRule);
  a(h.start, "start", {.required = true, .flow = true, .help = "its start pose"});
}

/// `over` merged into `into`: mappings key by key, anything else replaced.
void merge(YAML::Node into, const YAML::Node& over) {
  if (!over.IsMap() || !into.IsMap()) return;
  for (const auto& kv : over) {
    const std::string key = kv.first.Scalar();
    YAML::Node child = into[key];
    if (kv.second.IsMap() && child.IsMap())
      merge(child, kv.second);
    else
      into[key] = kv.second;  // shared, not cloned: a clone would lose its place in the file
  }
}

void set_flow(YAML::Node node) {
  node.SetStyle(YAML::EmitterStyle::Flow);
  if (node.IsMap())
    for (auto kv : node) set_flow(kv.second);
  if (node.IsSequence())
    for (auto item : node) set_flow(item);
}

/// The entry on one line, whatever style it was written in.
std::string flow_text(const YAML::Node& node) {
  YAML::Node copy = YAML::Clone(node);
  set_flow(copy);
  YAML::Emitter out;
  out << copy;
  return out.c_str();
}

/// "file:3:7: robot.x: why" as "file:3:7: robots[1].robot.x: why": the key
/// of an override names its entry.
std::string within(const std::string& file, const std::string& entry, std::string message) {
  if (message.rfind(file + ":", 0) != 0) return message;
  const auto key = message.find(": ", file.size());
  if (key != std::string::npos) message.insert(key + 2, entry + ".");
  return message;
}

FleetRobot read_entry(const YAML::Node& root, detail::Context& ctx, const YAML::Node& entry,
                      const std::string& key) {
  if (!entry.IsMap())
    fail_at(ctx, entry, key, "expected a mapping, got " + detail::describe(entry));
  YAML::Node head(YAML::NodeType::Map);
  YAML::Node overrides(YAML::NodeType::Map);
  for (const auto& kv : entry) {
    const std::string k = kv.first.Scalar();
    bool overridable = false;
    for (const char* o : kOverridable) overridable = overridable || k == o;
    (overridable ? overrides : head)[kv.first] = kv.second;
  }
  EntryHead h;
  detail::Reader head_reader(head, ctx, key);
  visit(head_reader, h);
  head_reader.finish();  // unknown keys: name, start or an overridable section
  YAML::Node tree = YAML::Clone(root);
  merge(tree, overrides);
  KeyLocations locations;
  detail::Context own{ctx.file, ctx.base_dir, ctx.overridden, &locations, ""};
  Config c;
  try {
    detail::Reader reader(tree, own, "");
    visit(reader, c);
    reader.finish();
  } catch (const InputError& e) {
    throw InputError(within(ctx.file, key, e.what()));
  }
  FleetRobot r{h.name, h.start, c.device, c.robot, c.sensors, c.p3dx, flow_text(entry)};
  try {
    check_pose(c.scenario, r.start, "", "start pose", c.robot.body.radius_m);
  } catch (const InputError& e) {
    std::string what = e.what();
    if (what.rfind(": ", 0) == 0) what.erase(0, 2);  // check_pose's empty file name
    fail_at(ctx, entry["start"], key + ".start", what);
  }
  return r;
}

}  // namespace

namespace detail {

std::optional<YAML::Node> take_robots(YAML::Node& root) {
  const YAML::Node section = root["robots"];
  if (!section.IsDefined()) return std::nullopt;
  root.remove("robots");
  return section;
}

std::vector<FleetRobot> read_robots(const YAML::Node& root, Context& ctx, const YAML::Node& list,
                                    const Config& base) {
  if (!list.IsSequence() || list.size() == 0)
    fail_at(ctx, list, "robots",
            "expected a list of robots ({name, start, ...}), got " + describe(list));
  if (list.size() > 64) fail_at(ctx, list, "robots", "at most 64 robots");
  std::vector<FleetRobot> robots;
  std::set<std::string> names;
  for (std::size_t i = 0; i < list.size(); ++i) {
    const std::string key = fmt::format("robots[{}]", i);
    robots.push_back(read_entry(root, ctx, list[i], key));
    const FleetRobot& r = robots.back();
    if (!names.insert(r.name).second)
      fail_at(ctx, list[i]["name"], key + ".name", "'" + r.name + "' names two robots");
    // One antigen grid: the robots' presentations meet in one MCAV table.
    if (r.robot.antigen.square_mm != base.robot.antigen.square_mm ||
        r.robot.antigen.segment_deg != base.robot.antigen.segment_deg)
      fail_at(ctx, list[i]["robot"], key + ".robot.antigen",
              "the antigen grid is the fleet's: set robot.antigen for every robot, not one");
    if (r.device != robots.front().device)
      fail_at(ctx, list[i]["device"], key + ".device",
              "every robot of a fleet is simulated in one world, or every one is real");
    for (std::size_t j = 0; j < i; ++j) {
      const FleetRobot& o = robots[j];
      const double apart_m = std::hypot(r.start.x_m - o.start.x_m, r.start.y_m - o.start.y_m);
      const double room_m = r.robot.body.radius_m + o.robot.body.radius_m;
      if (apart_m < room_m)
        fail_at(ctx, list[i]["start"], key + ".start",
                fmt::format("{:.3f} m from {}'s start: two robots need {:.3f} m to turn", apart_m,
                            o.name, room_m));
    }
  }
  if (base.patrol.robots > static_cast<int>(robots.size()))
    throw located_error(base, "patrol.robots",
                        fmt::format("{} robots asked for, the robots: list has {}",
                                    base.patrol.robots, robots.size()));
  return robots;
}

}  // namespace detail

std::vector<FleetRobot> fleet_robots(const Config& c) {
  if (c.robots.empty()) return {};
  const auto n = c.patrol.robots > 0 ? static_cast<std::size_t>(c.patrol.robots) : c.robots.size();
  return {c.robots.begin(), c.robots.begin() + static_cast<std::ptrdiff_t>(n)};
}

Config robot_config(const Config& c, const FleetRobot& r) {
  Config out = c;
  out.device = r.device;
  out.robot = r.robot;
  out.sensors = r.sensors;
  out.p3dx = r.p3dx;
  out.scenario.start = r.start;
  out.robots.clear();
  return out;
}

std::string robots_yaml(const Config& c) {
  if (c.robots.empty()) return "";
  std::string out = "robots:\n";
  for (const FleetRobot& r : c.robots) out += "  - " + r.yaml + "\n";
  return out;
}

}  // namespace dcabot::config
