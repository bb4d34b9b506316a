#pragma once
// The Dendritic Cell Algorithm (Greensmith et al. 2005/2006) as used by
// Oates et al. (2007), and the deterministic DCA (Greensmith & Aickelin 2008).
// Standard library only. One instance per run, with its own seeded generator.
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
  double t_s{0};            ///< time of the cycle in which the cell migrated
  int cell{0};
  AntigenType antigen{0};
  std::uint64_t origin{0};
  int context{0};           ///< 1 mature (anomalous), 0 semi-mature
};

/// Antigen entering the tissue in one cycle: `copies` copies of one type.
struct AntigenInput {
  AntigenType type{0};
  int copies{0};
  std::uint64_t origin{0};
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
  ~Dca();
  Dca(Dca&&) noexcept;
  Dca& operator=(Dca&&) noexcept;

 private:
  struct State;
  std::unique_ptr<State> state_;
};

}  // namespace dcabot::dca
