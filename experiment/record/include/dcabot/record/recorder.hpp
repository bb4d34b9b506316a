#pragma once
// Records and scores a run as it goes: each cycle's (frame, record) from the
// run loop becomes a row of signals.csv and trajectory.csv, a record of
// stream.bin, and its presentations rows of presentations.csv; the
// presentations go straight into the scorer (analysis::FpfnScorer), whose
// report times (analysis::ReportClock) give the rows of fpfn.csv (and of
// fpfn_truepose.csv with ground truth) and the MCAVs that changed in mcav.csv,
// read from the scorer's one MCAV table. Files are NAME.part until finish()
// (or abandon()) renames them, and are flushed at least once a second of run
// time. Memory is O(antigen types + antigen in the tissue), whatever the
// duration, plus the coverage raster of the pen (two bytes per truth-grid
// cell). It also keeps what the run covered: the cells the true body passed
// over and the distinct antigen presented (the MCAV table's types).
#include <cstdint>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <unordered_map>
#include <vector>

#include "dcabot/analysis/coverage.hpp"
#include "dcabot/analysis/fpfn.hpp"
#include "dcabot/analysis/theory.hpp"
#include "dcabot/config/spec.hpp"
#include "dcabot/record/localisation_log.hpp"
#include "dcabot/robot/controller.hpp"
#include "dcabot/robot_io/device.hpp"
#include "dcabot/stream/cycle_stream.hpp"
#include "dcabot/stream/part_file.hpp"

namespace dcabot::experiment {

inline constexpr const char* kSignalsHeader =
    "t_s,pamp,danger,safe,v_mps,omega_radps,copies,antigen,true_antigen,behaviour";
inline constexpr const char* kMcavHeader = "t_s,antigen,mcav,presentations";
/// mcav.csv of a dDCA run (classifier.kind ddca, or dca with dca.variant
/// deterministic): each row's K-alpha too, over the same presentations as its
/// MCAV (so far, or the segment's).
inline constexpr const char* kMcavKAlphaHeader = "t_s,antigen,mcav,presentations,k_alpha";

/// Whether the run's classifier is the dDCA (mcav.csv has k_alpha).
bool deterministic_dca(const config::Config& config);

/// The files a recorder writes, in the order run.done lists them.
inline constexpr const char* kRecordedFiles[] = {"signals.csv", "trajectory.csv",
                                                 "presentations.csv", "mcav.csv", kStreamFile};

/// Counts of what was recorded.
struct Recording {
  std::uint64_t cycles{0};
  std::uint64_t presentations{0};
  std::uint64_t antigen_types{0};  ///< distinct antigen presented (the robot's)
  double last_t_s{0};              ///< time of the last cycle recorded
  std::string device;              ///< run.done's device lines (device_lines), or ""
  /// Localisation errors (localisation.csv written): a localiser other than
  /// dead reckoning, and ground truth.
  std::optional<LocalisationErrors> localisation;
  /// The free floor cells the true body passed over (analysis::AreaTracker
  /// over trajectory.csv's true pose); none without ground truth (a real
  /// robot: its trajectory.csv's "true" pose is the dead-reckoned one).
  std::optional<analysis::AreaCoverage> area;
  std::vector<std::uint64_t> presented_types;  ///< distinct robot antigen presented, ascending
  std::optional<analysis::FpfnRow> score;      ///< fpfn.csv's last row (none: no report time)
};

class Recorder {
 public:
  /// Opens the files in `dir` (which exists) as NAME.part and writes their
  /// headers; the stream's header is `header` (its ground_truth says whether
  /// frames carry the simulator's pose, and so whether fpfn_truepose.csv is
  /// written). Scores against `theory` with analysis.mcav_threshold and
  /// analysis.report_period_s up to experiment.duration_s. `config` and
  /// `theory` must outlive the recorder.
  /// With scenario events, `epochs` and `events` (RunModel's, outliving the
  /// recorder) score each presentation against the truth of its time and give
  /// events.csv; analysis.window segment scores per analysis.segment_s.
  Recorder(const config::Config& config, const std::filesystem::path& dir,
           const StreamHeader& header, const analysis::TheoreticalModel& theory,
           const analysis::TruthEpochs* epochs = nullptr,
           const std::vector<analysis::EventTruth>* events = nullptr);
  /// Abandons the files if neither finish() nor abandon() was called.
  ~Recorder();
  Recorder(const Recorder&) = delete;
  Recorder& operator=(const Recorder&) = delete;

  /// One classified cycle, the same whether a Controller (run) or a bare
  /// Classifier (replay) made it; the true pose comes from the frame (none on
  /// a real robot: the dead-reckoned pose stands in).
  void cycle(const robot::SensorFrame& frame, const robot::CycleRecord& record);
  /// The DCA's presentations at the end of the run (flush_at_end).
  void final_presentations(const std::vector<dca::Presentation>& presentations);
  /// Every file flushed and renamed, stream.bin with its end block, the
  /// score's rows up to the configured duration (`partial`: up to the last
  /// recorded cycle, for a replay of a run cut short).
  Recording finish(int collisions, bool partial = false);
  /// After an error or a stop: what was recorded, flushed and renamed, and
  /// stream.bin without its end block (so it reads as cut short); no fpfn
  /// file (`dcabot replay --partial` scores the part). Never throws.
  void abandon() noexcept;
  const Recording& recording() const { return recording_; }

 private:
  /// A copy's true antigen and how many copies of its cycle are still in the tissue.
  struct InTissue {
    std::uint64_t true_antigen{0};
    std::uint64_t copies{0};
  };
  void add_presentations(const std::vector<dca::Presentation>& presentations);
  /// A report time of the robot's score: its fpfn.csv row and mcav.csv's changes.
  void report(const analysis::FpfnRow& row);
  void flush();

  const config::Config& config_;
  std::filesystem::path dir_;
  PartFile signals_, trajectory_, presentations_, mcav_, fpfn_;
  std::optional<PartFile> fpfn_true_;  ///< with ground truth
  CycleStreamWriter stream_;
  bool estimate_;                                   ///< trajectory.csv and stream.bin carry est_*
  bool k_alpha_;                                    ///< mcav.csv carries k_alpha (dDCA)
  std::optional<LocalisationLog> localisation_;     ///< with estimate_ and ground truth
  std::string row_;                                 ///< reused row buffer
  analysis::FpfnScorer score_;                      ///< the robot's antigen: fpfn.csv, mcav.csv
  std::optional<analysis::FpfnScorer> score_true_;  ///< the true pose's: fpfn_truepose.csv
  std::vector<std::uint64_t> changed_;              ///< antigen presented since the last report
  std::unordered_map<std::uint64_t, InTissue> in_tissue_;  ///< by cycle (the copies' origin)
  std::optional<analysis::AreaTracker> area_;              ///< with ground truth
  double next_flush_s_{1.0};
  Recording recording_;
  bool closed_{false};
};

/// The header of a run's stream (everything but the collision count).
StreamHeader stream_header(const config::Config& config, const RunKey& key, const RunSeeds& seeds,
                           bool ground_truth);

/// Control cycles in a run of the configuration's duration.
std::uint64_t run_cycles(const config::Config& config);

}  // namespace dcabot::experiment
