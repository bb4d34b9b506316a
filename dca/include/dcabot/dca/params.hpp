#pragma once
// The DCA's description: built once (from YAML or by hand), never mutated by a run.
#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "dcabot/common/schema.hpp"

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

// The schema of the `dca:` section (common/schema.hpp): the YAML reader and
// validate_params below use the same ranges.

inline constexpr schema::Choice<Variant> kVariants[] = {{"classic", Variant::classic},
                                                        {"deterministic", Variant::deterministic}};
inline constexpr schema::Choice<Assignment> kAssignments[] = {
    {"random", Assignment::random}, {"round_robin", Assignment::round_robin}};

/// Outputs are divided by a row's sum of absolute weights: an all-zero row has no meaning.
inline bool has_weight(const WeightRow& row) { return row[0] != 0 || row[1] != 0 || row[2] != 0; }

template <class Archive>
void visit(Archive& a, Weights& w) {
  constexpr schema::Range weight{-1000, 1000};
  a(w.csm, "csm",
    {.range = weight, .help = "costimulation (migration) output: PAMP, danger, safe"});
  a(w.semi, "semi", {.range = weight, .help = "semi-mature (IL-10) output: PAMP, danger, safe"});
  a(w.mature, "mature", {.range = weight, .help = "mature (IL-12) output: PAMP, danger, safe"});
  a.check(has_weight(w.csm), "csm", "a weight row must not be all zero");
  a.check(has_weight(w.semi), "semi", "a weight row must not be all zero");
  a.check(has_weight(w.mature), "mature", "a weight row must not be all zero");
}

template <class Archive>
void visit(Archive& a, DdcaWeights& d) {
  a(d.safe_weight, "safe_weight",
    {.range = {0, 100}, .help = "dDCA: k = (pamp + danger) - safe_weight x safe"});
}

template <class Archive>
void visit(Archive& a, Params& p) {
  a.choice(p.variant, "variant", kVariants,
           {.help = "classic (Greensmith 2006) or deterministic (dDCA, Greensmith & Aickelin "
                    "2008)"});
  a(p.cells, "cells", {.range = {1, 100000}, .help = "population"});
  a(p.weights, "weights",
    {.help = "columns PAMP, danger, safe; each output divided by its row's sum of |weights|"});
  a(p.ddca, "ddca", {.help = "the deterministic DCA's weight"});
  a.group("migration", {.help = "migration thresholds"}, [&](auto& m) {
    m(p.migration_median, "median",
      {.range = {0, 1e9, true}, .help = "median threshold (CSM units); the sweep sets it"});
    // A spread of 1 would allow a threshold of 0: a cell that migrates at once.
    m(p.migration_spread, "spread",
      {.range = {0, 1, false, true}, .help = "thresholds uniform in median x (1 -+ spread)"});
  });
  a(p.thresholds, "thresholds",
    {.range = {0, 1e9, true},
     .size = {0, 100000},
     .help = "one fixed threshold per cell instead of draws"});
  a.choice(p.assignment, "assignment", kAssignments,
           {.help = "random (a uniform cell per copy) or round_robin"});
  a(p.flush_at_end, "flush_at_end", {.help = "cells still holding antigen present at the end"});
  a.check(p.thresholds.empty() || p.thresholds.size() == static_cast<std::size_t>(p.cells),
          "thresholds",
          "expected one threshold per cell (" + std::to_string(p.cells) + "), got " +
              std::to_string(p.thresholds.size()));
}

/// Throws std::invalid_argument naming the YAML key path and the reason, e.g.
/// `dca.cells: expected an integer in 1..100000, got -3`: the schema above,
/// the same ranges the YAML reader applies. The Dca constructor calls it.
void validate_params(const Params& params);

}  // namespace dcabot::dca
