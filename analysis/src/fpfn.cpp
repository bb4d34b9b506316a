#include "dcabot/analysis/fpfn.hpp"

#include <cmath>
#include <fstream>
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

/// A CSV written a row at a time to NAME.tmp, renamed to NAME by commit().
class CsvFile {
 public:
  CsvFile(std::filesystem::path path, std::string_view header)
      : path_(std::move(path)), temp_(path_.string() + ".tmp"), out_(temp_, std::ios::binary) {
    if (!out_) throw std::runtime_error("cannot write " + temp_.string());
    out_ << header << '\n';
  }
  void row(const FpfnRow& r) {
    line_.clear();
    append_fpfn_row(line_, r);
    out_ << line_;
  }
  void commit() {
    out_.close();
    if (!out_) throw std::runtime_error("write failed: " + temp_.string());
    std::filesystem::rename(temp_, path_);
  }

 private:
  std::filesystem::path path_, temp_;
  std::ofstream out_;
  std::string line_;
};

}  // namespace

std::string rate_text(const std::optional<double>& rate, int decimals) {
  return rate ? format_fixed(*rate, decimals) : std::string("undefined");
}

FpfnTracker::FpfnTracker(const TheoreticalModel& theory, double mcav_threshold)
    : theory_(&theory), threshold_(mcav_threshold) {}

std::uint64_t& FpfnTracker::confusion_count(bool theory_anomalous, bool predicted_anomalous) {
  if (theory_anomalous) return predicted_anomalous ? tp_ : fn_;
  return predicted_anomalous ? fp_ : tn_;
}

void FpfnTracker::add(std::uint64_t antigen, int context) {
  ++presentations_;
  auto [it, inserted] = types_.try_emplace(antigen);
  TypeState& state = it->second;
  auto predicted = [&] {
    return static_cast<double>(state.mature) / static_cast<double>(state.presentations) >
           threshold_;
  };
  if (inserted) {
    const TheoreticalEntry* entry = theory_->find(antigen);
    state.theory_anomalous = entry != nullptr && entry->anomalous == 1;
  } else {
    --confusion_count(state.theory_anomalous, predicted());
  }
  ++state.presentations;
  if (context == 1) ++state.mature;
  ++confusion_count(state.theory_anomalous, predicted());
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
  r.types_seen = types_.size();
  r.presentations = presentations_;
  return r;
}

FpfnScorer::FpfnScorer(const TheoreticalModel& theory, double mcav_threshold, double period_s,
                       double duration_s, RowSink on_row)
    : tracker_(theory, mcav_threshold),
      period_s_(period_s),
      reports_(period_s > 0 ? static_cast<long>(std::floor(duration_s / period_s + 1e-9)) : 0),
      on_row_(std::move(on_row)) {
  if (!(period_s > 0)) throw std::invalid_argument("report period must be positive");
}

void FpfnScorer::emit_until(double t_s) {
  // Report time k comes before a presentation that is later than it.
  for (; next_report_ <= reports_; ++next_report_) {
    const double report_s = static_cast<double>(next_report_) * period_s_;
    if (t_s <= report_s + kTimeTolerance_s) return;
    on_row_(tracker_.row(report_s));
  }
}

void FpfnScorer::add(double t_s, std::uint64_t antigen, int context) {
  if (t_s < last_t_s_) throw std::invalid_argument("presentations out of time order");
  last_t_s_ = t_s;
  emit_until(t_s);
  if (next_report_ <= reports_) tracker_.add(antigen, context);  // else after the last report
}

void FpfnScorer::finish() { emit_until(std::numeric_limits<double>::infinity()); }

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

RunScore score_run(const std::filesystem::path& run_dir, const TheoreticalModel& theory,
                   const config::AnalysisSpec& analysis, double duration_s, bool true_pose) {
  RunScore score;
  CsvFile robot_file(run_dir / "fpfn.csv", kFpfnHeader);
  std::optional<CsvFile> true_file;
  if (true_pose) true_file.emplace(run_dir / "fpfn_truepose.csv", kFpfnHeader);
  FpfnScorer robot_scorer(theory, analysis.mcav_threshold, analysis.report_period_s, duration_s,
                          [&](const FpfnRow& r) {
                            robot_file.row(r);
                            score.robot = r;
                          });
  std::optional<FpfnScorer> true_scorer;
  if (true_pose)
    true_scorer.emplace(theory, analysis.mcav_threshold, analysis.report_period_s, duration_s,
                        [&](const FpfnRow& r) {
                          true_file->row(r);
                          score.true_pose = r;
                        });
  for_each_presentation(run_dir / "presentations.csv", [&](const PresentationRecord& p) {
    robot_scorer.add(p.t_s, p.antigen, p.context);
    if (true_scorer) true_scorer->add(p.t_s, p.true_antigen, p.context);
  });
  robot_scorer.finish();
  if (true_scorer) true_scorer->finish();
  robot_file.commit();
  if (true_file) true_file->commit();
  return score;
}

}  // namespace dcabot::analysis
