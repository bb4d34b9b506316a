#pragma once
// The statements of Oates et al. (2007), sections 4.5-4.6, about the
// medians' FP and FN rates, evaluated on a study's runs (README "The paper's
// statements"). Each run's rates are read at ten evaluation times (a tenth of
// the duration apart: each minute of a 600 s run); a set of runs gives each
// median the mean of its runs' rates there (a Figure 4 line). A statement is
// a margin D of those lines, in rate units, that shows when D > 0 (D >= 0
// for "at most" and "among the highest").
// - The verdict: a percentile bootstrap of D over run indices (the same drawn
//   indices for every median and both antigen sources, so that common random
//   numbers stay paired): holds when the interval lies above 0, refuted when
//   below, undecided otherwise.
// - The chance that a 3-run experiment shows it: the share of 3-run subsets,
//   drawn per median without replacement (the paper's runs were separate),
//   in which it shows; every combination when there are no more than `draws`.
// Seeded (ClaimOptions::seed): the same data give the same results.
#include <array>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "dcabot/analysis/fpfn.hpp"
#include "dcabot/analysis/stats.hpp"

namespace dcabot::analysis {

inline constexpr int kClaimPoints = 10;
using ClaimTimes = std::array<double, kClaimPoints>;

/// One run's rates at the evaluation times; none where undefined.
struct ClaimRun {
  std::array<std::optional<double>, kClaimPoints> fp, fn;
};

/// The runs of one slice of a study: every median at one level of the other factors.
struct ClaimData {
  std::vector<int> medians;
  ClaimTimes times_s{};
  /// [0 the robot's antigen, 1 the true pose's][median index][run index]; none: no such run.
  std::array<std::vector<std::vector<std::optional<ClaimRun>>>, 2> runs;
};

/// duration_s * k / 10 for k = 1..10.
ClaimTimes claim_times(double duration_s);
/// A run's rates at the times: its last row at or before each one (none before the first row).
ClaimRun claim_run(std::span<const FpfnRow> rows, const ClaimTimes& times);

enum class Verdict { holds, refuted, undecided, not_applicable };
const char* verdict_name(Verdict verdict);

struct ClaimDefinition {
  const char* id;          ///< claims.csv's `statement`
  const char* text;        ///< the paper's words, shortened
  const char* definition;  ///< D, and when it shows
};
/// Every statement, in the order evaluated and written.
std::span<const ClaimDefinition> claim_definitions();

struct ClaimResult {
  const ClaimDefinition* claim{nullptr};
  std::optional<double> observed;  ///< D over every run
  std::optional<Interval> ci;      ///< bootstrap percentile interval of D
  Verdict verdict{Verdict::not_applicable};
  std::optional<double> chance;    ///< share of the subsets in which it shows (of all drawn)
  std::size_t draws{0};            ///< subsets drawn (or enumerated)
  std::size_t undefined_draws{0};  ///< of those, where D is undefined (counted as not showing)
  bool exhaustive{false};          ///< every combination of subsets enumerated
};

struct ClaimOptions {
  double level{0.95};
  std::uint64_t resamples{2000};  ///< bootstrap resamples (>= 1)
  std::uint64_t draws{1000};      ///< subsets drawn when not enumerated (>= 1)
  int subset_runs{3};             ///< the paper's runs per median
  std::uint64_t seed{0};          ///< derive one per slice (derive_seed)
};

/// Every statement of claim_definitions(); not_applicable when a median it
/// names is not in the data (or, for "among the highest", fewer than three
/// medians). std::invalid_argument for an option out of range or runs whose
/// shape does not match the medians.
std::vector<ClaimResult> evaluate_claims(const ClaimData& data, const ClaimOptions& options = {});

}  // namespace dcabot::analysis
