// Per-cell summaries and paired comparisons of a study (study_results.hpp).
#include "study_results.hpp"

#include <fmt/format.h>

#include "dcabot/analysis/stats.hpp"
#include "dcabot/common/files.hpp"
#include "dcabot/common/hash.hpp"
#include "dcabot/common/rng.hpp"
#include "study_claims.hpp"
#include "study_compare.hpp"
#include "study_latency.hpp"

namespace dcabot::experiment {
namespace fs = std::filesystem;

namespace {

using Rate = std::optional<double>;

Rate final_rate(const std::vector<analysis::FpfnRow>& rows, bool fn) {
  if (rows.empty()) return std::nullopt;
  return fn ? rows.back().fn_rate : rows.back().fp_rate;
}

Rate time_averaged(const std::vector<analysis::FpfnRow>& rows, bool fn) {
  double sum = 0;
  std::size_t n = 0;
  for (const auto& r : rows)
    if (const Rate v = fn ? r.fn_rate : r.fp_rate) sum += *v, ++n;
  return n ? Rate(sum / static_cast<double>(n)) : std::nullopt;
}

std::string summary_table(const Design& design, const StudyResults& results, int source) {
  std::string out;
  for (const auto& f : design.factors) out += csv_field(f.key) + ",";
  out += "runs";
  for (const char* m : kMetricNames)
    for (const char* s : {"_n", "_undefined", "_mean", "_sd", "_ci_low", "_ci_high"})
      out += std::string(",") + m + s;
  for (const char* m : kCoverageNames)
    for (const char* s : {"_mean", "_sd", "_ci_low", "_ci_high", "_min"})
      out += std::string(",") + m + s;
  out += '\n';
  for (std::size_t c = 0; c < design.cells.size(); ++c) {
    const CellResults& cell = results.cells[c];
    for (const auto& level : design.cells[c].levels) out += csv_field(level) + ",";
    const auto complete = std::count(cell.complete.begin(), cell.complete.end(), true);
    out += std::to_string(complete);
    for (std::size_t m = 0; m < kMetricNames.size(); ++m) {
      std::vector<Rate> present;  // the complete runs' values
      for (std::size_t r = 0; r < cell.complete.size(); ++r)
        if (cell.complete[r]) present.push_back(cell.values[source][m][r]);
      const analysis::Summary s = analysis::summarise(present);
      out += fmt::format(",{},{},{},{},{},{}", s.n, s.undefined, number(s.mean), number(s.sd),
                         number(s.ci ? Rate(s.ci->lower) : std::nullopt),
                         number(s.ci ? Rate(s.ci->upper) : std::nullopt));
    }
    for (const auto& metric : cell.coverage) {
      std::vector<Rate> present;
      Rate lowest;
      for (std::size_t r = 0; r < cell.complete.size(); ++r)
        if (cell.complete[r]) {
          present.push_back(metric[r]);
          if (metric[r] && (!lowest || *metric[r] < *lowest)) lowest = metric[r];
        }
      const analysis::Summary s = analysis::summarise(present);
      out += fmt::format(",{},{},{},{},{}", number(s.mean), number(s.sd),
                         number(s.ci ? Rate(s.ci->lower) : std::nullopt),
                         number(s.ci ? Rate(s.ci->upper) : std::nullopt), number(lowest));
    }
    out += '\n';
  }
  return out;
}

std::string comparisons_table(const std::vector<ComparisonRow>& rows) {
  std::string out =
      "factor,level_a,level_b,at,metric,pairs,unpaired,mean_difference,sd,ci_low,ci_high,p_value,"
      "p_method\n";
  for (const ComparisonRow& row : rows) {
    const analysis::PairedComparison& c = row.comparison;
    out += fmt::format("{},{},{},{},{},{},{},{},{},{},{},{},{}\n", csv_field(row.factor),
                       csv_field(row.level_a), csv_field(row.level_b), csv_field(row.at),
                       kMetricNames[row.metric], c.pairs, c.unpaired, number(c.difference.mean),
                       number(c.difference.sd),
                       number(c.difference.ci ? Rate(c.difference.ci->lower) : std::nullopt),
                       number(c.difference.ci ? Rate(c.difference.ci->upper) : std::nullopt),
                       number(c.result.p_value), p_method_name(c.result.method));
  }
  return out;
}

}  // namespace

std::string number(const std::optional<double>& v) { return v ? format_fixed(*v, 6) : ""; }

std::string csv_field(const std::string& text) {
  if (text.find_first_of(",\"\n") == std::string::npos) return text;
  std::string out = "\"";
  for (char c : text) out += c == '"' ? std::string("\"\"") : std::string(1, c);
  return out + "\"";
}

StudyResults collect_results(const fs::path& dir, const Design& design,
                             const std::vector<Job>& complete) {
  StudyResults out;
  out.cells.resize(design.cells.size());
  for (CellResults& cell : out.cells) {
    cell.complete.assign(static_cast<std::size_t>(design.runs), false);
    for (auto& metric : cell.coverage)
      metric.assign(static_cast<std::size_t>(design.runs), std::nullopt);
    cell.run_coverage.assign(static_cast<std::size_t>(design.runs), std::nullopt);
    cell.events.assign(static_cast<std::size_t>(design.runs), std::nullopt);
    for (auto& source : cell.values)
      for (auto& metric : source)
        metric.assign(static_cast<std::size_t>(design.runs), std::nullopt);
  }
  for (const Job& job : complete) {
    CellResults& cell = out.cells[job.cell];
    const auto r = static_cast<std::size_t>(job.run);
    cell.complete[r] = true;
    for (int source = 0; source < 2; ++source) {
      const fs::path file = dir / job_folder(design, job) / source_names(design, source).fpfn_file;
      if (!fs::is_regular_file(file)) continue;
      analysis::RunSeries series{job.run, analysis::read_fpfn(file)};
      auto& v = cell.values[source];
      v[final_fp][r] = final_rate(series.rows, false);
      v[final_fn][r] = final_rate(series.rows, true);
      v[avg_fp][r] = time_averaged(series.rows, false);
      v[avg_fn][r] = time_averaged(series.rows, true);
      cell.runs[source].push_back(std::move(series));
    }
    const fs::path events = dir / job_folder(design, job) / "events.csv";
    if (!design.cells[job.cell].config.scenario.events.empty() && fs::is_regular_file(events))
      cell.events[r] = analysis::read_events(events);
  }
  collect_coverage(dir, design, complete, out);
  return out;
}

void write_study_tables(const fs::path& dir, const Design& design, const StudyResults& results) {
  write_file_atomic(dir / "summary.csv", summary_table(design, results, 0));
  const std::string other = source_names(design, 1).suffix;
  write_file_atomic(dir / ("summary" + other + ".csv"), summary_table(design, results, 1));
  write_file_atomic(dir / "comparisons.csv", comparisons_table(compare_levels(design, results)));
  write_file_atomic(dir / "coverage.csv", coverage_table(design, results));
  write_file_atomic(dir / "claims.csv", claims_table(study_claims(design, results)));
  if (has_events(design)) {
    write_file_atomic(dir / "epochs.csv", epoch_rates_table(design, results, 0));
    write_file_atomic(dir / ("epochs" + other + ".csv"), epoch_rates_table(design, results, 1));
    write_file_atomic(dir / "latency.csv", latency_table(design, results));
  }
}

}  // namespace dcabot::experiment
