// Coverage of a study's runs (study_results.hpp): area from the true path,
// antigen types from the presentations.
#include <fmt/format.h>

#include <map>

#include "dcabot/analysis/coverage.hpp"
#include "dcabot/analysis/geometry.hpp"
#include "dcabot/analysis/run_files.hpp"
#include "dcabot/common/files.hpp"
#include "study_results.hpp"

namespace dcabot::experiment {
namespace fs = std::filesystem;

void collect_coverage(const fs::path& dir, const Design& design, const std::vector<Job>& complete,
                      StudyResults& out) {
  std::map<std::pair<std::string, int>, std::optional<double>> area_of;  // (world, run) -> area
  std::map<std::size_t, analysis::World2d> worlds;                       // per model
  for (const Job& job : complete) {
    const Cell& cell = design.cells[job.cell];
    const fs::path run_dir = dir / job_folder(design, job);
    if (!fs::is_regular_file(run_dir / "trajectory.csv") ||
        !fs::is_regular_file(run_dir / "presentations.csv"))
      continue;
    const auto key = std::pair(cell.world, job.run);
    if (!area_of.count(key)) {
      if (!worlds.count(cell.model))
        worlds.emplace(cell.model, analysis::make_world(cell.config.scenario));
      analysis::AreaCoverageOptions options;
      options.cell_m = cell.config.analysis.truth_grid_mm / 1000.0;
      area_of[key] =
          analysis::area_coverage(worlds.at(cell.model), cell.config.robot.body,
                                  analysis::read_trajectory(run_dir / "trajectory.csv"), options)
              .fraction();
    }
    const analysis::AntigenCoverage antigens = analysis::antigen_coverage(
        analysis::read_presentations(run_dir / "presentations.csv"), analysis::AntigenSource::robot,
        design.models[cell.model]->theory());
    RunCoverage c{area_of[key], antigens.presented_types, antigens.model_types,
                  antigens.presented_anomalous, antigens.anomalous_types};
    CellResults& r = out.cells[job.cell];
    const auto run = static_cast<std::size_t>(job.run);
    r.coverage[area_visited][run] = c.area;
    r.coverage[types_presented][run] = antigens.fraction_presented();
    r.coverage[anomalous_presented][run] = antigens.fraction_anomalous_presented();
    r.run_coverage[run] = c;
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
