#pragma once
// A segment's class by its MCAV against its theoretical class (TP, FP, TN, FN,
// or never presented), and the colour every top-down figure gives it: the
// sweep's maps (plot_map) and `dcabot video`'s top view.
#include "dcabot/analysis/theory.hpp"
#include "dcabot/dca/mcav.hpp"

namespace dcabot::analysis {

enum class Outcome { unseen, tp, fp, tn, fn };

/// 0xRRGGBB of each outcome.
inline constexpr long kTpRgb = 0x2ca02c, kFpRgb = 0xff7f0e, kTnRgb = 0x9ecae1, kFnRgb = 0xd62728,
                      kUnseenRgb = 0xe8e8e8;

inline long outcome_rgb(Outcome o) {
  switch (o) {
    case Outcome::tp:
      return kTpRgb;
    case Outcome::fp:
      return kFpRgb;
    case Outcome::tn:
      return kTnRgb;
    case Outcome::fn:
      return kFnRgb;
    case Outcome::unseen:
      break;
  }
  return kUnseenRgb;
}

/// The class of `e` by the MCAVs of `table` (anomalous when > threshold).
inline Outcome outcome(const dca::McavTable& table, const TheoreticalEntry& e, double threshold) {
  if (table.entries().count(e.antigen) == 0) return Outcome::unseen;
  const bool predicted = table.anomalous(e.antigen, threshold);
  if (e.anomalous == 1) return predicted ? Outcome::tp : Outcome::fn;
  return predicted ? Outcome::fp : Outcome::tn;
}

}  // namespace dcabot::analysis
