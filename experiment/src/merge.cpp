// merge(): the sweep-level results from the complete run folders only.
#include <fmt/format.h>

#include <optional>

#include "dcabot/analysis/aggregate.hpp"
#include "dcabot/analysis/plot.hpp"
#include "dcabot/common/error.hpp"
#include "dcabot/common/files.hpp"
#include "dcabot/config/load.hpp"
#include "dcabot/experiment/model.hpp"
#include "dcabot/experiment/sweep.hpp"

namespace dcabot::experiment {
namespace fs = std::filesystem;

config::Config sweep_base(const config::Config& config);

namespace {

/// The sweep's configuration, rebuilt from the first complete run folder.
config::Config base_from_runs(const fs::path& dir) {
  for (const auto& folder : analysis::find_run_folders(dir)) {
    if (!verify_run(folder.dir)) continue;
    const fs::path file = folder.dir / "config.yaml";
    return sweep_base(config::parse_config(read_file(file), file.string(), folder.dir));
  }
  throw InputError(fmt::format("{}: no complete run folders (M###/runN/{}) to merge", dir.string(),
                               kRunDoneFile));
}

/// Why a run folder cannot be merged, or "" when it can.
std::string merge_problem(const fs::path& run_dir, const config::Config& base, int median) {
  if (!fs::exists(run_dir)) return "missing";
  if (const RunCheck check = verify_run(run_dir); !check) return check.problem;
  if (read_file(run_dir / "config.yaml") != config::to_yaml(run_config(base, median)))
    return "config.yaml: made with a different configuration";
  return {};
}

/// The runs of the sweep whose folders verify; the others go to `missing`, named in `log`.
std::vector<RunKey> complete_runs(const fs::path& dir, const config::Config& base,
                                  std::vector<RunKey>& missing, std::ostream& log) {
  std::vector<RunKey> complete;
  for (const RunKey& key : run_list(base)) {
    const std::string problem = merge_problem(dir / run_folder(key), base, key.median);
    if (problem.empty()) {
      complete.push_back(key);
      continue;
    }
    missing.push_back(key);
    log << fmt::format("merge: {}: {}\n", run_folder(key).generic_string(),
                       problem == "missing" ? problem : problem + ": refused");
  }
  return complete;
}

std::vector<analysis::MedianSeries> series_of(const fs::path& dir,
                                              const std::vector<RunKey>& complete,
                                              const char* fpfn_file) {
  std::vector<analysis::MedianSeries> series;
  for (const RunKey& key : complete) {
    const fs::path file = dir / run_folder(key) / fpfn_file;
    if (series.empty() || series.back().median != key.median) series.push_back({key.median, {}});
    if (fs::is_regular_file(file))
      series.back().runs.push_back({key.run, analysis::read_fpfn(file)});
  }
  return series;
}

}  // namespace

MergeResult merge(const fs::path& dir, bool figures, std::ostream& log, const RunModel* model) {
  std::optional<RunModel> own;  // no vision: merge sees no image
  if (!model) own.emplace(base_from_runs(dir), ModelOptions{.vision = false});
  const RunModel& m = model ? *model : *own;
  const config::Config& base = m.config();
  MergeResult result;
  write_file_atomic(dir / "config.yaml", config::to_yaml(base));
  write_file_atomic(dir / "truth.csv", analysis::theory_csv(m.theory()));
  const std::vector<RunKey> complete = complete_runs(dir, base, result.missing, log);
  for (const bool truepose : {false, true}) {
    const auto series = series_of(dir, complete, truepose ? "fpfn_truepose.csv" : "fpfn.csv");
    const std::string suffix = truepose ? "_truepose" : "";
    write_file_atomic(dir / fmt::format("fpfn_by_median{}.csv", suffix),
                      analysis::fpfn_by_median_csv(series));
    write_file_atomic(dir / fmt::format("summary{}.csv", suffix), analysis::summary_csv(series));
  }
  if (figures) analysis::plot_sweep(dir);
  log << fmt::format("merge: {} of {} runs complete; results in {}\n",
                     run_list(base).size() - result.missing.size(), run_list(base).size(),
                     dir.string());
  return result;
}

}  // namespace dcabot::experiment
