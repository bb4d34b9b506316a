// merge(): the sweep-level results from the complete run folders only.
#include <fmt/format.h>

#include <algorithm>
#include <optional>
#include <set>

#include "dcabot/analysis/aggregate.hpp"
#include "dcabot/analysis/plot.hpp"
#include "dcabot/common/error.hpp"
#include "dcabot/common/files.hpp"
#include "dcabot/config/load.hpp"
#include "dcabot/record/own_files.hpp"
#include "dcabot/study/design.hpp"
#include "dcabot/study/sweep.hpp"
#include "dcabot/study/top_files.hpp"
#include "dcabot/tools/run_identity.hpp"
#include "study_results.hpp"

namespace dcabot::experiment {
namespace fs = std::filesystem;

config::Config sweep_base(const config::Config& config);

namespace {

/// The sweep's configuration: its config.yaml, or else the first complete run folder's.
config::Config sweep_config(const fs::path& dir) {
  if (fs::is_regular_file(dir / "config.yaml")) return config::load_config(dir / "config.yaml");
  for (const auto& folder : analysis::find_run_folders(dir)) {
    if (!verify_run(folder.dir)) continue;
    const fs::path file = folder.dir / "config.yaml";
    return sweep_base(config::parse_config(read_file(file), file.string(), folder.dir));
  }
  throw InputError(
      fmt::format("{}: no config.yaml and no complete run folders (M###/runN/{}) to merge",
                  dir.string(), kRunDoneFile));
}

/// Why a run folder cannot be merged, or "" when it can.
std::string merge_problem(const fs::path& dir, const fs::path& folder,
                          const std::string& config_yaml, const config::Config& config,
                          const RunKey& key) {
  try {
    refuse_links(dir, folder);  // a run read through a link is not this folder's
  } catch (const InputError& e) {
    return e.what();
  }
  const fs::path run_dir = dir / folder;
  if (!fs::exists(run_dir)) return "missing";
  if (const RunCheck check = verify_run(run_dir); !check) {
    if (check.malformed) throw InputError(run_dir.string() + "/" + check.problem);
    return check.problem;
  }
  if (read_file(run_dir / "config.yaml") != config_yaml)
    return "config.yaml: made with a different configuration";
  return run_identity_problem(run_dir, config, key);  // not a copy of another run
}

/// The jobs of the design whose folders verify; the others go to `missing`, named in `log`.
std::vector<Job> complete_jobs(const fs::path& dir, const Design& design,
                               std::vector<RunKey>& missing, std::ostream& log) {
  std::vector<std::string> config_yaml;  // per cell, not per run
  for (const Cell& cell : design.cells) config_yaml.push_back(config::to_yaml(cell.config));
  std::vector<Job> complete;
  for (const Job& job : job_list(design)) {
    const fs::path folder = job_folder(design, job);
    const std::string problem = merge_problem(dir, folder, config_yaml[job.cell],
                                              design.cells[job.cell].config, job_key(design, job));
    if (problem.empty()) {
      complete.push_back(job);
      continue;
    }
    missing.push_back(job_key(design, job));
    log << fmt::format("merge: {}: {}\n", folder.generic_string(),
                       problem == "missing" ? problem : problem + ": refused");
  }
  return complete;
}

/// Folders in the sweep tree that are neither a run folder of the design nor
/// on the way to one, and files inside those levels: named in `log`, never
/// merged, plotted or deleted. (The sweep's own outputs sit at the top.)
std::vector<std::string> foreign_entries(const fs::path& dir, const Design& design) {
  std::set<fs::path> runs, levels;
  for (const Job& job : job_list(design)) {
    const fs::path folder = job_folder(design, job);
    runs.insert(folder);
    for (fs::path p = folder.parent_path(); !p.empty(); p = p.parent_path()) levels.insert(p);
  }
  std::vector<std::string> out;
  std::vector<fs::path> pending{fs::path()};
  while (!pending.empty()) {
    const fs::path level = pending.back();
    pending.pop_back();
    std::error_code ec;
    for (const auto& entry : fs::directory_iterator(dir / level, ec)) {
      const fs::path relative = level / entry.path().filename();
      const bool folder = entry.is_directory(ec);
      if (runs.count(relative)) continue;  // merge_problem() judges it
      if (folder && levels.count(relative)) {
        pending.push_back(relative);
      } else if (folder || !level.empty()) {
        out.push_back(relative.generic_string() + (folder ? "/" : ""));
      }
    }
  }
  std::sort(out.begin(), out.end());
  return out;
}

/// Figure 4's series of a design of medians only (one cell per median): the
/// fpfn rows collect_results read, each run's once.
std::vector<analysis::MedianSeries> series_of(const Design& design, const StudyResults& results,
                                              int source) {
  std::vector<analysis::MedianSeries> series;
  for (std::size_t c = 0; c < design.cells.size(); ++c) {
    const CellResults& cell = results.cells[c];
    if (std::find(cell.complete.begin(), cell.complete.end(), true) == cell.complete.end())
      continue;
    series.push_back({design.cells[c].median, cell.runs[source]});
  }
  return series;
}

}  // namespace

MergeResult merge(const fs::path& dir, bool figures, std::ostream& log, const Design* design,
                  bool force) {
  std::optional<FolderLock> lock;  // sweep() holds it already
  if (!design) lock.emplace(dir, "merge");
  std::optional<Design> own;  // no vision: merge sees no image
  if (!design) own.emplace(make_design(sweep_base(sweep_config(dir)), false));
  const Design& d = design ? *design : *own;
  const ForeignFiles foreign = foreign_top_files(dir, d);
  check_top_files(dir, foreign, force, log);
  MergeResult result;
  if (!design) {  // sweep() wrote it; a merge of an old folder writes it as sweep() would
    if (!fs::is_regular_file(dir / "config.yaml"))
      write_file_atomic(dir / "config.yaml", config::to_yaml(d.cells[0].config));
  }
  write_file_atomic(dir / "truth.csv", analysis::theory_csv(d.models[0]->theory()));
  const config::Config& first = d.cells[0].config;  // a changing world: its truth per epoch
  const analysis::TruthEpochs* epochs = d.models[0]->truth_epochs(first);
  if (epochs)
    write_file_atomic(dir / "truth_epochs.csv",
                      analysis::truth_epochs_csv(*epochs, first.experiment.duration_s));
  const std::vector<Job> complete = complete_jobs(dir, d, result.missing, log);
  for (const std::string& entry : foreign_entries(dir, d))
    log << fmt::format(
        "merge: {}: not part of this sweep's design: left alone (not merged, "
        "not plotted)\n",
        entry);
  const StudyResults results = collect_results(dir, d, complete);
  if (d.medians_only()) {
    for (const int source : {0, 1})
      write_file_atomic(dir / fmt::format("fpfn_by_median{}.csv", source_names(d, source).suffix),
                        analysis::fpfn_by_median_csv(series_of(d, results, source)));
  }
  if (const std::size_t n = results.coverage_from_files.size(); n > 0)
    log << fmt::format(
        "merge: {} of the runs ({} first) have a run.done without coverage (an older dcabot): "
        "theirs is computed from trajectory.csv and presentations.csv\n",
        n, job_folder(d, results.coverage_from_files.front()).generic_string());
  write_study_tables(dir, d, results);
  if (figures) {
    if (d.medians_only()) {
      std::vector<analysis::RunFolder> runs;
      for (const Job& job : complete)
        runs.push_back({d.cells[job.cell].median, job.run, dir / job_folder(d, job)});
      // The maps; Figure 4, with its bands, is plot_study's.
      if (!runs.empty()) analysis::plot_sweep_maps(dir, runs);
    }
    plot_study(dir, d, results);
    if (epochs)
      analysis::plot_truth_epochs(dir, first.scenario, first.robot.antigen, *epochs,
                                  first.experiment.duration_s);
  }
  write_report(dir, d, results, figures);
  record_top_files(dir, foreign, d);
  const std::size_t total = job_list(d).size();
  log << fmt::format("merge: {} of {} runs complete; results in {}\n",
                     total - result.missing.size(), total, dir.string());
  return result;
}

}  // namespace dcabot::experiment
