#pragma once
// Which run a recording is (its key) and the seeds it drew from: written in
// every stream's header, so they sit below the stream and the run alike.
#include <cstdint>

namespace dcabot::experiment {

struct RunKey {
  int median{30};  ///< migration median (integer CSM units: folder M030)
  int run{0};      ///< run index within the median
  bool operator==(const RunKey&) const = default;
};

/// The seeds of one run, one per purpose, all derived from experiment.seed.
/// Independent pairing: each depends on (median, run). Paired: the world's
/// and behaviour's on the run index only, so every median sees the same path.
struct RunSeeds {
  std::uint64_t world{0};         ///< sensor noise, encoder errors
  std::uint64_t behaviour{0};     ///< wander's random turns
  std::uint64_t dca{0};           ///< thresholds and antigen assignment
  std::uint64_t localisation{0};  ///< the particle filter's draws (robot.localisation: mcl)
  bool operator==(const RunSeeds&) const = default;
};

}  // namespace dcabot::experiment
