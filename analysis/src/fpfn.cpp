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

FpfnTracker::FpfnTracker(const TheoreticalModel& theory, double mcav_threshold)
    : theory_(&theory), threshold_(mcav_threshold) {}

std::uint64_t& FpfnTracker::confusion_count(bool theory_anomalous, bool predicted_anomalous) {
  if (theory_anomalous) return predicted_anomalous ? tp_ : fn_;
  return predicted_anomalous ? fp_ : tn_;
}

void FpfnTracker::add(std::uint64_t antigen, int context) {
  ++presentations_;
  const TheoreticalEntry* entry = theory_->find(antigen);
  const bool theory_anomalous = entry != nullptr && entry->anomalous == 1;
  // The type moves from the cell of its MCAV before this presentation to the one after.
  if (const dca::McavEntry* before = mcav_.find(antigen))
    --confusion_count(theory_anomalous, before->mcav() > threshold_);
  ++confusion_count(theory_anomalous, mcav_.add(antigen, context).mcav() > threshold_);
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
                       double duration_s, RowSink on_row)
    : tracker_(theory, mcav_threshold),
      clock_(period_s),
      reports_(clock_.reports_until(duration_s)),
      on_row_(std::move(on_row)) {}

void FpfnScorer::advance(double t_s) {
  // Report time k comes before a presentation that is later than it.
  for (; clock_.next_index() <= reports_ && clock_.passed(t_s); clock_.advance())
    on_row_(tracker_.row(clock_.next_s()));
}

void FpfnScorer::add(double t_s, std::uint64_t antigen, int context) {
  if (t_s < last_t_s_) throw std::invalid_argument("presentations out of time order");
  last_t_s_ = t_s;
  advance(t_s);
  tracker_.add(antigen, context);
}

void FpfnScorer::finish(double end_s) {
  const long last =
      std::isfinite(end_s) ? std::min(reports_, clock_.reports_until(end_s)) : reports_;
  for (; clock_.next_index() <= last; clock_.advance()) on_row_(tracker_.row(clock_.next_s()));
}

std::vector<FpfnRow> compute_fpfn(std::span<const PresentationRecord> presentations,
                                  AntigenSource source, const TheoreticalModel& theory,
                                  double mcav_threshold, double period_s, double duration_s) {
  std::vector<FpfnRow> rows;
  FpfnScorer scorer(theory, mcav_threshold, period_s, duration_s,
                    [&rows](const FpfnRow& r) { rows.push_back(r); });
  const bool use_true = source == AntigenSource::true_pose;
  for (const PresentationRecord& p : presentations)
    scorer.add(p.t_s, use_true ? p.true_antigen : p.antigen, p.context);
  scorer.finish();
  return rows;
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
