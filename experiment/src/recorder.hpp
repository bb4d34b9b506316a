#pragma once
// Collects a run's per-cycle records and writes the run folder's files.
#include <filesystem>
#include <string>
#include <vector>

#include "dcabot/analysis/run_files.hpp"
#include "dcabot/analysis/truth.hpp"
#include "dcabot/config/spec.hpp"
#include "dcabot/dca/mcav.hpp"
#include "dcabot/experiment/run.hpp"
#include "dcabot/robot/controller.hpp"

namespace dcabot::experiment {

inline constexpr const char* kSignalsHeader =
    "t_s,pamp,danger,safe,v_mps,omega_radps,copies,antigen,true_antigen,behaviour";
inline constexpr const char* kMcavHeader = "t_s,antigen,mcav,presentations";

class Recorder {
 public:
  /// Without ground truth (a real robot) the "true" columns repeat the
  /// dead-reckoned ones and fpfn_truepose.csv is not written.
  Recorder(const config::Config& config, bool ground_truth);

  void cycle(const robot::CycleRecord& record, const config::Pose2* true_pose);
  void mcav_snapshot(double t_s, const dca::McavTable& table);
  void final_presentations(const std::vector<dca::Presentation>& presentations);

  /// Writes every file but run.done; returns the summary of what was written.
  RunSummary write(const std::filesystem::path& dir, const analysis::TruthTable& truth,
                   const std::string& config_yaml) const;
  std::string done_text(const RunSummary& summary, const RunSeeds& seeds) const;

 private:
  void add_presentations(const std::vector<dca::Presentation>& presentations);

  config::Config config_;
  bool ground_truth_;
  std::string signals_;
  std::string mcav_;
  std::vector<analysis::TrajectoryRecord> trajectory_;
  std::vector<analysis::PresentationRecord> presentations_;
  std::vector<std::uint64_t> true_antigen_by_cycle_;
};

}  // namespace dcabot::experiment
