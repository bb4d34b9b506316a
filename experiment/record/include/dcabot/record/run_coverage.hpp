#pragma once
// A run's coverage as its run.done records it: two lines (run_done_file.hpp's
// DoneCoverage), written by the run from what it kept in memory (the
// recorder's area raster and MCAV table) and read back by merge, which need
// not re-read trajectory.csv and presentations.csv:
//   coverage_area: {visited_cells: 17600, free_cells: 27889, cell_m: 0.03, fraction: 0.631073}
//   coverage_types: {presented: 123, outside: 2, model: 427, anomalous_presented: 30,
//                    anomalous: 84}            (one line in the file)
// Without ground truth (a real robot) the area is not known:
//   coverage_area: none  # no true pose: ...
#include <filesystem>
#include <optional>

#include "dcabot/analysis/coverage.hpp"
#include "dcabot/record/run_done_file.hpp"

namespace dcabot::experiment {

struct RunDoneCoverage {
  std::optional<analysis::AreaCoverage> area;  ///< none when the run had no true pose
  analysis::AntigenCoverage types;             ///< the robot's antigen against the theory
};

/// The coverage lines of a run, as run.done holds them.
DoneCoverage done_coverage(const RunDoneCoverage& coverage);
/// And back.
RunDoneCoverage run_done_coverage(const DoneCoverage& done);

/// The coverage of dir/run.done (read_run_done: InputError naming the file's
/// line and column when anything in it is malformed); none when it has no
/// coverage lines (an older dcabot wrote it).
std::optional<RunDoneCoverage> read_run_coverage(const std::filesystem::path& dir);

}  // namespace dcabot::experiment
