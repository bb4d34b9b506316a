#pragma once
// MCAV per antigen type: mature presentations / all presentations; and the
// dDCA's K-alpha (Greensmith & Aickelin 2008): the mean k of the cells that
// presented the type, over its presentations (0 for the classic DCA).
#include <cstdint>
#include <map>

#include "dcabot/dca/dca.hpp"

namespace dcabot::dca {

struct McavEntry {
  std::uint64_t presentations{0};
  std::uint64_t mature{0};
  double k_sum{0};         ///< the presentations' k (Presentation::k)
  double mcav() const;     ///< mature / presentations; 0 when none
  double k_alpha() const;  ///< k_sum / presentations; 0 when none
};

/// Ordered by antigen type, so iteration (and every CSV built from it) is sorted.
class McavTable {
 public:
  /// Counts one presentation; returns its type's entry after it.
  const McavEntry& add(AntigenType antigen, int context, double k = 0);
  const McavEntry& add(const Presentation& p) { return add(p.antigen, p.context, p.k); }
  const std::map<AntigenType, McavEntry>& entries() const { return entries_; }
  /// The type's entry, or null when it was never presented.
  const McavEntry* find(AntigenType antigen) const;
  /// Anomalous when MCAV > threshold (the paper: 0.6; equal counts as normal).
  bool anomalous(AntigenType antigen, double threshold) const;

 private:
  std::map<AntigenType, McavEntry> entries_;
};

}  // namespace dcabot::dca
