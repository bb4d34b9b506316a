// The stream replay of a fleet run: each robot's stream through its own
// classifier, then the fleet loop (the radio, the merged and fleet scores).
#include <fmt/format.h>

#include <cmath>
#include <cstdlib>
#include <memory>
#include <optional>
#include <sstream>
#include <tuple>

#include "dcabot/classify/make.hpp"
#include "dcabot/common/error.hpp"
#include "dcabot/common/files.hpp"
#include "dcabot/config/fleet.hpp"
#include "dcabot/config/load.hpp"
#include "dcabot/record/run_done.hpp"
#include "dcabot/replay/replay.hpp"
#include "dcabot/run/fleet_run.hpp"
#include "replay_parts.hpp"

namespace dcabot::experiment {
namespace fs = std::filesystem;
using namespace detail;

namespace {

/// One robot's recording as the fleet loop steps it.
struct StreamParts {
  /// `own`: the classifier's files when loaded for this robot (kept as long as it).
  StreamParts(const fs::path& file, const config::Config& config, const RunSeeds& seeds,
              const classify::ClassifierModels& models,
              std::shared_ptr<const classify::ClassifierModels> own)
      : own_models(std::move(own)),
        reader(file),
        device(reader),
        classifier(classify::make_classifier(config, seeds.dca, models)) {}
  std::shared_ptr<const classify::ClassifierModels> own_models;
  CycleStreamReader reader;
  StreamDevice device;
  std::unique_ptr<classify::Classifier> classifier;
  std::uint64_t cycle{0};
};

bool parse_time(const std::string& text, double& out) {
  char* end = nullptr;
  out = std::strtod(text.c_str(), &end);
  return !text.empty() && end == text.c_str() + text.size() && std::isfinite(out);
}

/// With route coverage the routes followed what the robots shared: a replay
/// cannot share otherwise.
void check_sharing_fixed(const config::Config& replay, const fs::path& run_dir) {
  const config::Config recorded = config::load_config(run_dir / "config.yaml");
  if (recorded.patrol.route != config::Route::coverage) return;
  const config::PatrolSpec& a = recorded.patrol;
  const config::PatrolSpec& b = replay.patrol;
  if (a.sharing != b.sharing || a.radio != b.radio || a.mcav_period_s != b.mcav_period_s)
    throw InputError(
        "patrol.sharing, patrol.radio and patrol.mcav_period_s: with patrol.route coverage the "
        "robots drove where what they shared led them; a replay cannot share otherwise: run it "
        "again");
}

using ContactRows = std::vector<std::tuple<double, std::string, std::string>>;

/// contacts.csv of the recorded fleet run: (t_s, robot, object) rows.
std::shared_ptr<const ContactRows> read_contacts(const fs::path& file) {
  auto rows = std::make_shared<ContactRows>();
  std::istringstream in(read_file(file));
  std::string line;
  std::getline(in, line);
  if (line != kContactsHeader) throw InputError(file.string() + ":1: expected " + kContactsHeader);
  for (int n = 2; std::getline(in, line); ++n) {
    const auto a = line.find(','), b = line.find(',', a + 1);
    double t_s = 0;
    if (a == std::string::npos || b == std::string::npos || !parse_time(line.substr(0, a), t_s))
      throw InputError(fmt::format("{}:{}: expected t_s,robot,object", file.string(), n));
    rows->emplace_back(t_s, line.substr(a + 1, b - a - 1), line.substr(b + 1));
  }
  return rows;
}

}  // namespace

RunSummary replay_fleet_stream(const RunModel& model, const config::Config& config,
                               const fs::path& run_dir, const RunSeeds& seeds,
                               const fs::path& out) {
  check_sharing_fixed(config, run_dir);
  const std::vector<config::FleetRobot> fleet = config::fleet_robots(config);
  std::vector<config::Config> configs;
  std::vector<StreamInfo> infos;
  for (std::size_t i = 0; i < fleet.size(); ++i) {  // every stream checked before any output
    const fs::path file = run_dir / robot_folder(i) / kStreamFile;
    configs.push_back(config::robot_config(config, fleet[i]));
    infos.push_back(scan_stream(file, false));
    check_hash(infos.back().header.config_hash, configs.back(), ReplayLevel::stream, "stream");
    check_length(file, infos.back(), configs.back(), false);
    const RunSeeds rs = robot_seeds(seeds, i);
    if (infos.back().header.seeds.world != rs.world)
      throw InputError(
          fmt::format("{}: recorded with seed_world {}, but robot {} of this run has {}",
                      file.string(), infos.back().header.seeds.world, i, rs.world));
  }
  const auto recorded = read_contacts(run_dir / "contacts.csv");
  fs::create_directories(out);
  clear_run_folder(out);
  write_file_atomic(out / "config.yaml", config::to_yaml(config));
  std::vector<std::unique_ptr<FleetMember>> members;
  for (std::size_t i = 0; i < fleet.size(); ++i) {
    RunSeeds rs = robot_seeds(seeds, i);
    rs.behaviour = infos[i].header.seeds.behaviour;  // the recorded path's
    const classify::ClassifierModels* models = models_for(model, configs[i]);
    std::shared_ptr<const classify::ClassifierModels> own;
    if (!models) {
      own = std::make_shared<const classify::ClassifierModels>(
          classify::ClassifierModels::load(configs[i]));
      models = own.get();
    }
    check_not_trained_on(configs[i], *models, rs);
    auto m = std::make_unique<FleetMember>(model, configs[i], rs, out / robot_folder(i),
                                           output_header(configs[i], infos[i].header, rs));
    m->name = fleet[i].name;
    auto p = std::make_shared<StreamParts>(run_dir / robot_folder(i) / kStreamFile, m->config, rs,
                                           *models, own);
    const config::RobotSpec* robot = &m->config.robot;
    m->device = &p->device;
    m->step = [p = p.get(), robot](const robot::SensorFrame&) {
      robot::CycleRecord r = stream_cycle(p->device.current(), p->cycle++, *robot);
      // As Controller::step: this cycle's signals and antigen, tagged with the cycle index.
      p->classifier->cycle({r.t_s, {r.pamp, r.danger, r.safe}, r.antigen, r.copies, r.cycle},
                           r.presentations);
      return r;
    };
    m->finish = [p = p.get()](double end_s) {
      std::vector<dca::Presentation> last;
      p->classifier->finish(end_s, last);
      return last;
    };
    m->collisions = [n = infos[i].header.collisions] { return n; };
    m->contacts = [recorded, name = fleet[i].name] {
      std::vector<FleetContact> mine;  // the world as recorded: its contacts.csv
      for (const auto& [t_s, who, object] : *recorded)
        if (who == name) mine.push_back({t_s, object});
      return mine;
    };
    m->parts = p;
    members.push_back(std::move(m));
  }
  return run_fleet_members(model, config, out, seeds, std::move(members), run_cycles(config));
}

}  // namespace dcabot::experiment
