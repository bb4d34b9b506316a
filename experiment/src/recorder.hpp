#pragma once
// Collects a run's per-cycle records and writes the run folder's files.
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "dcabot/analysis/run_files.hpp"
#include "dcabot/analysis/truth.hpp"
#include "dcabot/config/spec.hpp"
#include "dcabot/dca/mcav.hpp"
#include "dcabot/experiment/run.hpp"
#include "dcabot/experiment/stream.hpp"
#include "dcabot/robot/controller.hpp"
#include "dcabot/robot_io/device.hpp"

namespace dcabot::experiment {

inline constexpr const char* kSignalsHeader =
    "t_s,pamp,danger,safe,v_mps,omega_radps,copies,antigen,true_antigen,behaviour";
inline constexpr const char* kMcavHeader = "t_s,antigen,mcav,presentations";

/// "MCAVs about once a second": a report falls due after the first cycle at or
/// after (first cycle's time + period), then on that grid; whole periods are
/// skipped when cycles are sparse, so reports stay on the grid.
class ReportClock {
 public:
  explicit ReportClock(double period_s);
  /// The cycle at t_s happened; true when a report falls due after it.
  bool tick(double t_s);

 private:
  double period_s_;
  std::optional<double> next_s_;
};

class Recorder {
 public:
  /// Without ground truth (a real robot) the "true" columns repeat the
  /// dead-reckoned ones and fpfn_truepose.csv is not written.
  Recorder(const config::Config& config, bool ground_truth);

  /// One classified cycle (its presentations made), the same whether a
  /// Controller (run) or a bare Classifier (replay) made it, with the frame's
  /// ground truth (none on a real robot).
  void cycle(const robot::CycleRecord& record, const std::optional<config::Pose2>& true_pose);
  void final_presentations(const std::vector<dca::Presentation>& presentations);

  /// Writes every file but run.done (stream.bin with `header`); returns the summary.
  RunSummary write(const std::filesystem::path& dir, const analysis::TruthTable& truth,
                   const std::string& config_yaml, const StreamHeader& header) const;
  std::string done_text(const RunSummary& summary, const RunSeeds& seeds) const;
  const std::vector<StreamRecord>& stream() const { return stream_; }

 private:
  void add_presentations(const std::vector<dca::Presentation>& presentations);
  void mcav_snapshot(double t_s);

  config::Config config_;
  bool ground_truth_;
  std::string signals_;
  std::string mcav_;
  std::vector<analysis::TrajectoryRecord> trajectory_;
  std::vector<analysis::PresentationRecord> presentations_;
  std::vector<std::uint64_t> true_antigen_by_cycle_;
  std::vector<StreamRecord> stream_;
  dca::McavTable mcav_table_;  ///< every presentation so far
  ReportClock report_clock_;
};

/// The header of a run's stream (everything but the collision count).
StreamHeader stream_header(const config::Config& config, const RunKey& key, const RunSeeds& seeds,
                           bool ground_truth);

/// The end both a run and a replay share: the DCA's final presentations, every
/// file, then run.done last.
RunSummary finish_run(Recorder& recorder, const std::vector<dca::Presentation>& final,
                      const std::filesystem::path& dir, const analysis::TruthTable& truth,
                      const std::string& config_yaml, const StreamHeader& header,
                      std::uint64_t cycles);

/// Control cycles in a run of the configuration's duration.
std::uint64_t run_cycles(const config::Config& config);

}  // namespace dcabot::experiment
