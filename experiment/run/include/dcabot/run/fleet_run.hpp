#pragma once
// A run of several robots in one world (the experiment file's `robots:`
// list): one controller, DCA and recorder per robot, each robot's folder
// robot0/, robot1/ ... holding a one-robot run's files, and beside them the
// fleet's: fleet_fpfn.csv (the union of every robot's presentations),
// fleet_coverage.csv, radio.csv (the sharing's messages per second), and
// run.done listing every file. Each robot's fpfn.csv scores its own
// presentations, fpfn_merged.csv its merged view (its own and what the
// radio delivered: patrol.sharing).
//
// One cycle: every robot reads its frame (the simulated world advances once
// for all), steps its controller and records; the radio delivers what is due
// and sends what the cycle made (a message is never delivered in the cycle
// it was sent, so the order robots are stepped in changes nothing); every
// robot writes its command. A real robot whose link fails is stopped and
// recorded as lost (error.txt in its folder); the others go on, and the run
// ends without run.done.
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <memory>
#include <vector>

#include "dcabot/config/spec.hpp"
#include "dcabot/record/run_done.hpp"
#include "dcabot/run/fleet_member.hpp"
#include "dcabot/run/run.hpp"

namespace dcabot::experiment {

class RunModel;

/// contacts.csv: one row per contact start of a robot (a robot-robot contact
/// appears under each of the two robots, naming the other).
inline constexpr const char* kContactsHeader = "t_s,robot,object";

/// The most robots a fleet has (config's robots: list).
inline constexpr std::size_t kMaxFleetRobots = 64;

/// True when `c` runs several robots (a robots: list).
bool is_fleet(const config::Config& c);

/// Robot i's seeds, derived from the run's: each robot its own world noise,
/// wander, DCA and localisation draws.
RunSeeds robot_seeds(const RunSeeds& run, std::size_t robot);

/// The radio's loss draws: its own generator, apart from every robot's.
std::uint64_t radio_seed(const RunSeeds& run);

/// "robot0": robot i's folder inside the run folder.
std::filesystem::path robot_folder(std::size_t robot);

/// The fleet run of `key` with configuration `c` into `dir` (run_one calls
/// it for a configuration with robots). Returns the fleet's summary: its
/// union's final rates, cycles per robot, presentations and collisions summed.
RunSummary run_fleet(const RunModel& model, const config::Config& c, const RunKey& key,
                     const std::filesystem::path& dir, const RunOptions& options,
                     const RunHooks& hooks);

/// The fleet loop over `members` (built by a run, or a stream replay, in
/// dir/robotN): `cycles` cycles, each member's last presentations and
/// run.done, then the fleet's files and run.done in `dir`, with the run's
/// `seeds` (the radio's derived from them). `c` is the fleet's configuration.
RunSummary run_fleet_members(const RunModel& model, const config::Config& c,
                             const std::filesystem::path& dir, const RunSeeds& seeds,
                             std::vector<std::unique_ptr<FleetMember>> members,
                             std::uint64_t cycles, const RunHooks& hooks = {});

}  // namespace dcabot::experiment
