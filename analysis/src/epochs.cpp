// The theoretical model per epoch, and what each event changes in it.
#include "dcabot/analysis/epochs.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <iterator>
#include <limits>
#include <map>

#include "dcabot/common/files.hpp"
#include "dcabot/config/timeline.hpp"

namespace dcabot::analysis {
namespace {

constexpr double kTimeTolS = 1e-9;

bool anomalous_in(const TheoreticalModel& m, std::uint64_t antigen) {
  const TheoreticalEntry* e = m.find(antigen);
  return e != nullptr && e->anomalous == 1;
}

}  // namespace

std::size_t TruthEpochs::epoch_at(double t_s) const {
  const auto it = std::upper_bound(start_s.begin(), start_s.end(), t_s + kTimeTolS);
  return it == start_s.begin() ? 0
                               : static_cast<std::size_t>(std::distance(start_s.begin(), it)) - 1;
}

double TruthEpochs::mcav_at(double t_s, std::uint64_t antigen) const {
  const TheoreticalEntry* e = models.at(epoch_at(t_s)).find(antigen);
  return e ? e->mcav : 0.0;
}

TruthEpochs compute_truth_epochs(const config::ScenarioSpec& scenario,
                                 const config::AntigenSpec& antigen,
                                 const config::AnalysisSpec& analysis, double duration_s,
                                 const TheoryOptions& options) {
  TruthEpochs out;
  out.start_s = config::epoch_starts(scenario, analysis.truth_epoch_s, duration_s);
  for (std::size_t i = 0; i < out.start_s.size(); ++i) {
    const double at_s = config::epoch_sample_s(out.start_s, i, duration_s);
    TheoreticalModel m =
        compute_theory(config::scenario_at(scenario, at_s), antigen, analysis, options);
    for (auto& e : m.entries) e.anomalous = e.mcav > analysis.mcav_threshold ? 1 : 0;
    out.models.push_back(std::move(m));
  }
  return out;
}

std::string truth_epochs_csv(const TruthEpochs& epochs, double duration_s) {
  std::string out = "epoch,start_s,end_s,sample_s,types,anomalous\n";
  for (std::size_t i = 0; i < epochs.models.size(); ++i) {
    const double end_s = i + 1 < epochs.start_s.size() ? epochs.start_s[i + 1] : duration_s;
    std::size_t anomalous = 0;
    for (const auto& e : epochs.models[i].entries) anomalous += e.anomalous == 1 ? 1 : 0;
    out += fmt::format("{},{},{},{},{},{}\n", i, format_fixed(epochs.start_s[i], 3),
                       format_fixed(end_s, 3),
                       format_fixed(config::epoch_sample_s(epochs.start_s, i, duration_s), 3),
                       epochs.models[i].entries.size(), anomalous);
  }
  return out;
}

std::vector<EventTruth> event_truths(const config::ScenarioSpec& scenario,
                                     const TruthEpochs& epochs) {
  std::vector<EventTruth> out;
  for (const config::EventSpec& event : scenario.events) {
    EventTruth truth{event.t_s, {}};
    out.push_back(truth);
    if (event.t_s <= kTimeTolS || epochs.models.empty()) continue;
    double next_s = std::numeric_limits<double>::infinity();
    for (const config::EventSpec& other : scenario.events)
      if (other.t_s > event.t_s + kTimeTolS) next_s = std::min(next_s, other.t_s);
    const TheoreticalModel& before = epochs.models[epochs.epoch_at(event.t_s - 1e-6)];
    std::map<std::uint64_t, bool> affected;
    for (std::size_t e = epochs.epoch_at(event.t_s);
         e < epochs.models.size() && epochs.start_s[e] < next_s - kTimeTolS; ++e) {
      const TheoreticalModel& now = epochs.models[e];
      auto consider = [&](std::uint64_t antigen) {
        const bool was = anomalous_in(before, antigen), is = anomalous_in(now, antigen);
        if (was != is) affected.emplace(antigen, is);  // the first change is kept
      };
      for (const TheoreticalEntry& x : now.entries) consider(x.antigen);
      for (const TheoreticalEntry& x : before.entries) consider(x.antigen);
    }
    out.back().affected.assign(affected.begin(), affected.end());
  }
  return out;
}

}  // namespace dcabot::analysis
