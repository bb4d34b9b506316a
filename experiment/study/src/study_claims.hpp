#pragma once
// The paper's statements (analysis/claims.hpp) per slice of a study: every
// median at one combination of the other factors' levels. claims.csv and
// report.md's "The paper's statements" come from here.
#include <string>
#include <vector>

#include "dcabot/analysis/claims.hpp"
#include "study_results.hpp"

namespace dcabot::experiment {

struct ClaimSlice {
  std::string at;  ///< "k=v; k=v" of the other factors, "" for a study of the medians alone
  std::vector<analysis::ClaimResult> results;
};

/// One slice per combination of the other factors; none unless the median has two levels or more.
/// Seeds derived from experiment.seed and the slice.
std::vector<ClaimSlice> study_claims(const Design& design, const StudyResults& results);

/// claims.csv: one row per slice and statement.
std::string claims_table(const std::vector<ClaimSlice>& slices);

/// report.md's section.
std::string claims_section(const std::vector<ClaimSlice>& slices, int runs);

}  // namespace dcabot::experiment
