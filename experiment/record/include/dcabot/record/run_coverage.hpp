#pragma once
// A run's coverage as its run.done records it: two lines, written by the run
// from what it kept in memory (the recorder's area raster and MCAV table) and
// read back by merge, which need not re-read trajectory.csv and
// presentations.csv:
//   coverage_area: {visited_cells: 17600, free_cells: 27889, cell_m: 0.03, fraction: 0.631073}
//   coverage_types: {presented: 123, outside: 2, model: 427, anomalous_presented: 30,
//                    anomalous: 84}            (one line in the file)
// Without ground truth (a real robot) the area is not known:
//   coverage_area: none  # no true pose: ...
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>

#include "dcabot/analysis/coverage.hpp"

namespace dcabot::experiment {

struct RunDoneCoverage {
  std::optional<analysis::AreaCoverage> area;  ///< none when the run had no true pose
  analysis::AntigenCoverage types;             ///< the robot's antigen against the theory
};

/// The two lines, each with its newline.
std::string coverage_lines(const RunDoneCoverage& coverage);

/// The coverage lines of a run.done's text; none when it has neither (an
/// older dcabot wrote it). InputError naming `name`:line: key: reason when
/// one is missing or malformed.
std::optional<RunDoneCoverage> parse_coverage_lines(std::string_view text, const std::string& name);

/// parse_coverage_lines of dir/run.done.
std::optional<RunDoneCoverage> read_run_coverage(const std::filesystem::path& dir);

}  // namespace dcabot::experiment
