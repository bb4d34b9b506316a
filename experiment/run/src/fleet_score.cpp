#include "dcabot/run/fleet_score.hpp"

#include <fmt/format.h>

#include <cmath>
#include <stdexcept>

#include "dcabot/common/files.hpp"

namespace dcabot::experiment {

ScoreFile::ScoreFile(const config::Config& c, const analysis::TheoreticalModel& theory,
                     const analysis::TruthEpochs* epochs, const std::filesystem::path& file)
    : file_(file),
      scorer_(theory, c.analysis.mcav_threshold,
              c.analysis.window == config::Window::segment ? c.analysis.segment_s
                                                           : c.analysis.report_period_s,
              c.experiment.duration_s,
              [this](const analysis::FpfnRow& r) {
                row_.clear();
                analysis::append_fpfn_row(row_, r);
                file_.append(row_);
                last_ = r;
              },
              {.epochs = epochs, .segment = c.analysis.window == config::Window::segment}) {
  file_.append(std::string(analysis::kFpfnHeader) + "\n");
}

void ScoreFile::add(double t_s, std::uint64_t antigen, std::uint64_t mature, std::uint64_t semi,
                    double k_sum) {
  const std::uint64_t n = mature + semi;
  for (std::uint64_t i = 0; i < n; ++i)  // k spread evenly: the table's K-alpha sums them back
    scorer_.add(t_s, antigen, i < mature ? 1 : 0, k_sum / static_cast<double>(n));
}

void ScoreFile::commit(double end_s) {
  scorer_.finish(end_s);
  file_.commit();
}

std::vector<analysis::FpfnRow> pooled_rows(
    const std::vector<std::vector<analysis::FpfnRow>>& robots) {
  std::vector<analysis::FpfnRow> out;
  if (robots.empty()) return out;
  for (std::size_t k = 0; k < robots.front().size(); ++k) {
    analysis::FpfnRow sum;
    sum.t_s = robots.front()[k].t_s;
    for (const auto& rows : robots) {
      if (rows.size() != robots.front().size() || std::abs(rows[k].t_s - sum.t_s) > 1e-9)
        throw std::invalid_argument("pooled_rows: the robots' report times differ");
      sum.tp += rows[k].tp;
      sum.fp += rows[k].fp;
      sum.tn += rows[k].tn;
      sum.fn += rows[k].fn;
      sum.types_seen += rows[k].types_seen;
      sum.presentations += rows[k].presentations;
    }
    if (sum.fp + sum.tn > 0) sum.fp_rate = double(sum.fp) / double(sum.fp + sum.tn);
    if (sum.fn + sum.tp > 0) sum.fn_rate = double(sum.fn) / double(sum.fn + sum.tp);
    out.push_back(sum);
  }
  return out;
}

CoverageFile::CoverageFile(const analysis::TheoreticalModel& theory,
                           const std::filesystem::path& file)
    : theory_(theory), model_types_(theory.entries.size()), file_(file) {
  for (const auto& e : theory.entries) anomalous_types_ += e.anomalous ? 1 : 0;
  file_.append(std::string(kFleetCoverageHeader) + "\n");
}

void CoverageFile::advance(double t_s) {
  while (t_s > next_s_ + 1e-9) {
    row(next_s_);
    next_s_ += 1.0;
  }
}

void CoverageFile::add(double t_s, std::uint64_t antigen) {
  advance(t_s);
  const analysis::TheoreticalEntry* entry = theory_.find(antigen);
  if (!entry || !presented_.insert(antigen).second) return;  // outside the model, or known
  anomalous_presented_ += entry->anomalous ? 1 : 0;
}

void CoverageFile::row(double t_s) {
  const auto share = [](std::size_t part, std::size_t whole) {
    return whole == 0 ? std::string() : format_fixed(double(part) / double(whole), 6);
  };
  if (!time_to_90_s_ && anomalous_types_ > 0 && 10 * anomalous_presented_ >= 9 * anomalous_types_)
    time_to_90_s_ = t_s;
  file_.append(fmt::format("{},{},{},{},{}\n", format_fixed(t_s, 3), presented_.size(),
                           share(presented_.size(), model_types_), anomalous_presented_,
                           share(anomalous_presented_, anomalous_types_)));
}

void CoverageFile::commit(double end_s) {
  advance(end_s + 1e-6);
  file_.commit();
}

}  // namespace dcabot::experiment
