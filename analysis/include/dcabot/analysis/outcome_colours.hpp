#pragma once
// The colours of an antigen type's outcome, the run's final class against the
// theoretical class: the map figure's (plot_map) and the bag's /dca/antigen_map.
#include "dcabot/analysis/theory.hpp"
#include "dcabot/dca/mcav.hpp"

namespace dcabot::analysis {

// 0xRRGGBB
constexpr long kTpColour = 0x2ca02c, kFpColour = 0xff7f0e, kTnColour = 0x9ecae1,
               kFnColour = 0xd62728, kUnseenColour = 0xe8e8e8;

/// TP, FP, TN or FN by the MCAV of `table` against the theoretical class; not presented: grey.
inline long outcome_colour(const dca::McavTable& table, const TheoreticalEntry& e,
                           double threshold) {
  if (table.entries().count(e.antigen) == 0) return kUnseenColour;
  const bool predicted = table.anomalous(e.antigen, threshold);
  if (e.anomalous == 1) return predicted ? kTpColour : kFnColour;
  return predicted ? kFpColour : kTnColour;
}

}  // namespace dcabot::analysis
