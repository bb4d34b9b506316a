#pragma once
// FP/FN over time (the paper's Figure 4). At each report time t, every antigen
// type presented up to t is classified by its MCAV over the presentations up to
// t (anomalous iff MCAV > threshold) and compared with its class in the
// theoretical model. Types absent from the model (squares outside the arena,
// reached by dead-reckoning drift) are theoretically normal.
//
// A rate whose denominator is empty is undefined: std::nullopt in code, an
// empty field in a CSV, and the word "undefined" in text (rate_text).
#include <cstdint>
#include <filesystem>
#include <functional>
#include <limits>
#include <map>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "dcabot/analysis/epochs.hpp"
#include "dcabot/analysis/run_files.hpp"
#include "dcabot/analysis/theory.hpp"
#include "dcabot/dca/mcav.hpp"

namespace dcabot::analysis {

inline constexpr std::string_view kFpfnHeader =
    "t_s,fp_rate,fn_rate,tp,fp,tn,fn,types_seen,presentations";

struct FpfnRow {
  double t_s{0};                  ///< report time, s
  std::optional<double> fp_rate;  ///< FP / (FP + TN); none when FP + TN = 0
  std::optional<double> fn_rate;  ///< FN / (FN + TP); none when FN + TP = 0
  std::uint64_t tp{0}, fp{0}, tn{0}, fn{0};
  std::uint64_t types_seen{0};     ///< distinct antigen types presented so far
  std::uint64_t presentations{0};  ///< presentations so far
};

/// A rate for people: `decimals` fixed decimals, or "undefined".
std::string rate_text(const std::optional<double>& rate, int decimals);

/// The report times of analysis.report_period_s, k * period_s for k = 1, 2, ...:
/// the one clock of fpfn.csv and mcav.csv. A presentation at t_s counts for
/// report time t when t_s <= t (+1e-9 s for rounding).
class ReportClock {
 public:
  /// std::invalid_argument unless period_s > 0.
  explicit ReportClock(double period_s);
  /// The next report time.
  double next_s() const { return static_cast<double>(next_) * period_s_; }
  /// 1 for the first report time, and so on.
  long next_index() const { return next_; }
  /// True when a presentation at t_s comes after the next report time.
  bool passed(double t_s) const;
  void advance() { ++next_; }
  /// The number of report times at or before end_s.
  long reports_until(double end_s) const;

 private:
  double period_s_;
  long next_{1};
};

/// Confusion counts kept up to date one presentation at a time, over the one
/// MCAV table (dca::McavTable) of the presentations counted. With truth
/// epochs, a type's theoretical class is that of the mean of the theoretical
/// MCAVs of the epochs its presentations fell in: each presentation is scored
/// against the epoch of its time (one epoch: the class of `theory`).
class FpfnTracker {
 public:
  FpfnTracker(const TheoreticalModel& theory, double mcav_threshold,
              const TruthEpochs* epochs = nullptr);
  /// `k`: the dDCA's k of the presenting cell, for the table's K-alpha (0 otherwise).
  void add(std::uint64_t antigen, int context, double t_s = 0, double k = 0);
  FpfnRow row(double t_s) const;
  const dca::McavTable& mcav() const { return mcav_; }

 private:
  /// The confusion-matrix count (TP, FN, FP or TN) of a theoretical and a predicted class.
  std::uint64_t& confusion_count(bool theory_anomalous, bool predicted_anomalous);
  /// The type's theoretical class before and after this presentation at t_s.
  std::pair<bool, bool> theory_class(std::uint64_t antigen, double t_s);

  const TheoreticalModel* theory_;
  double threshold_;
  const TruthEpochs* epochs_;  ///< null, or more than one epoch
  struct Truth {
    double mcav_sum{0};
    bool anomalous{false};
  };
  std::map<std::uint64_t, Truth> truth_;  ///< with epochs: per type
  dca::McavTable mcav_;
  std::uint64_t tp_{0}, fp_{0}, tn_{0}, fn_{0}, presentations_{0};
};

/// An event's detection in one run: the first report (a segment's end, or a
/// report time of the cumulative measure) after the event at which some type
/// the event changed, presented since the event (and, by a segment, in it),
/// is classified as its new class, having been classified otherwise (or not
/// at all) at the last report before the event: a type already taken for
/// anomalous before an intruder came is no detection of it.
struct EventLatency {
  std::size_t types_affected{0};
  std::optional<double> detected_s;  ///< that report's time; none: never (or nothing changed)
  std::size_t types_detected{0};     ///< the types classified as their new class then
};

/// What the score reads beyond the theory; the defaults are the paper's measure.
struct ScoreOptions {
  /// The truth through time (null: `theory` throughout; one epoch counts as null).
  const TruthEpochs* epochs{nullptr};
  /// true: each report scores only the presentations since the previous one
  /// (analysis.window: segment; the report period is then analysis.segment_s).
  bool segment{false};
  /// The scenario's events, for their detection latency (null: none).
  const std::vector<EventTruth>* events{nullptr};
};

/// FP/FN rows of the report times (ReportClock) up to duration_s, from
/// presentations fed in non-decreasing time order. Each row goes to `on_row`
/// as soon as it is known (before the first presentation later than its
/// time), so memory is O(antigen types) whatever the duration.
class FpfnScorer {
 public:
  using RowSink = std::function<void(const FpfnRow&)>;
  /// std::invalid_argument unless period_s > 0.
  FpfnScorer(const TheoreticalModel& theory, double mcav_threshold, double period_s,
             double duration_s, RowSink on_row, ScoreOptions options = {});
  /// Emits the rows of the report times before t_s (a cycle at t_s began).
  void advance(double t_s);
  /// std::invalid_argument when t_s is before the previous presentation's.
  /// `k`: the dDCA's k of the presenting cell (dca::Presentation::k), for K-alpha.
  void add(double t_s, std::uint64_t antigen, int context, double k = 0);
  /// Emits the rows of the report times up to end_s (at most duration_s) not emitted yet.
  void finish(double end_s = std::numeric_limits<double>::infinity());
  /// The MCAV table of every presentation added.
  const dca::McavTable& mcav() const { return options_.segment ? all_ : tracker_.mcav(); }
  /// The MCAV table the rows are scored over: the segment's so far, or mcav().
  const dca::McavTable& window_mcav() const { return tracker_.mcav(); }
  /// One per event of ScoreOptions::events.
  const std::vector<EventLatency>& latencies() const { return latencies_; }

 private:
  void report();  ///< the row of the next report time, its latencies, and the segment's reset

  const TheoreticalModel* theory_;
  double threshold_;
  ScoreOptions options_;
  FpfnTracker tracker_;
  dca::McavTable all_;  ///< segment: every presentation
  std::vector<EventLatency> latencies_;
  std::map<std::uint64_t, double> last_presented_s_;  ///< with events: the affected types
  /// Per event, its affected types classified anomalous at the last report before it.
  std::vector<std::vector<bool>> anomalous_before_;
  ReportClock clock_;
  long reports_;
  double last_t_s_{-1e300};
  RowSink on_row_;
};

enum class AntigenSource {
  robot,      ///< the robot's dead-reckoned antigen: the paper's measure
  true_pose,  ///< the antigen of the true pose when the copy entered
};

/// FpfnScorer over a list of presentations.
std::vector<FpfnRow> compute_fpfn(std::span<const PresentationRecord> presentations,
                                  AntigenSource source, const TheoreticalModel& theory,
                                  double mcav_threshold, double period_s, double duration_s,
                                  ScoreOptions options = {});

inline constexpr std::string_view kEventsHeader =
    "event,t_s,action,object,types_affected,latency_s,types_detected";

/// events.csv: one row per scenario event (its index, time, action and
/// object), the antigen types it changed, and its detection latency (the
/// report's time minus the event's, 3 decimals; empty: not detected).
std::string events_csv(const config::ScenarioSpec& scenario,
                       std::span<const EventLatency> latencies);

/// One row of events.csv as read back (the study's latency summary).
struct EventRow {
  std::size_t event{0};  ///< index in the scenario's events
  double t_s{0};
  std::string action, object;
  std::size_t types_affected{0};
  std::optional<double> latency_s;  ///< none: not detected
  std::size_t types_detected{0};
};

/// InputError (`name:line: ...`) unless the header is kEventsHeader, each row has
/// its 7 fields and the events are numbered 0, 1, ... in order.
std::vector<EventRow> parse_events(std::string_view text, const std::string& name);
std::vector<EventRow> read_events(const std::filesystem::path& file);

/// Rates with 6 decimals, t_s with 3; empty field for an undefined rate.
void append_fpfn_row(std::string& out, const FpfnRow& row);
std::string fpfn_csv(std::span<const FpfnRow> rows);
std::vector<FpfnRow> parse_fpfn(std::string_view text, const std::string& name);
std::vector<FpfnRow> read_fpfn(const std::filesystem::path& file);

}  // namespace dcabot::analysis
