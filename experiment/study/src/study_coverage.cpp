// Coverage of a study's runs (study_results.hpp): what each run's run.done
// records (run_coverage.hpp); for a run.done written before it recorded
// coverage, computed from the run's trajectory.csv and presentations.csv.
#include <fmt/format.h>

#include <map>

#include "dcabot/analysis/coverage.hpp"
#include "dcabot/analysis/geometry.hpp"
#include "dcabot/analysis/run_files.hpp"
#include "dcabot/common/files.hpp"
#include "dcabot/record/run_coverage.hpp"
#include "dcabot/run/run.hpp"
#include "study_results.hpp"

namespace dcabot::experiment {
namespace fs = std::filesystem;

namespace {

/// What today's runs write in run.done, computed from the run's files: the
/// area from trajectory.csv (none without ground truth), the types from
/// presentations.csv. Each run's own path: before run.done held coverage,
/// merge took one area per world and run index, which under `independent`
/// pairing gave every median the first median's path.
class FromFiles {
 public:
  FromFiles(const fs::path& dir, const Design& design) : dir_(dir), design_(design) {}

  std::optional<RunDoneCoverage> operator()(const Job& job) {
    const Cell& cell = design_.cells[job.cell];
    const fs::path run_dir = dir_ / job_folder(design_, job);
    if (!fs::is_regular_file(run_dir / "trajectory.csv") ||
        !fs::is_regular_file(run_dir / "presentations.csv"))
      return std::nullopt;
    return RunDoneCoverage{
        area(cell, run_dir),
        analysis::antigen_coverage(analysis::read_presentations(run_dir / "presentations.csv"),
                                   analysis::AntigenSource::robot,
                                   design_.models[cell.model]->theory(cell.config))};
  }

 private:
  std::optional<analysis::AreaCoverage> area(const Cell& cell, const fs::path& run_dir) {
    const fs::path done = run_dir / kRunDoneFile;
    if (fs::is_regular_file(done) && !read_run_done(done).ground_truth)
      return std::nullopt;  // a real robot's "true" pose is its dead-reckoned one
    if (!worlds_.count(cell.model))
      worlds_.emplace(cell.model, analysis::make_world(cell.config.scenario));
    analysis::AreaCoverageOptions options;
    options.cell_m = cell.config.analysis.truth_grid_mm / 1000.0;
    return analysis::area_coverage(worlds_.at(cell.model), cell.config.robot.body,
                                   analysis::read_trajectory(run_dir / "trajectory.csv"), options);
  }

  const fs::path& dir_;
  const Design& design_;
  std::map<std::size_t, analysis::World2d> worlds_;  // per model
};

}  // namespace

void collect_coverage(const fs::path& dir, const Design& design, const std::vector<Job>& complete,
                      StudyResults& out) {
  FromFiles from_files(dir, design);
  for (const Job& job : complete) {
    const fs::path run_dir = dir / job_folder(design, job);
    const bool marked = fs::is_regular_file(run_dir / kRunDoneFile);  // merge: always
    std::optional<RunDoneCoverage> c = marked ? read_run_coverage(run_dir) : std::nullopt;
    if (!c) {
      c = from_files(job);
      if (marked) out.coverage_from_files.push_back(job);
    }
    if (!c) continue;
    const std::optional<double> area = c->area ? c->area->fraction() : std::nullopt;
    CellResults& r = out.cells[job.cell];
    const auto run = static_cast<std::size_t>(job.run);
    r.coverage[area_visited][run] = area;
    r.coverage[types_presented][run] = c->types.fraction_presented();
    r.coverage[anomalous_presented][run] = c->types.fraction_anomalous_presented();
    r.run_coverage[run] = RunCoverage{area, c->types.presented_types, c->types.model_types,
                                      c->types.presented_anomalous, c->types.anomalous_types};
  }
}

std::string coverage_table(const Design& design, const StudyResults& results) {
  std::string out =
      "cell,run,area_visited,types_presented,model_types,anomalous_presented,"
      "anomalous_types\n";
  for (std::size_t c = 0; c < design.cells.size(); ++c) {
    const auto& runs = results.cells[c].run_coverage;
    for (std::size_t r = 0; r < runs.size(); ++r) {
      if (!runs[r]) continue;
      const RunCoverage& v = *runs[r];
      out += fmt::format("{},{},{},{},{},{},{}\n", design.cells[c].folder.generic_string(), r,
                         v.area ? format_fixed(*v.area, 6) : "", v.presented_types, v.model_types,
                         v.presented_anomalous, v.anomalous_types);
    }
  }
  return out;
}

}  // namespace dcabot::experiment
