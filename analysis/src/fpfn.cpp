#include "dcabot/analysis/fpfn.hpp"

#include <cmath>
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

// Walks the report times, feeding each presentation to the tracker before the
// first report time at or after it.
template <typename Item, typename Antigen>
std::vector<FpfnRow> sweep_reports(std::span<const Item> items, Antigen antigen_of,
                                   const TruthTable& truth, double threshold, double period_s,
                                   double duration_s) {
  if (!(period_s > 0)) throw std::invalid_argument("report period must be positive");
  FpfnTracker tracker(truth, threshold);
  const auto reports = static_cast<long>(std::floor(duration_s / period_s + 1e-9));
  std::vector<FpfnRow> rows;
  rows.reserve(static_cast<std::size_t>(std::max(0L, reports)));
  std::size_t next = 0;
  double last_t_s = -1e300;
  for (long k = 1; k <= reports; ++k) {
    const double t_s = static_cast<double>(k) * period_s;
    while (next < items.size() && items[next].t_s <= t_s + kTimeTolerance_s) {
      if (items[next].t_s < last_t_s)
        throw std::invalid_argument("presentations out of time order");
      last_t_s = items[next].t_s;
      tracker.add(antigen_of(items[next]), items[next].context);
      ++next;
    }
    rows.push_back(tracker.row(t_s));
  }
  return rows;
}

}  // namespace

FpfnTracker::FpfnTracker(const TruthTable& truth, double mcav_threshold)
    : truth_(&truth), threshold_(mcav_threshold) {}

std::uint64_t& FpfnTracker::cell(bool truth_anomalous, bool predicted_anomalous) {
  if (truth_anomalous) return predicted_anomalous ? tp_ : fn_;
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
    const TruthEntry* entry = truth_->find(antigen);
    state.truth_anomalous = entry != nullptr && entry->anomalous == 1;
  } else {
    --cell(state.truth_anomalous, predicted());
  }
  ++state.presentations;
  if (context == 1) ++state.mature;
  ++cell(state.truth_anomalous, predicted());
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

std::vector<FpfnRow> compute_fpfn(std::span<const PresentationRecord> presentations,
                                  AntigenSource source, const TruthTable& truth,
                                  double mcav_threshold, double period_s, double duration_s) {
  const bool use_true = source == AntigenSource::true_pose;
  return sweep_reports(
      presentations,
      [use_true](const PresentationRecord& p) { return use_true ? p.true_antigen : p.antigen; },
      truth, mcav_threshold, period_s, duration_s);
}

std::vector<FpfnRow> compute_fpfn(std::span<const dca::Presentation> presentations,
                                  const TruthTable& truth, double mcav_threshold, double period_s,
                                  double duration_s) {
  return sweep_reports(
      presentations, [](const dca::Presentation& p) { return p.antigen; }, truth, mcav_threshold,
      period_s, duration_s);
}

std::string fpfn_csv(std::span<const FpfnRow> rows) {
  auto opt = [](const std::optional<double>& v) { return v ? format_fixed(*v, 6) : std::string(); };
  std::string out(kFpfnHeader);
  out += '\n';
  for (const auto& r : rows) {
    out += format_fixed(r.t_s, 3) + ',' + opt(r.fp_rate) + ',' + opt(r.fn_rate) + ',' +
           std::to_string(r.tp) + ',' + std::to_string(r.fp) + ',' + std::to_string(r.tn) + ',' +
           std::to_string(r.fn) + ',' + std::to_string(r.types_seen) + ',' +
           std::to_string(r.presentations) + '\n';
  }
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

void write_run_fpfn(const std::filesystem::path& run_dir, const TruthTable& truth,
                    double mcav_threshold, double period_s, double duration_s) {
  const auto records = read_presentations(run_dir / "presentations.csv");
  const auto robot =
      compute_fpfn(records, AntigenSource::robot, truth, mcav_threshold, period_s, duration_s);
  const auto true_pose =
      compute_fpfn(records, AntigenSource::true_pose, truth, mcav_threshold, period_s, duration_s);
  write_file_atomic(run_dir / "fpfn.csv", fpfn_csv(robot));
  write_file_atomic(run_dir / "fpfn_truepose.csv", fpfn_csv(true_pose));
}

}  // namespace dcabot::analysis
