#include <cmath>
#include <stdexcept>
#include <string>

#include "dcabot/common/files.hpp"
#include "dcabot/dca/params.hpp"

namespace dcabot::dca {
namespace {

[[noreturn]] void reject(const std::string& key, const std::string& what) {
  throw std::invalid_argument("dca." + key + ": " + what);
}

void check_row(const WeightRow& row, const std::string& key) {
  double abs_sum = 0.0;
  for (double w : row) {
    if (!std::isfinite(w)) reject(key, "expected finite weights, got " + format_double(w));
    abs_sum += std::fabs(w);
  }
  // Outputs are normalised by this sum, so an all-zero row has no meaning.
  if (abs_sum == 0.0) reject(key, "expected at least one non-zero weight, got 0, 0, 0");
}

}  // namespace

void validate_params(const Params& params) {
  if (params.cells < 1) {
    reject("cells", "expected a positive integer, got " + std::to_string(params.cells));
  }
  check_row(params.weights.csm, "weights.csm");
  check_row(params.weights.semi, "weights.semi");
  check_row(params.weights.mature, "weights.mature");
  const double safe_weight = params.ddca.safe_weight;
  if (!std::isfinite(safe_weight) || safe_weight < 0.0) {
    reject("ddca.safe_weight", "expected a finite number >= 0, got " + format_double(safe_weight));
  }
  const double median = params.migration_median;
  if (!std::isfinite(median) || median <= 0.0) {
    reject("migration.median", "expected a finite number > 0, got " + format_double(median));
  }
  const double spread = params.migration_spread;
  // spread > 1 would allow negative thresholds.
  if (!std::isfinite(spread) || spread < 0.0 || spread > 1.0) {
    reject("migration.spread", "expected a number in 0..1, got " + format_double(spread));
  }
  if (!params.thresholds.empty()) {
    if (params.thresholds.size() != static_cast<std::size_t>(params.cells)) {
      reject("thresholds", "expected one threshold per cell (" + std::to_string(params.cells) +
                               "), got " + std::to_string(params.thresholds.size()));
    }
    for (double t : params.thresholds) {
      if (!std::isfinite(t) || t < 0.0) {
        reject("thresholds", "expected finite numbers >= 0, got " + format_double(t));
      }
    }
  }
}

}  // namespace dcabot::dca
