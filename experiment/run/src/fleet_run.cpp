// A fleet run: N robots in one world, the radio between them, the scores of
// each robot's own and merged view and of the fleet's union.
#include "dcabot/run/fleet_run.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <memory>
#include <tuple>
#include <vector>

#include "dcabot/analysis/coverage.hpp"
#include "dcabot/analysis/geometry.hpp"
#include "dcabot/common/error.hpp"
#include "dcabot/common/files.hpp"
#include "dcabot/common/rng.hpp"
#include "dcabot/config/fleet.hpp"
#include "dcabot/config/load.hpp"
#include "dcabot/p3dx/p3dx_device.hpp"
#include "dcabot/patrol/exchange.hpp"
#include "dcabot/record/run_coverage.hpp"
#include "dcabot/robot/controller.hpp"
#include "dcabot/run/device.hpp"
#include "dcabot/run/fleet_member.hpp"
#include "dcabot/run/fleet_score.hpp"
#include "dcabot/run/model.hpp"
#include "dcabot/sim/sim_fleet.hpp"

namespace dcabot::experiment {
namespace fs = std::filesystem;

bool is_fleet(const config::Config& c) { return !c.robots.empty(); }

RunSeeds robot_seeds(const RunSeeds& run, std::size_t robot) {
  const auto i = static_cast<std::uint64_t>(robot);
  return {derive_seed(run.world, "robot", {i}), derive_seed(run.behaviour, "robot", {i}),
          derive_seed(run.dca, "robot", {i}), derive_seed(run.localisation, "robot", {i})};
}

std::uint64_t radio_seed(const RunSeeds& run) { return derive_seed(run.world, "radio"); }

fs::path robot_folder(std::size_t robot) { return fmt::format("robot{}", robot); }

namespace {

constexpr const char* kFleetFpfn = "fleet_fpfn.csv";
constexpr const char* kFleetCoverage = "fleet_coverage.csv";
constexpr const char* kOwnFpfn = "own_fpfn.csv";        ///< the robots' own views pooled
constexpr const char* kMergedFpfn = "merged_fpfn.csv";  ///< their merged views pooled
constexpr const char* kRadio = "radio.csv";
constexpr const char* kContacts = "contacts.csv";

/// The robots' devices: one simulated world for all, or one real robot each.
struct FleetDevices {
  std::unique_ptr<sim::SimFleet> sim;
  std::vector<DeviceHandle> real;
  std::vector<robot::Device*> devices;

  FleetDevices(const config::Config& c, const std::vector<std::unique_ptr<FleetMember>>& members) {
    if (c.robots.front().device == config::DeviceKind::sim) {
      std::vector<sim::Member> specs;
      for (const auto& m : members)
        specs.push_back({&m->config, m->seeds.world, m->config.scenario.start, m->name});
      sim = std::make_unique<sim::SimFleet>(c, std::move(specs));
      for (std::size_t i = 0; i < members.size(); ++i) devices.push_back(&sim->device(i));
      return;
    }
    for (const auto& m : members) {
      real.push_back(make_device(m->config, m->seeds.world));
      devices.push_back(real.back().device.get());
    }
  }
  int collisions(std::size_t i) const { return sim ? sim->collision_count(i) : 0; }
};

/// A simulated or real robot's parts besides its recorder.
struct RobotParts {
  std::shared_ptr<FleetDevices> devices;
  std::optional<classify::ClassifierModels> own_models;  ///< when the RunModel has not its files
  std::unique_ptr<robot::Controller> controller;
};

std::vector<std::unique_ptr<FleetMember>> robot_members(const RunModel& model,
                                                        const config::Config& c, const RunKey& key,
                                                        const fs::path& dir,
                                                        const RunSeeds& seeds) {
  const std::vector<config::FleetRobot> fleet = config::fleet_robots(c);
  std::vector<std::unique_ptr<FleetMember>> members;
  std::vector<std::shared_ptr<RobotParts>> parts;
  for (std::size_t i = 0; i < fleet.size(); ++i) {
    config::Config rc = config::robot_config(c, fleet[i]);
    const RunSeeds rs = robot_seeds(seeds, i);
    const bool sim = rc.device == config::DeviceKind::sim;
    if (!sim) p3dx::check_p3dx_config(rc);
    auto p = std::make_shared<RobotParts>();
    const classify::ClassifierModels* models = model.classifier_models(rc);
    if (!models) models = &p->own_models.emplace(classify::ClassifierModels::load(rc));
    check_not_trained_on(rc, *models, rs);
    const StreamHeader header = stream_header(rc, key, rs, sim);
    auto m = std::make_unique<FleetMember>(model, std::move(rc), rs, dir / robot_folder(i), header);
    m->name = fleet[i].name;
    // Its own vision: an entry may set robot.vision.* for its robot alone.
    p->controller = std::make_unique<robot::Controller>(
        m->config, robot::Vision::from_config(m->config), rs.behaviour, rs.dca, models,
        model.localisation_map(), rs.localisation);
    members.push_back(std::move(m));
    parts.push_back(std::move(p));
  }
  const auto devices = std::make_shared<FleetDevices>(c, members);
  for (std::size_t i = 0; i < members.size(); ++i) {
    FleetMember& m = *members[i];
    robot::Controller* controller = parts[i]->controller.get();
    parts[i]->devices = devices;
    m.device = devices->devices[i];
    m.step = controller_step(*controller);
    m.finish = [controller](double end_s) { return controller->finish(end_s); };
    m.collisions = [d = devices.get(), i] { return d->collisions(i); };
    m.contacts = [d = devices.get(), i] {
      std::vector<FleetContact> out;
      if (d->sim)
        for (const sim::Contact& contact : d->sim->collisions(i))
          out.push_back({contact.stamp_s, contact.object});
      return out;
    };
    m.set_view = [controller](const dca::McavTable* view) { controller->set_view(view); };
    m.parts = parts[i];
  }
  return members;
}

/// Every device activated, and deactivated however the run ends.
struct ActiveFleet {
  std::vector<robot::Device*>& devices;
  explicit ActiveFleet(std::vector<robot::Device*>& d) : devices(d) {
    for (robot::Device* device : devices) device->activate();
  }
  ~ActiveFleet() {
    for (robot::Device* device : devices) device->deactivate();
  }
  ActiveFleet(const ActiveFleet&) = delete;
  ActiveFleet& operator=(const ActiveFleet&) = delete;
};

/// The fleet's files beside the robots' folders, written as the run goes.
struct FleetFiles {
  ScoreFile fleet;
  CoverageFile coverage;
  /// The floor any robot's true body passed over (run.done's coverage_area).
  analysis::AreaTracker area;
  FleetFiles(const RunModel& model, const config::Config& c, const fs::path& dir)
      : fleet(c, model.theory(c), model.truth_epochs(c), dir / kFleetFpfn),
        coverage(model.theory(c), dir / kFleetCoverage),
        area(analysis::make_world(c.scenario), c.robot.body,
             {.cell_m = c.analysis.truth_grid_mm / 1000.0}) {}
};

class FleetLoop {
 public:
  FleetLoop(const RunModel& model, const config::Config& c, const fs::path& dir,
            const RunSeeds& seeds, std::vector<std::unique_ptr<FleetMember>> members)
      : c_(c),
        dir_(dir),
        files_(model, c, dir),
        exchange_(c.patrol, members.size(), radio_seed(seeds)),
        members_(std::move(members)) {
    // Each controller goes where its merged view (its own and what it learnt,
    // as of the cycle before) knows least (route coverage).
    for (std::size_t i = 0; i < members_.size(); ++i)
      if (members_[i]->set_view) members_[i]->set_view(&exchange_.merged(i));
  }

  void run(std::uint64_t cycles, const RunHooks& hooks);
  RunSummary finish(const RunSeeds& seeds, const RunModel& model);
  void abandon(const std::string& what) noexcept;

 private:
  void cycle(double& t_s);
  void lose(std::size_t i, const std::string& what) noexcept;
  /// contacts.csv: every robot's contacts, in time order (a pair's appears under both).
  std::string contacts_csv() const;
  /// dir/name: the robots' robot_file (fpfn.csv, fpfn_merged.csv) pooled.
  void write_pooled(const char* name, const char* robot_file) const;
  void score(double t_s, std::size_t i, const std::vector<dca::Presentation>& made);

  const config::Config& c_;
  fs::path dir_;
  FleetFiles files_;
  patrol::Exchange exchange_;
  std::vector<std::unique_ptr<FleetMember>> members_;
  std::vector<std::vector<dca::Presentation>> made_;
  std::vector<patrol::Position> positions_;
  double next_flush_s_{1.0};
};

void FleetLoop::score(double t_s, std::size_t i, const std::vector<dca::Presentation>& made) {
  FleetMember& m = *members_[i];
  for (const dca::Presentation& p : made) {
    m.merged->add(t_s, p.antigen, p.context == 1 ? 1 : 0, p.context == 1 ? 0 : 1, p.k);
    files_.fleet.add(t_s, p.antigen, p.context == 1 ? 1 : 0, p.context == 1 ? 0 : 1, p.k);
    files_.coverage.add(t_s, p.antigen);
  }
}

void FleetLoop::cycle(double& t_s) {
  const std::size_t n = members_.size();
  made_.assign(n, {});
  positions_.assign(n, {});
  std::vector<robot::DriveCommand> commands(n);
  for (std::size_t i = 0; i < n; ++i) {
    FleetMember& m = *members_[i];
    if (m.lost) continue;
    try {
      const robot::SensorFrame frame = m.device->read();
      const robot::CycleRecord record = m.step(frame);
      m.recorder->cycle(frame, record);
      t_s = std::max(t_s, frame.stamp_s);
      if (frame.true_pose)
        files_.area.add_path(i, frame.true_pose->x_m, frame.true_pose->y_m,
                             frame.true_pose->heading_deg);
      const config::Pose2 at =
          frame.true_pose.value_or(config::Pose2{record.est_x_m, record.est_y_m, 0});
      positions_[i] = {at.x_m, at.y_m};
      made_[i] = record.presentations;
      commands[i] = record.command;
    } catch (const std::exception& e) {
      lose(i, e.what());
    }
  }
  files_.fleet.advance(t_s);
  for (std::size_t i = 0; i < n; ++i) {
    members_[i]->merged->advance(t_s);
    score(t_s, i, made_[i]);
  }
  exchange_.cycle(t_s, positions_, made_);
  for (std::size_t i = 0; i < n; ++i)
    for (const patrol::Learnt& l : exchange_.learnt(i))
      members_[i]->merged->add(t_s, l.antigen, l.mature, l.semi, l.k_sum);
  for (std::size_t i = 0; i < n; ++i) {
    if (members_[i]->lost) continue;
    try {
      members_[i]->device->write(commands[i]);
    } catch (const std::exception& e) {
      lose(i, e.what());
    }
  }
  if (t_s >= next_flush_s_) {  // at least once a second of the run's time
    files_.fleet.flush();
    files_.coverage.flush();
    for (auto& m : members_) m->merged->flush();
    next_flush_s_ = std::floor(t_s) + 1.0;
  }
}

void FleetLoop::lose(std::size_t i, const std::string& what) noexcept {
  FleetMember& m = *members_[i];
  m.device->deactivate();  // the stop sequence, before anything else
  m.lost = what;
  m.recorder->abandon();
  write_error(m.dir, what, m.recorder->recording(), run_cycles(m.config));
}

void FleetLoop::run(std::uint64_t cycles, const RunHooks& hooks) {
  std::vector<robot::Device*> devices;
  for (const auto& m : members_) devices.push_back(m->device);
  ActiveFleet active(devices);
  double t_s = 0, next_second_s = 1.0;
  for (std::uint64_t k = 0; k < cycles; ++k) {
    if (hooks.stop_requested && hooks.stop_requested())
      throw RunStopped(
          fmt::format("stopped by a signal at {:.1f} s, after {} of {} cycles", t_s, k, cycles));
    cycle(t_s);
    if (std::all_of(members_.begin(), members_.end(), [](const auto& m) { return m->lost; }))
      throw std::runtime_error("every robot of the fleet was lost");
    if (hooks.on_second && t_s + 1e-9 >= next_second_s) {
      hooks.on_second(t_s);
      next_second_s += 1.0;
    }
  }
}

std::vector<std::string> robot_files(std::size_t i, const fs::path& dir) {
  std::vector<std::string> out;
  const RunDone done = read_run_done(dir / kRunDoneFile);
  for (const auto& [name, digest] : done.files)
    out.push_back((robot_folder(i) / name).generic_string());
  out.push_back((robot_folder(i) / kRunDoneFile).generic_string());
  return out;
}

RunSummary FleetLoop::finish(const RunSeeds& seeds, const RunModel& model) {
  const double end_s = c_.experiment.duration_s;
  RunSummary summary;
  std::vector<std::string> files{"config.yaml",  kFleetFpfn, kOwnFpfn, kMergedFpfn,
                                 kFleetCoverage, kContacts,  kRadio};
  for (std::size_t i = 0; i < members_.size(); ++i) {
    FleetMember& m = *members_[i];
    if (m.lost) continue;
    const std::vector<dca::Presentation> last = m.finish(end_s);
    m.recorder->final_presentations(last);
    score(end_s, i, last);
    const int collisions = m.collisions();
    Recording recording = m.recorder->finish(collisions);
    const RunSummary own = mark_run(m.dir, model.theory(m.config), m.config, recording, collisions,
                                    m.seeds, m.ground_truth, false);
    summary.cycles = std::max(summary.cycles, own.cycles);
    summary.presentations += own.presentations;
    summary.collisions += own.collisions;
    m.merged->commit(end_s);
  }
  files_.fleet.commit(end_s);
  files_.coverage.commit(end_s);
  write_pooled(kOwnFpfn, "fpfn.csv");
  write_pooled(kMergedFpfn, "fpfn_merged.csv");
  write_file_atomic(dir_ / kContacts, contacts_csv());
  patrol::write_radio_csv(dir_ / kRadio, exchange_.rows());
  std::string lost;
  for (const auto& m : members_)
    if (m->lost) lost += fmt::format("{}{}: {}", lost.empty() ? "" : "; ", m->name, *m->lost);
  if (!lost.empty()) throw std::runtime_error("robots lost: " + lost);
  for (std::size_t i = 0; i < members_.size(); ++i) {
    for (std::string& f : robot_files(i, members_[i]->dir)) files.push_back(std::move(f));
    files.insert(files.end() - 1, (robot_folder(i) / "fpfn_merged.csv").generic_string());
  }
  summary.antigen_types = files_.fleet.mcav().entries().size();
  if (files_.fleet.last()) {
    summary.final_fp_rate = files_.fleet.last()->fp_rate;
    summary.final_fn_rate = files_.fleet.last()->fn_rate;
  }
  RunDone done;
  done.cycles = summary.cycles;
  done.presentations = summary.presentations;
  done.antigen_types = summary.antigen_types;
  done.collisions = summary.collisions;
  done.ground_truth = members_.front()->ground_truth;
  done.final_fp_rate = summary.final_fp_rate;
  done.final_fn_rate = summary.final_fn_rate;
  done.seeds = {seeds.world, seeds.behaviour, seeds.dca};
  std::vector<std::uint64_t> presented;
  for (const auto& [antigen, entry] : files_.fleet.mcav().entries()) presented.push_back(antigen);
  done.coverage =
      done_coverage({done.ground_truth ? std::optional(files_.area.result()) : std::nullopt,
                     analysis::antigen_coverage(presented, model.theory(c_))});
  const patrol::RadioCounts& r = exchange_.totals();
  done.fleet = DoneFleet{
      {members_.size(), std::string(schema::choice_name(config::kSharings, c_.patrol.sharing)),
       std::string(schema::choice_name(config::kRoutes, c_.patrol.route))},
      {r.sent, r.lost, r.out_of_range, r.delivered, r.bytes},
      files_.coverage.time_to_90_s()};
  write_run_marker(dir_, kRunDoneFile,
                   "# a complete fleet run: every file below, its robots' folders included\n",
                   std::move(done), files);
  return summary;
}

std::string FleetLoop::contacts_csv() const {
  struct Row {
    double t_s;
    std::size_t robot;
    std::string object;
  };
  std::vector<Row> rows;
  for (std::size_t i = 0; i < members_.size(); ++i)
    if (members_[i]->contacts)
      for (FleetContact& c : members_[i]->contacts())
        rows.push_back({c.t_s, i, std::move(c.object)});
  std::sort(rows.begin(), rows.end(), [](const Row& a, const Row& b) {
    return std::tie(a.t_s, a.robot, a.object) < std::tie(b.t_s, b.robot, b.object);
  });
  std::string out = std::string(kContactsHeader) + "\n";
  for (const Row& r : rows)
    out += format_fixed(r.t_s, 3) + "," + members_[r.robot]->name + "," + r.object + "\n";
  return out;
}

void FleetLoop::write_pooled(const char* name, const char* robot_file) const {
  std::vector<std::vector<analysis::FpfnRow>> rows;
  for (const auto& m : members_)
    if (!m->lost) rows.push_back(analysis::read_fpfn(m->dir / robot_file));
  write_file_atomic(dir_ / name, analysis::fpfn_csv(pooled_rows(rows)));
}

void FleetLoop::abandon(const std::string& what) noexcept {
  for (auto& m : members_) {
    if (m->lost) continue;
    m->recorder->abandon();
    m->merged->discard();
    write_error(m->dir, what, m->recorder->recording(), run_cycles(m->config));
  }
  files_.fleet.discard();
  files_.coverage.discard();
}

}  // namespace

RunSummary run_fleet_members(const RunModel& model, const config::Config& c, const fs::path& dir,
                             const RunSeeds& seeds,
                             std::vector<std::unique_ptr<FleetMember>> members,
                             std::uint64_t cycles, const RunHooks& hooks) {
  FleetLoop loop(model, c, dir, seeds, std::move(members));
  try {
    loop.run(cycles, hooks);
  } catch (const std::exception& e) {
    loop.abandon(e.what());
    if (hooks.on_loop_end) hooks.on_loop_end();
    throw;
  }
  if (hooks.on_loop_end) hooks.on_loop_end();
  return loop.finish(seeds, model);
}

RunSummary run_fleet(const RunModel& model, const config::Config& c, const RunKey& key,
                     const fs::path& dir, const RunOptions& options, const RunHooks& hooks) {
  if (options.record_sensors || options.record_camera)
    throw InputError("--record-sensors and --record-camera are for one robot, not a fleet");
  const RunSeeds seeds = options.seeds ? *options.seeds : run_seeds(c, key);
  return run_fleet_members(model, c, dir, seeds, robot_members(model, c, key, dir, seeds),
                           run_cycles(c), hooks);
}

}  // namespace dcabot::experiment
