#pragma once
// `dcabot compare`: the paper's next step, the DCA against other classifiers
// on the same problem. One simulation per run index (seeds as `dcabot run`
// gives run r at the configuration's median), and every classifier kind
// replayed on that recorded stream (classifier.* is stream-level), so all
// kinds see the very same signals, antigen, truth and FP/FN score, and their
// differences are paired by run index (common random numbers).
//
// Folder: sim/M030/runR/ (the simulations), <kind>/M030/runR/ (each kind's
// replay, with the sweep files of that kind: fpfn_by_median.csv,
// summary.csv, figure4.png ...), and at the top summary_by_kind.csv,
// comparisons.csv, figure4_by_kind.png and its true-pose twin.
#include <cstdint>
#include <filesystem>
#include <optional>
#include <ostream>
#include <string>
#include <vector>

#include "dcabot/analysis/stats.hpp"
#include "dcabot/config/spec.hpp"
#include "dcabot/experiment/run.hpp"

namespace dcabot::experiment {

/// "dca,fuzzy" -> kinds; InputError naming a kind that does not exist.
std::vector<config::ClassifierKind> parse_kinds(const std::string& text);

struct CompareOptions {
  /// Empty: dca, ddca, threshold, fuzzy, and mlp when classifier.mlp.model is set.
  std::vector<config::ClassifierKind> kinds;
  std::filesystem::path out;  ///< empty: <experiment.output>/compare
  int runs{0};                ///< run indices; 0: experiment.runs_per_median
  int jobs{0};                ///< at a time; 0: the number of cores
  bool figures{true};
  std::ostream* log{nullptr};  ///< progress; nullptr: std::cerr
};

/// One kind's final rates over the runs (index = run), robot's and true pose's antigen.
struct KindRates {
  config::ClassifierKind kind{};
  std::vector<std::optional<double>> fp, fn, fp_truepose, fn_truepose;
};

struct CompareResult {
  std::filesystem::path dir;
  int simulated{0};  ///< run indices simulated now (the others' complete folders were reused)
  std::vector<KindRates> rates;
};

CompareResult compare_classifiers(const config::Config& config, const CompareOptions& options);

/// summary_by_kind.csv: kind,measure,n,undefined,mean,sd,ci_lower,ci_upper
/// (measures final_fp_rate, final_fn_rate and their _truepose twins).
std::string summary_by_kind_csv(const std::vector<KindRates>& rates);
/// comparisons.csv: kind,baseline,measure,pairs,mean_difference,ci_lower,
/// ci_upper,p_value,test: each kind against the first (kind - baseline, the
/// sign-flip test's two-sided p, one seed per comparison derived from `seed`).
std::string comparisons_csv(const std::vector<KindRates>& rates, std::uint64_t seed);

}  // namespace dcabot::experiment
