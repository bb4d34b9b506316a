#pragma once
// `dcabot compare`: the paper's next step, the DCA against other classifiers
// on the same problem, as a study (sweep.hpp): the one factor classifier.kind
// at the one median dca.migration.median, pairing auto. classifier.* is
// stream-level, so each run index is simulated once and every other kind
// replayed on its stream: all kinds see the very same signals, antigen, truth
// and FP/FN score, and their differences are paired by run index (common
// random numbers). The folder is a study's: M030/classifier.kind=<kind>/runR/,
// summary.csv, comparisons.csv, report.md, figure4.png (a line per kind), one
// Figure 4 per kind and the main effect of the kind.
#include <filesystem>
#include <ostream>
#include <string>
#include <vector>

#include "dcabot/config/spec.hpp"
#include "dcabot/experiment/sweep.hpp"

namespace dcabot::experiment {

/// "dca,fuzzy" -> kinds; InputError naming a kind that does not exist.
std::vector<config::ClassifierKind> parse_kinds(const std::string& text);

struct CompareOptions {
  /// Empty: dca, ddca, threshold, fuzzy, and mlp when classifier.mlp.model is set.
  std::vector<config::ClassifierKind> kinds;
  std::filesystem::path out;  ///< empty: <experiment.output>/compare
  int runs{0};  ///< runs per kind; 0: the base's study.runs, else experiment.runs_per_median
  int jobs{0};  ///< at a time; 0: the number of cores
  bool figures{true};
  bool force{false};           ///< as SweepOptions::force
  std::ostream* log{nullptr};  ///< progress; nullptr: std::cerr
};

/// The study that compares: `base` with study.factors {classifier.kind:
/// kinds}, experiment.medians [dca.migration.median], study.runs and pairing
/// auto. InputError when `base` has study factors of its own (then add
/// classifier.kind to them and run the sweep) or a median that is not whole.
config::Config compare_study(const config::Config& base, const CompareOptions& options);

/// sweep(compare_study(base, options)) into options.out.
SweepResult compare_classifiers(const config::Config& base, const CompareOptions& options);

}  // namespace dcabot::experiment
