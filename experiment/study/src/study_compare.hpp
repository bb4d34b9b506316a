#pragma once
// Paired comparisons of a study's levels (study_compare.cpp).
#include <string>
#include <vector>

#include "dcabot/analysis/stats.hpp"
#include "study_results.hpp"

namespace dcabot::experiment {

struct ComparisonRow {
  std::string factor;
  std::string level_a, level_b;  ///< difference = a - b, matched by run index
  std::string at;                ///< the other factors' levels: "dca.cells=50; M30", or ""
  Metric metric{final_fp};
  analysis::PairedComparison comparison;
};

/// For every factor, every pair of its levels (in the order written) at every
/// combination of the other factors' levels, every metric, against the
/// robot's antigen. The sign-flip test's seed is derived from experiment.seed
/// and what is compared, so a p-value does not depend on what else is.
std::vector<ComparisonRow> compare_levels(const Design& design, const StudyResults& results);

const char* p_method_name(analysis::PValueMethod method);

/// The cell index of a level index vector (last factor fastest).
std::size_t cell_of(const Design& design, const std::vector<std::size_t>& index);

/// "k=v; k=v" of the factors other than `skip` in a cell (comparisons.csv's and claims.csv's "at").
std::string at_text(const Design& design, const Cell& cell, std::size_t skip);

}  // namespace dcabot::experiment
