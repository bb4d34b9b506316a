#include "dcabot/analysis/aggregate.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <map>
#include <optional>

#include "dcabot/common/error.hpp"
#include "dcabot/common/files.hpp"

namespace dcabot::analysis {
namespace {

using Rate = std::optional<double>;
using RateOf = Rate (*)(const FpfnRow&);

Rate fp_of(const FpfnRow& r) { return r.fp_rate; }
Rate fn_of(const FpfnRow& r) { return r.fn_rate; }

std::string field(const Rate& v) { return v ? format_fixed(*v, 6) : std::string(); }

// Report times keyed in milliseconds so runs line up despite decimal rounding.
long long time_key(double t_s) { return std::llround(t_s * 1000.0); }

// "M030" -> 30, "run2" -> 2; nullopt for any other name.
std::optional<int> indexed_name(const std::string& name, std::string_view prefix) {
  if (name.size() <= prefix.size() || name.compare(0, prefix.size(), prefix) != 0) return {};
  int value = 0;
  const char* first = name.data() + prefix.size();
  const char* last = name.data() + name.size();
  const auto [ptr, ec] = std::from_chars(first, last, value);
  if (ec != std::errc() || ptr != last || *first == '-' || *first == '+') return {};
  return value;
}

Rate mean(const std::vector<double>& values) {
  if (values.empty()) return std::nullopt;
  double sum = 0;
  for (double v : values) sum += v;
  return sum / static_cast<double>(values.size());
}

Rate sample_sd(const std::vector<double>& values) {
  if (values.size() < 2) return std::nullopt;
  const double m = *mean(values);
  double squares = 0;
  for (double v : values) squares += (v - m) * (v - m);
  return std::sqrt(squares / static_cast<double>(values.size() - 1));
}

// mean,sd,min,max of the defined values.
std::string stats_fields(const std::vector<double>& values) {
  Rate lo, hi;
  if (!values.empty()) {
    lo = *std::min_element(values.begin(), values.end());
    hi = *std::max_element(values.begin(), values.end());
  }
  return field(mean(values)) + ',' + field(sample_sd(values)) + ',' + field(lo) + ',' + field(hi);
}

Rate final_rate(const RunSeries& run, RateOf of) {
  return run.rows.empty() ? std::nullopt : of(run.rows.back());
}

Rate time_averaged_rate(const RunSeries& run, RateOf of) {
  std::vector<double> values;
  for (const auto& r : run.rows) {
    if (const Rate v = of(r)) values.push_back(*v);
  }
  return mean(values);
}

std::vector<double> over_runs(const MedianSeries& m, Rate (*per_run)(const RunSeries&, RateOf),
                              RateOf of) {
  std::vector<double> values;
  for (const auto& run : m.runs) {
    if (const Rate v = per_run(run, of)) values.push_back(*v);
  }
  return values;
}

int max_run_index(std::span<const MedianSeries> medians) {
  int max_run = -1;
  for (const auto& m : medians) {
    for (const auto& run : m.runs) max_run = std::max(max_run, run.run);
  }
  return max_run;
}

}  // namespace

std::string median_folder(int median) {
  std::string digits = std::to_string(median);
  if (digits.size() < 3) digits.insert(0, 3 - digits.size(), '0');
  return "M" + digits;
}

std::vector<RunFolder> find_run_folders(const std::filesystem::path& sweep_dir) {
  namespace fs = std::filesystem;
  if (!fs::is_directory(sweep_dir)) throw InputError(sweep_dir.string() + ": not a folder");
  std::vector<RunFolder> out;
  for (const auto& median_entry : fs::directory_iterator(sweep_dir)) {
    const auto median = indexed_name(median_entry.path().filename().string(), "M");
    if (!median || !median_entry.is_directory()) continue;
    for (const auto& run_entry : fs::directory_iterator(median_entry.path())) {
      const auto run = indexed_name(run_entry.path().filename().string(), "run");
      if (run && run_entry.is_directory()) out.push_back({*median, *run, run_entry.path()});
    }
  }
  std::sort(out.begin(), out.end(), [](const RunFolder& a, const RunFolder& b) {
    return a.median != b.median ? a.median < b.median : a.run < b.run;
  });
  return out;
}

std::vector<MedianSeries> load_sweep_series(const std::filesystem::path& sweep_dir,
                                            std::string_view fpfn_file) {
  std::vector<MedianSeries> out;
  for (const auto& folder : find_run_folders(sweep_dir)) {
    auto file = folder.dir / fpfn_file;
    // A fleet run's curves: its robots' merged views pooled, and its union (the true pose's place).
    if (!std::filesystem::is_regular_file(file) &&
        std::filesystem::is_regular_file(folder.dir / "fleet_fpfn.csv"))
      file = folder.dir / (fpfn_file == "fpfn.csv" ? "merged_fpfn.csv" : "fleet_fpfn.csv");
    if (!std::filesystem::is_regular_file(file)) continue;
    if (out.empty() || out.back().median != folder.median) out.push_back({folder.median, {}});
    out.back().runs.push_back({folder.run, read_fpfn(file)});
  }
  return out;
}

std::string fpfn_by_median_csv(std::span<const MedianSeries> medians) {
  const int max_run = max_run_index(medians);
  std::string out = "t_s,median,mean_fp_rate,mean_fn_rate";
  for (int r = 0; r <= max_run; ++r) {
    out += ",run" + std::to_string(r) + "_fp_rate,run" + std::to_string(r) + "_fn_rate";
  }
  out += '\n';
  for (const auto& m : medians) {
    // per time key: the row of each run index present at that time
    std::map<long long, std::map<int, const FpfnRow*>> by_time;
    for (const auto& run : m.runs) {
      for (const auto& row : run.rows) by_time[time_key(row.t_s)][run.run] = &row;
    }
    for (const auto& [key, runs] : by_time) {
      std::vector<double> fps, fns;
      std::string per_run;
      for (int r = 0; r <= max_run; ++r) {
        const auto it = runs.find(r);
        const FpfnRow* row = it == runs.end() ? nullptr : it->second;
        const Rate fp = row ? row->fp_rate : std::nullopt;
        const Rate fn = row ? row->fn_rate : std::nullopt;
        if (fp) fps.push_back(*fp);
        if (fn) fns.push_back(*fn);
        per_run += ',' + field(fp) + ',' + field(fn);
      }
      out += format_fixed(static_cast<double>(key) / 1000.0, 3) + ',' + std::to_string(m.median) +
             ',' + field(mean(fps)) + ',' + field(mean(fns)) + per_run + '\n';
    }
  }
  return out;
}

std::string summary_csv(std::span<const MedianSeries> medians) {
  std::string out = "median,runs";
  for (const char* what : {"final_fp", "final_fn", "avg_fp", "avg_fn"}) {
    for (const char* stat : {"_mean", "_sd", "_min", "_max"}) out += std::string(",") + what + stat;
  }
  out += '\n';
  for (const auto& m : medians) {
    out += std::to_string(m.median) + ',' + std::to_string(m.runs.size());
    out += ',' + stats_fields(over_runs(m, final_rate, fp_of));
    out += ',' + stats_fields(over_runs(m, final_rate, fn_of));
    out += ',' + stats_fields(over_runs(m, time_averaged_rate, fp_of));
    out += ',' + stats_fields(over_runs(m, time_averaged_rate, fn_of));
    out += '\n';
  }
  return out;
}

bool fleet_sweep(const std::filesystem::path& sweep_dir) {
  const auto folders = find_run_folders(sweep_dir);
  return !folders.empty() &&
         std::filesystem::is_regular_file(folders.front().dir / "fleet_fpfn.csv");
}

void write_aggregates(const std::filesystem::path& sweep_dir) {
  const char* other = fleet_sweep(sweep_dir) ? "_fleet" : "_truepose";
  for (const auto& [input, suffix] :
       {std::pair{"fpfn.csv", ""}, std::pair{"fpfn_truepose.csv", other}}) {
    const auto series = load_sweep_series(sweep_dir, input);
    write_file_atomic(sweep_dir / ("fpfn_by_median" + std::string(suffix) + ".csv"),
                      fpfn_by_median_csv(series));
    write_file_atomic(sweep_dir / ("summary" + std::string(suffix) + ".csv"), summary_csv(series));
  }
}

}  // namespace dcabot::analysis
