#pragma once
// Detection latency across a study's runs, from each run's events.csv: per
// cell and scenario event, the mean latency over the runs that detected the
// event with its Student-t 95% interval (analysis::summarise, as the rates of
// summary.csv), and how many runs detected it. latency.csv, report.md's
// "Detection latency" and latency.png are written only when some cell's
// scenario has events; figure4_segments.png (Figure 4 of the cells scored by
// segments, drawn as steps with the event times marked) only when some cell
// has analysis.window segment. So a study without either keeps its files.
#include <cstddef>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "dcabot/analysis/stats.hpp"
#include "study_results.hpp"

namespace dcabot::experiment {

/// Some cell is scored by segments (analysis.window: segment).
bool has_segments(const Design& design);

/// One event of a cell's scenario over the cell's complete runs.
struct EventLatencySummary {
  std::size_t event{0};  ///< index in the scenario's events
  double t_s{0};
  std::string action, object;
  std::size_t types_affected{0};  ///< the most any run's events.csv gives (the same in each)
  std::size_t runs{0};            ///< complete runs with an events.csv
  /// Over those runs: n = the runs that detected it, undefined = those that did not.
  analysis::Summary latency;
  std::optional<double> types_detected_mean;  ///< over the runs that detected it
};

/// One per event of the cell's scenario, in list order (none without events).
std::vector<EventLatencySummary> cell_latency(const Cell& cell, const CellResults& results);

/// latency.csv: the factors' levels, then one row per cell and event.
std::string latency_table(const Design& design, const StudyResults& results);

/// report.md's "## Detection latency" ("" without events).
std::string latency_section(const Design& design, const StudyResults& results);

/// The events latency.png has a panel for: those that change some type in some cell.
std::vector<std::size_t> latency_panels(const Design& design, const StudyResults& results);

/// latency.png (+ .gp, .dat) when latency_panels is not empty, and
/// figure4_segments.png when has_segments.
void plot_latency_figures(const std::filesystem::path& dir, const Design& design,
                          const StudyResults& results);

/// report.md's links to the figures plot_latency_figures draws ("" when none).
std::string latency_figures_section(const Design& design, const StudyResults& results);

}  // namespace dcabot::experiment
