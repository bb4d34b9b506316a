#pragma once
// The `study:` section: a design of factors (configuration keys, each with a
// list of levels) crossed with `runs` runs per cell. It lives beside the
// schema rather than in it: a factor's levels take the type of the key they
// vary, so they are checked by reading the configuration with each level in
// place (the same strict reader --set uses), and the section is sweep layout,
// never part of a run's configuration.
//
//   study:
//     factors:                         # the cartesian product is the design
//       dca.migration.median: [15, 30, 60]
//       sensors.encoders.scale_error_sigma: [0.001, 0.01]
//     runs: 30                         # runs per cell
//
// Without `factors`, experiment.medians is the one factor; a study whose
// factors do not name dca.migration.median still crosses experiment.medians
// as its first factor (set experiment.medians=[30] for one median).
#include <memory>
#include <string>
#include <utility>
#include <vector>

namespace dcabot::config {

struct Config;

/// The key every sweep varies: folders M030, seeds by median.
inline constexpr const char* kMedianKey = "dca.migration.median";

struct Factor {
  std::string key;                  ///< a configuration key, e.g. "dca.cells"
  std::vector<std::string> levels;  ///< each level as YAML flow text ("50", "[2, 1, 2]")
};

struct StudySpec {
  std::vector<Factor> factors;  ///< in the order written
  int runs{0};                  ///< runs per cell; 0: experiment.runs_per_median
};

/// The base configuration with `key=level` applied for each pair, read again
/// through the strict reader (as --set), the study section left out.
Config with_levels(const Config& base,
                   const std::vector<std::pair<std::string, std::string>>& levels);

/// with_levels for many cells of one base: the base is emitted and parsed
/// once, each call reads a copy of the tree (a design of 10,000 cells spent
/// most of its time parsing the same text again).
class LevelApplier {
 public:
  explicit LevelApplier(const Config& base);
  Config operator()(const std::vector<std::pair<std::string, std::string>>& levels) const;

 private:
  struct Tree;
  std::shared_ptr<const Tree> tree_;
};

/// Cells x runs of the design (experiment.medians crossed in unless a factor
/// names the median), counted from the levels without expanding the design.
double study_runs(const Config& config);
/// The same as an int (at most INT_MAX).
int study_run_count(const Config& config);

/// The study section as YAML (appended to config.yaml by to_yaml).
std::string study_yaml(const StudySpec& study);

}  // namespace dcabot::config
