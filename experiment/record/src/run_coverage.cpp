// run.done's coverage lines (run_coverage.hpp).
#include "dcabot/record/run_coverage.hpp"

#include "dcabot/record/run_done.hpp"

namespace dcabot::experiment {

DoneCoverage done_coverage(const RunDoneCoverage& c) {
  DoneCoverage out;
  if (c.area)
    out.area =
        DoneArea{c.area->visited_cells, c.area->free_cells, c.area->cell_m, c.area->fraction()};
  const analysis::AntigenCoverage& t = c.types;
  out.types = {t.presented_types, t.outside_types, t.model_types, t.presented_anomalous,
               t.anomalous_types};
  return out;
}

RunDoneCoverage run_done_coverage(const DoneCoverage& done) {
  RunDoneCoverage out;
  if (done.area)
    out.area = analysis::AreaCoverage{.free_cells = done.area->free_cells,
                                      .visited_cells = done.area->visited_cells,
                                      .cell_m = done.area->cell_m};
  const DoneTypes& t = done.types;
  out.types.model_types = t.model;
  out.types.presented_types = t.presented;
  out.types.outside_types = t.outside;
  out.types.anomalous_types = t.anomalous;
  out.types.presented_anomalous = t.anomalous_presented;
  return out;
}

std::optional<RunDoneCoverage> read_run_coverage(const std::filesystem::path& dir) {
  const RunDone done = read_run_done(dir / kRunDoneFile);
  if (!done.coverage) return std::nullopt;
  return run_done_coverage(*done.coverage);
}

}  // namespace dcabot::experiment
