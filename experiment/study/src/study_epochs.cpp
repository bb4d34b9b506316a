// epochs.csv of a study whose scenario changes: FP and FN per truth epoch.
#include <fmt/format.h>

#include "dcabot/analysis/stats.hpp"
#include "dcabot/common/files.hpp"
#include "dcabot/config/timeline.hpp"
#include "study_results.hpp"

namespace dcabot::experiment {
namespace {

/// The mean of a run's defined rates over its reports in (from_s, to_s].
std::optional<double> epoch_mean(const std::vector<analysis::FpfnRow>& rows, double from_s,
                                 double to_s, bool fn) {
  constexpr double kTolS = 1e-9;
  double sum = 0;
  std::size_t n = 0;
  for (const auto& row : rows) {
    if (row.t_s <= from_s + kTolS || row.t_s > to_s + kTolS) continue;
    if (const auto v = fn ? row.fn_rate : row.fp_rate) sum += *v, ++n;
  }
  return n ? std::optional<double>(sum / static_cast<double>(n)) : std::nullopt;
}

}  // namespace

bool has_events(const Design& design) {
  for (const Cell& cell : design.cells)
    if (!cell.config.scenario.events.empty()) return true;
  return false;
}

std::string epoch_rates_table(const Design& design, const StudyResults& results, int source) {
  std::string out;
  for (const auto& f : design.factors) out += csv_field(f.key) + ",";
  out += "epoch,start_s,end_s,metric,n,undefined,mean,sd,ci_low,ci_high\n";
  for (std::size_t c = 0; c < design.cells.size(); ++c) {
    const config::Config& config = design.cells[c].config;
    const double duration_s = config.experiment.duration_s;
    const std::vector<double> starts =
        config::epoch_starts(config.scenario, config.analysis.truth_epoch_s, duration_s);
    std::string levels;
    for (const auto& level : design.cells[c].levels) levels += csv_field(level) + ",";
    for (std::size_t e = 0; e < starts.size(); ++e) {
      const double end_s = e + 1 < starts.size() ? starts[e + 1] : duration_s;
      for (const bool fn : {false, true}) {
        std::vector<std::optional<double>> values;  // one per complete run
        for (const analysis::RunSeries& run : results.cells[c].runs[source])
          values.push_back(epoch_mean(run.rows, starts[e], end_s, fn));
        const analysis::Summary s = analysis::summarise(values);
        out +=
            levels + fmt::format("{},{},{},{},{},{},{},{},{},{}\n", e, format_fixed(starts[e], 3),
                                 format_fixed(end_s, 3), fn ? "fn" : "fp", s.n, s.undefined,
                                 number(s.mean), number(s.sd),
                                 number(s.ci ? std::optional(s.ci->lower) : std::nullopt),
                                 number(s.ci ? std::optional(s.ci->upper) : std::nullopt));
      }
    }
  }
  return out;
}

}  // namespace dcabot::experiment
