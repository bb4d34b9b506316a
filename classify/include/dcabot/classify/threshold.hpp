#pragma once
// The baseline: anomalous when PAMP is at least pamp_min and safe is below
// safe_max (the paper's reading of the signals, with no learning and no cells).
#include <memory>

#include "dcabot/classify/classifier.hpp"

namespace dcabot::classify {

/// No defaults here: they are the schema's (config's classifier.threshold).
struct ThresholdParams {
  double pamp_min{0};  ///< PAMP at least this (0..100) ...
  double safe_max{0};  ///< ... and safe below this (0..100): anomalous
};

std::unique_ptr<Decider> make_threshold(const ThresholdParams& params);

}  // namespace dcabot::classify
