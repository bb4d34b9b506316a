#pragma once
// The theoretical model through time: one TheoreticalModel per epoch of
// constant truth (config::epoch_starts: the scenario's events, and every
// analysis.truth_epoch_s while an object moves), each of the scenario as it
// stands in the middle of its epoch (config::epoch_sample_s). Computed once
// per RunModel, never per run. A scenario without events has one epoch.
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "dcabot/analysis/theory.hpp"
#include "dcabot/config/spec.hpp"

namespace dcabot::analysis {

struct TruthEpochs {
  std::vector<double> start_s;           ///< ascending; start_s[0] = 0
  std::vector<TheoreticalModel> models;  ///< one per start
  /// The epoch that holds t_s (the last start at or before it; 0 before the first).
  std::size_t epoch_at(double t_s) const;
  /// The theoretical MCAV of a type at t_s (0 for a type outside the model).
  double mcav_at(double t_s, std::uint64_t antigen) const;
};

/// The epochs of `scenario` up to duration_s, each model's classes at
/// analysis.mcav_threshold.
TruthEpochs compute_truth_epochs(const config::ScenarioSpec& scenario,
                                 const config::AntigenSpec& antigen,
                                 const config::AnalysisSpec& analysis, double duration_s,
                                 const TheoryOptions& options = {});

/// truth_epochs.csv: `epoch,start_s,end_s,sample_s,types,anomalous`, one row
/// per epoch (end_s: the next start, or duration_s; sample_s: the time its
/// scenario is taken at; types and anomalous: its model's counts).
std::string truth_epochs_csv(const TruthEpochs& epochs, double duration_s);

/// What an event changes in the truth: the types whose theoretical class
/// differs from the one they had just before it, at some epoch from the
/// event up to the next later event time, each with the first class it
/// changes to (true: anomalous).
struct EventTruth {
  double t_s{0};
  std::vector<std::pair<std::uint64_t, bool>> affected;  ///< by antigen id
};

/// One per scenario event, in list order. An event at t = 0 changes nothing
/// (there is no truth before it).
std::vector<EventTruth> event_truths(const config::ScenarioSpec& scenario,
                                     const TruthEpochs& epochs);

}  // namespace dcabot::analysis
