// A run folder's identity: its stream header against config.yaml, and both
// (with run.done's seeds) against the run the folder stands for.
#include "dcabot/tools/run_identity.hpp"

#include <fmt/format.h>

#include <cmath>
#include <cstdint>

#include "dcabot/common/error.hpp"
#include "dcabot/common/files.hpp"
#include "dcabot/config/fleet.hpp"
#include "dcabot/record/run_done_file.hpp"
#include "dcabot/run/fleet_run.hpp"
#include "dcabot/tools/train.hpp"

namespace dcabot::experiment {
namespace fs = std::filesystem;

namespace {

[[noreturn]] void contradicts(const std::string& file, const std::string& field,
                              const std::string& why) {
  throw InputError(located(file, 0, 0, "stream header: " + field, why));
}

template <typename T>
void expect(const std::string& file, const char* field, const T& got, const T& want,
            const char* from) {
  if (!(got == want)) contradicts(file, field, fmt::format("{}, but {} gives {}", got, from, want));
}

/// The world and behaviour seeds follow from experiment.seed and the run
/// index: an evaluation run's (run_seeds) or a training run's (training_seeds;
/// dcabot train). With independent pairing they also depend on the median the
/// run was simulated at, which a replay at another median does not record:
/// then any median of the schema's range (1..99999) will do.
void check_seeds(const StreamHeader& h, const config::Config& c, const std::string& file) {
  const auto is = [&](const RunSeeds& s) {
    return h.seeds.world == s.world && h.seeds.behaviour == s.behaviour;
  };
  // A fleet's robot (fleet_run.hpp) has its own seeds, derived from the run's.
  const auto is_run_or_robot = [&](const RunSeeds& s) {
    if (is(s)) return true;
    for (std::size_t robot = 0; robot < kMaxFleetRobots; ++robot)
      if (is(robot_seeds(s, robot))) return true;
    return false;
  };
  const RunSeeds run = run_seeds(c, h.key);
  if (is_run_or_robot(run) || is(training_seeds(c, h.key.run))) return;
  if (c.sweep.pairing == config::Pairing::independent)
    for (int median = 0; median <= 99999; ++median)
      if (is_run_or_robot(run_seeds(c, {median, h.key.run}))) return;
  contradicts(file, "run",
              fmt::format("{} (median {}), but seed_world {} and seed_behaviour {} are not that "
                          "run's (experiment.seed {} gives {} and {})",
                          h.key.run, h.key.median, h.seeds.world, h.seeds.behaviour,
                          c.experiment.seed, run.world, run.behaviour));
}

}  // namespace

void check_stream_header(const StreamHeader& h, const config::Config& c, const std::string& file) {
  const bool sim = c.device == config::DeviceKind::sim;
  expect(file, "source", h.source, std::string(sim ? "sim" : "p3dx"), "config.yaml's device");
  expect(file, "scenario", h.scenario, c.scenario.name, "config.yaml's scenario.name");
  expect(file, "config_hash", h.config_hash, stream_config_hash(c, ReplayLevel::stream),
         "config.yaml");
  if (!h.sensors_hash.empty())
    expect(file, "sensors_hash", h.sensors_hash, stream_config_hash(c, ReplayLevel::sensors),
           "config.yaml");
  expect(file, "experiment_seed", h.experiment_seed, c.experiment.seed,
         "config.yaml's experiment.seed");
  expect(file, "median", h.key.median, static_cast<int>(std::lround(c.dca.migration_median)),
         "config.yaml's dca.migration.median");
  const double period_s = 1.0 / c.robot.controller.rate_hz;
  if (std::abs(h.period_s - period_s) > 1e-9 * period_s)
    contradicts(file, "period_s",
                fmt::format("{}, but robot.controller.rate_hz gives {}", h.period_s, period_s));
  // A simulator always knows the true pose; a real robot never does.
  expect(file, "ground_truth", h.ground_truth, sim, "config.yaml's device");
  expect(file, "estimate", h.estimate,
         c.robot.localisation.method != config::LocalisationMethod::dead_reckoning,
         "config.yaml's robot.localisation.method");
  check_seeds(h, c, file);
}

namespace {

std::string identity_problem(const fs::path& dir, const config::Config& c, const RunKey& key,
                             const RunSeeds& want) {
  const fs::path stream = dir / kStreamFile;
  const StreamHeader h = CycleStreamReader(stream).header();
  check_stream_header(h, c, stream.string());
  const std::string folder = (dir.parent_path().filename() / dir.filename()).generic_string();
  if (h.key.run != key.run)
    return fmt::format(
        "{}: stream header: run: {}, but this folder ({}) is run {}: a copy of "
        "another run?",
        stream.string(), h.key.run, folder, key.run);
  if (h.seeds.world != want.world || h.seeds.behaviour != want.behaviour || h.seeds.dca != want.dca)
    return fmt::format(
        "{}: stream header: seed_world, seed_behaviour, seed_dca: {}, {}, {}, but run {} of "
        "median {} has {}, {}, {}",
        stream.string(), h.seeds.world, h.seeds.behaviour, h.seeds.dca, key.run, key.median,
        want.world, want.behaviour, want.dca);
  const fs::path done_file = dir / kRunDoneFile;
  const RunDone done = read_run_done(done_file);
  const auto seeds_text = [](std::uint64_t world, std::uint64_t behaviour, std::uint64_t dca) {
    return fmt::format("{{world: {}, behaviour: {}, dca: {}}}", world, behaviour, dca);
  };
  const DoneSeeds& s = done.seeds;
  if (s.world != h.seeds.world || s.behaviour != h.seeds.behaviour || s.dca != h.seeds.dca)
    return fmt::format("{}: seeds: {}, but {} was recorded with {}", done_file.string(),
                       seeds_text(s.world, s.behaviour, s.dca), kStreamFile,
                       seeds_text(h.seeds.world, h.seeds.behaviour, h.seeds.dca));
  if (done.ground_truth != h.ground_truth)
    return fmt::format("{}: ground_truth: {}, but {}'s header says {}", done_file.string(),
                       done.ground_truth, kStreamFile, h.ground_truth);
  return {};
}

}  // namespace

std::string run_identity_problem(const fs::path& dir, const config::Config& c, const RunKey& key) {
  try {
    if (!is_fleet(c)) return identity_problem(dir, c, key, run_seeds(c, key));
    const std::vector<config::FleetRobot> robots = config::fleet_robots(c);
    for (std::size_t i = 0; i < robots.size(); ++i)
      if (std::string problem =
              identity_problem(dir / robot_folder(i), config::robot_config(c, robots[i]), key,
                               robot_seeds(run_seeds(c, key), i));
          !problem.empty())
        return problem;
    return {};
  } catch (const std::exception& e) {
    return e.what();
  }
}

}  // namespace dcabot::experiment
