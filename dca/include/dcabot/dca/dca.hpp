#pragma once
// The Dendritic Cell Algorithm (Greensmith et al. 2005/2006) as used by
// Oates et al. (2007), and the deterministic DCA (Greensmith & Aickelin 2008).
// Standard library only. One instance per run, with its own seeded generator.
//
// Classic DCA (Variant::classic): each cell accumulates the three outputs of
// classic_outputs(); it migrates when its CSM total is strictly greater than
// its threshold, presenting with context 1 iff mature total > semi total.
//
// dDCA (Variant::deterministic). Greensmith & Aickelin (ICARIS 2008) give each
// cell a lifespan that every cycle's csm = danger + safe decrements, and a
// context k = danger - 2 * safe accumulated until the lifespan runs out; a cell
// presents as anomalous when its k > 0. The paper's danger signal stands for
// everything "bad", so here danger' = pamp + danger. Mapping onto this class:
// lifespan = migration threshold (drawn or fixed exactly as for the classic
// DCA), the cell migrates when its csm total is strictly greater than it (the
// same rule as classic, where the paper's "lifespan <= 0" would include
// equality), context 1 iff its k total > 0 (strictly), and the 2 is
// DdcaWeights::safe_weight. Assignment, cycle order and flushing are shared.
#include <cstdint>
#include <memory>
#include <vector>

#include "dcabot/dca/params.hpp"

namespace dcabot::dca {

/// Antigen type: an opaque integer (here: a grid square and heading segment).
using AntigenType = std::uint64_t;

/// One cycle's input signals (each typically 0..100).
struct Signals {
  double pamp{0};
  double danger{0};
  double safe{0};
};

/// One presented antigen copy. `origin` is the caller's tag for the cycle the
/// copy entered the tissue (a run uses the cycle index to look up the true pose).
struct Presentation {
  double t_s{0};  ///< time of the cycle in which the cell migrated
  int cell{0};
  AntigenType antigen{0};
  std::uint64_t origin{0};
  int context{0};  ///< 1 mature (anomalous), 0 semi-mature
  /// dDCA: the cell's k total when it migrated (its context is k > 0); 0 for
  /// the classic DCA and the other classifiers. A type's K-alpha is the mean
  /// of its presentations' k (McavEntry::k_alpha).
  double k{0};
};

/// Antigen entering the tissue in one cycle: `copies` copies of one type.
struct AntigenInput {
  AntigenType type{0};
  int copies{0};
  std::uint64_t origin{0};
};

/// The classic DCA's three outputs for one cycle's signals: each row's weighted
/// sum divided by the sum of the absolute weights of that row.
struct Outputs {
  double csm{0};     ///< costimulation: compared with the migration threshold
  double semi{0};    ///< semi-mature output (normal context)
  double mature{0};  ///< mature output (anomalous context)
};
Outputs classic_outputs(const Weights& weights, const Signals& signals);

/// The dDCA's two outputs: csm = danger' + safe, k = danger' - safe_weight * safe,
/// with danger' = pamp + danger.
struct DdcaOutputs {
  double csm{0};  ///< costimulation: compared with the migration threshold (lifespan)
  double k{0};    ///< context: a migrating cell's total k > 0 means anomalous
};
DdcaOutputs ddca_outputs(const DdcaWeights& weights, const Signals& signals);

/// A read-only view of one cell, for tests and diagnostics.
struct CellView {
  double csm{0};                  ///< CSM total since the last reset
  double semi{0};                 ///< semi-mature total (classic only)
  double mature{0};               ///< mature total (classic only)
  double k{0};                    ///< k total (dDCA only)
  double threshold{0};            ///< current migration threshold (CSM units)
  std::uint64_t antigen_held{0};  ///< antigen copies held
};

class Dca {
 public:
  /// Throws std::invalid_argument for inconsistent params (e.g. thresholds.size() != cells).
  Dca(const Params& params, std::uint64_t seed);

  /// One cycle in the fixed order: (1) hand out the antigen copies, (2) every
  /// cell adds the signals' outputs, (3) in cell order, cells whose CSM exceeds
  /// their threshold present and reset. Appends presentations to `out`.
  void cycle(double t_s, const Signals& signals, const AntigenInput* antigen,
             std::vector<Presentation>& out);

  /// End of the run: with flush_at_end, cells still holding antigen present
  /// (context from their totals so far); otherwise nothing.
  void finish(double t_s, std::vector<Presentation>& out);

  const Params& params() const;
  /// Cell `index` in 0..cells-1 (throws std::out_of_range otherwise).
  CellView cell(int index) const;
  ~Dca();
  Dca(Dca&&) noexcept;
  Dca& operator=(Dca&&) noexcept;

 private:
  struct State;
  std::unique_ptr<State> state_;
};

}  // namespace dcabot::dca
