#pragma once
// The DCA's description: built once (from YAML or by hand), never mutated by a run.
#include <array>
#include <cstdint>
#include <vector>

namespace dcabot::dca {

enum class Variant { classic, deterministic };  ///< DCA (2006) or dDCA (2008)
enum class Assignment { random, round_robin };  ///< how antigen copies reach cells

/// One output row of the weight matrix; columns are PAMP, danger, safe.
using WeightRow = std::array<double, 3>;

struct Weights {
  WeightRow csm{2.0, 1.0, 2.0};      ///< costimulation (migration) output
  WeightRow semi{0.0, 0.0, 3.0};     ///< semi-mature (IL-10) output
  WeightRow mature{2.0, 1.0, -3.0};  ///< mature (IL-12) output
};

/// The deterministic DCA (Greensmith & Aickelin 2008) has two outputs:
/// csm = danger + safe and k = danger - safe_weight * safe, with PAMP folded
/// into danger here (danger' = pamp + danger).
struct DdcaWeights {
  double safe_weight{2.0};  ///< weight of the safe signal in k
};

struct Params {
  Variant variant{Variant::classic};
  int cells{100};  ///< population size
  Weights weights{};
  DdcaWeights ddca{};
  double migration_median{30.0};     ///< median migration threshold (CSM units)
  double migration_spread{0.5};      ///< thresholds uniform in median*(1 -+ spread)
  std::vector<double> thresholds{};  ///< if non-empty: one fixed threshold per cell
  Assignment assignment{Assignment::random};
  bool flush_at_end{false};  ///< cells still holding antigen present at end
};

/// Throws std::invalid_argument naming the YAML key path and the reason, e.g.
/// `dca.cells: expected a positive integer, got -3`. The Dca constructor calls it.
void validate_params(const Params& params);

}  // namespace dcabot::dca
