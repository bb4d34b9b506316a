#pragma once
// A classifier of the robot's antigen, behind one interface (the paper's next
// step: "compare its results with a fuzzy or neural classifier"). Every kind
// consumes exactly what the DCA consumes, cycle by cycle — PAMP, danger,
// safe, the antigen type and its copies — and answers with presentations
// (antigen, context 1 = anomalous), so the same MCAV table, threshold and
// FP/FN score apply to all of them.
//
// For the DCA kinds a presentation is a migrating cell's verdict on one
// antigen copy it held. The other kinds decide every cycle from that cycle's
// signals and present the cycle's copies at once with the decision as their
// context, so a type's MCAV (mature / all presentations) is the
// copy-weighted fraction of the cycles with that antigen present in which the
// classifier said "anomalous", accumulated up to t.
#include <cstdint>
#include <memory>
#include <string_view>
#include <vector>

#include "dcabot/dca/dca.hpp"

namespace dcabot::classify {

enum class Kind { dca, ddca, threshold, fuzzy, mlp };
std::string_view kind_name(Kind kind);

/// One control cycle's input: the DCA's, nothing more.
struct CycleInput {
  double t_s{0};           ///< time of the cycle, s
  dca::Signals signals{};  ///< each 0..100
  dca::AntigenType antigen{0};
  int copies{0};            ///< antigen copies entering this cycle (none when <= 0)
  std::uint64_t origin{0};  ///< the caller's tag for the cycle (its index)
};

/// Presentations of the non-DCA kinds carry this instead of a cell index.
inline constexpr int kNoCell = -1;

class Classifier {
 public:
  virtual ~Classifier() = default;
  /// Appends the presentations made in this cycle to `out`.
  virtual void cycle(const CycleInput& input, std::vector<dca::Presentation>& out) = 0;
  /// End of the run: what is still held (the DCA with flush_at_end); others nothing.
  virtual void finish(double t_s, std::vector<dca::Presentation>& out) = 0;
};

/// The classic DCA or the dDCA (params.variant), with its own seeded generator.
std::unique_ptr<Classifier> make_dca(const dca::Params& params, std::uint64_t seed);

/// A per-cycle decision from one cycle's signals (it may keep a history).
class Decider {
 public:
  virtual ~Decider() = default;
  virtual bool anomalous(const dca::Signals& signals) = 0;
};

/// The non-DCA kinds: `decider` says anomalous or not every cycle, and the
/// cycle's copies are presented with that context (kNoCell).
std::unique_ptr<Classifier> make_deciding(std::unique_ptr<Decider> decider);

}  // namespace dcabot::classify
