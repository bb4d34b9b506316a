#pragma once
// One robot of a fleet run (fleet_run.hpp), whatever steps it: a simulated or
// real device and a Controller (a run), or its recorded stream and a bare
// classifier (a stream replay). Its recorder and merged score write its
// folder; the fleet loop calls device->read(), step, and device->write().
#include <cstdint>
#include <filesystem>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "dcabot/config/spec.hpp"
#include "dcabot/dca/dca.hpp"
#include "dcabot/dca/mcav.hpp"
#include "dcabot/record/recorder.hpp"
#include "dcabot/run/fleet_score.hpp"
#include "dcabot/run/run_loop.hpp"
#include "dcabot/stream/cycle_stream.hpp"

namespace dcabot::experiment {

class RunModel;

/// The start of a contact between a robot and an obstacle or another robot.
struct FleetContact {
  double t_s{0};
  std::string object;  ///< the scenario object's name, or the other robot's
};

struct FleetMember {
  /// Makes `dir` an empty run folder holding `config`'s config.yaml and opens
  /// the recorder (stream header `header`) and fpfn_merged.csv there.
  FleetMember(const RunModel& model, config::Config config, const RunSeeds& seeds,
              const std::filesystem::path& dir, const StreamHeader& header);
  FleetMember(const FleetMember&) = delete;
  FleetMember& operator=(const FleetMember&) = delete;

  std::string name;
  config::Config config;  ///< the robot's (robot_config): referred to by the parts below
  RunSeeds seeds;
  std::filesystem::path dir;
  bool ground_truth{false};
  std::unique_ptr<Recorder> recorder;
  std::unique_ptr<ScoreFile> merged;  ///< fpfn_merged.csv: own and learnt presentations

  // What steps it, set by whoever builds the member.
  robot::Device* device{nullptr};
  CycleStep step;
  /// The classifier's last presentations at the end of the run (flush_at_end).
  std::function<std::vector<dca::Presentation>(double end_s)> finish;
  std::function<int()> collisions;  ///< its collisions so far
  /// Its contacts so far (a real robot's: none known), for contacts.csv.
  std::function<std::vector<FleetContact>()> contacts;
  /// Where the controller reads what the fleet knows (patrol.route coverage:
  /// its merged view); null for a stream replay, whose path is recorded.
  std::function<void(const dca::McavTable*)> set_view;
  std::shared_ptr<void> parts;  ///< what device, step and finish use (kept alive here)

  std::optional<std::string> lost;  ///< why its link failed (a real robot), if it did
};

}  // namespace dcabot::experiment
