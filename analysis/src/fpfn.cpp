#include "dcabot/analysis/fpfn.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "csv.hpp"
#include "dcabot/common/error.hpp"
#include "dcabot/common/files.hpp"

namespace dcabot::analysis {
namespace {

constexpr double kTimeTolerance_s = 1e-9;

std::optional<double> rate(std::uint64_t numerator, std::uint64_t other) {
  if (numerator + other == 0) return std::nullopt;
  return static_cast<double>(numerator) / static_cast<double>(numerator + other);
}

std::string rate_field(const std::optional<double>& v) {
  return v ? format_fixed(*v, 6) : std::string();
}

}  // namespace

std::string rate_text(const std::optional<double>& rate, int decimals) {
  return rate ? format_fixed(*rate, decimals) : std::string("undefined");
}

ReportClock::ReportClock(double period_s) : period_s_(period_s) {
  if (!(period_s > 0)) throw std::invalid_argument("report period must be positive");
}

bool ReportClock::passed(double t_s) const { return t_s > next_s() + kTimeTolerance_s; }

long ReportClock::reports_until(double end_s) const {
  return static_cast<long>(std::floor(end_s / period_s_ + 1e-9));
}

FpfnTracker::FpfnTracker(const TheoreticalModel& theory, double mcav_threshold,
                         const TruthEpochs* epochs)
    : theory_(&theory),
      threshold_(mcav_threshold),
      epochs_(epochs && epochs->models.size() > 1 ? epochs : nullptr) {}

std::uint64_t& FpfnTracker::confusion_count(bool theory_anomalous, bool predicted_anomalous) {
  if (theory_anomalous) return predicted_anomalous ? tp_ : fn_;
  return predicted_anomalous ? fp_ : tn_;
}

std::pair<bool, bool> FpfnTracker::theory_class(std::uint64_t antigen, double t_s) {
  if (!epochs_) {
    const TheoreticalEntry* entry = theory_->find(antigen);
    const bool anomalous = entry != nullptr && entry->anomalous == 1;
    return {anomalous, anomalous};
  }
  Truth& truth = truth_[antigen];
  const bool before = truth.anomalous;
  truth.mcav_sum += epochs_->mcav_at(t_s, antigen);
  const dca::McavEntry* seen = mcav_.find(antigen);
  const double n = static_cast<double>(seen ? seen->presentations + 1 : 1);
  truth.anomalous = truth.mcav_sum / n > threshold_;
  return {before, truth.anomalous};
}

void FpfnTracker::add(std::uint64_t antigen, int context, double t_s, double k) {
  ++presentations_;
  const auto [theory_before, theory_after] = theory_class(antigen, t_s);
  // The type moves from the cell of its MCAV before this presentation to the one after.
  if (const dca::McavEntry* before = mcav_.find(antigen))
    --confusion_count(theory_before, before->mcav() > threshold_);
  ++confusion_count(theory_after, mcav_.add(antigen, context, k).mcav() > threshold_);
}

FpfnRow FpfnTracker::row(double t_s) const {
  FpfnRow r;
  r.t_s = t_s;
  r.tp = tp_;
  r.fp = fp_;
  r.tn = tn_;
  r.fn = fn_;
  r.fp_rate = rate(fp_, tn_);
  r.fn_rate = rate(fn_, tp_);
  r.types_seen = mcav_.entries().size();
  r.presentations = presentations_;
  return r;
}

FpfnScorer::FpfnScorer(const TheoreticalModel& theory, double mcav_threshold, double period_s,
                       double duration_s, RowSink on_row, ScoreOptions options)
    : theory_(&theory),
      threshold_(mcav_threshold),
      options_(options),
      tracker_(theory, mcav_threshold, options.epochs),
      clock_(period_s),
      reports_(clock_.reports_until(duration_s)),
      on_row_(std::move(on_row)) {
  if (!options_.events) return;
  for (const EventTruth& e : *options_.events) {
    latencies_.push_back({e.affected.size(), std::nullopt, 0});
    anomalous_before_.emplace_back(e.affected.size(), false);
    for (const auto& [antigen, anomalous] : e.affected) last_presented_s_.emplace(antigen, -1e300);
  }
}

void FpfnScorer::report() {
  const double t_s = clock_.next_s();
  on_row_(tracker_.row(t_s));
  for (std::size_t i = 0; i < latencies_.size(); ++i) {
    EventLatency& l = latencies_[i];
    const EventTruth& e = (*options_.events)[i];
    if (l.detected_s) continue;
    if (e.t_s >= t_s - kTimeTolerance_s) {  // a report before the event: what it showed
      for (std::size_t k = 0; k < e.affected.size(); ++k) {
        const dca::McavEntry* m = tracker_.mcav().find(e.affected[k].first);
        anomalous_before_[i][k] = m && m->mcav() > threshold_;
      }
      continue;
    }
    std::size_t detected = 0;
    for (std::size_t k = 0; k < e.affected.size(); ++k) {
      const auto& [antigen, anomalous] = e.affected[k];
      const dca::McavEntry* m = tracker_.mcav().find(antigen);
      if (m && last_presented_s_.at(antigen) > e.t_s && (m->mcav() > threshold_) == anomalous &&
          anomalous_before_[i][k] != anomalous)
        ++detected;
    }
    if (detected > 0) l.detected_s = t_s, l.types_detected = detected;
  }
  if (options_.segment) tracker_ = FpfnTracker(*theory_, threshold_, options_.epochs);
}

void FpfnScorer::advance(double t_s) {
  // Report time k comes before a presentation that is later than it.
  for (; clock_.next_index() <= reports_ && clock_.passed(t_s); clock_.advance()) report();
}

void FpfnScorer::add(double t_s, std::uint64_t antigen, int context, double k) {
  if (t_s < last_t_s_) throw std::invalid_argument("presentations out of time order");
  last_t_s_ = t_s;
  advance(t_s);
  tracker_.add(antigen, context, t_s, k);
  if (options_.segment) all_.add(antigen, context, k);
  if (const auto it = last_presented_s_.find(antigen); it != last_presented_s_.end())
    it->second = t_s;
}

void FpfnScorer::finish(double end_s) {
  const long last =
      std::isfinite(end_s) ? std::min(reports_, clock_.reports_until(end_s)) : reports_;
  for (; clock_.next_index() <= last; clock_.advance()) report();
}

std::vector<FpfnRow> compute_fpfn(std::span<const PresentationRecord> presentations,
                                  AntigenSource source, const TheoreticalModel& theory,
                                  double mcav_threshold, double period_s, double duration_s,
                                  ScoreOptions options) {
  std::vector<FpfnRow> rows;
  FpfnScorer scorer(
      theory, mcav_threshold, period_s, duration_s,
      [&rows](const FpfnRow& r) { rows.push_back(r); }, options);
  const bool use_true = source == AntigenSource::true_pose;
  for (const PresentationRecord& p : presentations)
    scorer.add(p.t_s, use_true ? p.true_antigen : p.antigen, p.context);
  scorer.finish();
  return rows;
}

std::string events_csv(const config::ScenarioSpec& scenario,
                       std::span<const EventLatency> latencies) {
  std::string out(kEventsHeader);
  out += '\n';
  for (std::size_t i = 0; i < scenario.events.size() && i < latencies.size(); ++i) {
    const config::EventSpec& e = scenario.events[i];
    const EventLatency& l = latencies[i];
    const std::string action(schema::choice_name(config::kEventActions, e.action));
    out += std::to_string(i) + ',' + format_fixed(e.t_s, 3) + ',' + action + ',' + e.object + ',' +
           std::to_string(l.types_affected) + ',' +
           (l.detected_s ? format_fixed(*l.detected_s - e.t_s, 3) : std::string()) + ',' +
           std::to_string(l.types_detected) + '\n';
  }
  return out;
}

std::vector<EventRow> parse_events(std::string_view text, const std::string& name) {
  csv::Reader reader(text, name, kEventsHeader);
  std::vector<EventRow> rows;
  while (reader.next()) {
    EventRow r;
    r.event = reader.unsigned_int(0);
    if (r.event != rows.size()) reader.fail("event: expected " + std::to_string(rows.size()));
    r.t_s = reader.number(1);
    r.action = reader.field(2);
    r.object = reader.field(3);
    r.types_affected = reader.unsigned_int(4);
    r.latency_s = reader.optional_number(5);
    r.types_detected = reader.unsigned_int(6);
    rows.push_back(std::move(r));
  }
  return rows;
}

std::vector<EventRow> read_events(const std::filesystem::path& file) {
  if (!std::filesystem::is_regular_file(file)) throw InputError(file.string() + ": no such file");
  return parse_events(read_file(file), file.string());
}

void append_fpfn_row(std::string& out, const FpfnRow& r) {
  out += format_fixed(r.t_s, 3) + ',' + rate_field(r.fp_rate) + ',' + rate_field(r.fn_rate) + ',' +
         std::to_string(r.tp) + ',' + std::to_string(r.fp) + ',' + std::to_string(r.tn) + ',' +
         std::to_string(r.fn) + ',' + std::to_string(r.types_seen) + ',' +
         std::to_string(r.presentations) + '\n';
}

std::string fpfn_csv(std::span<const FpfnRow> rows) {
  std::string out(kFpfnHeader);
  out += '\n';
  for (const auto& r : rows) append_fpfn_row(out, r);
  return out;
}

std::vector<FpfnRow> parse_fpfn(std::string_view text, const std::string& name) {
  csv::Reader reader(text, name, kFpfnHeader);
  std::vector<FpfnRow> rows;
  while (reader.next()) {
    FpfnRow r;
    r.t_s = reader.number(0);
    if (!rows.empty() && r.t_s <= rows.back().t_s) reader.fail("t_s must increase");
    r.fp_rate = reader.optional_number(1);
    r.fn_rate = reader.optional_number(2);
    r.tp = reader.unsigned_int(3);
    r.fp = reader.unsigned_int(4);
    r.tn = reader.unsigned_int(5);
    r.fn = reader.unsigned_int(6);
    r.types_seen = reader.unsigned_int(7);
    r.presentations = reader.unsigned_int(8);
    rows.push_back(r);
  }
  return rows;
}

std::vector<FpfnRow> read_fpfn(const std::filesystem::path& file) {
  if (!std::filesystem::is_regular_file(file)) throw InputError(file.string() + ": no such file");
  return parse_fpfn(read_file(file), file.string());
}

}  // namespace dcabot::analysis
