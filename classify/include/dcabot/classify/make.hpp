#pragma once
// The classifier beside the behaviours (the paper's Fig. 2): one classify::
// Classifier cycle per control cycle, of the kind config.classifier.kind
// names (the DCA by default). Separate from the robot so recorded streams of
// signals and antigen can be replayed through it alone; what its
// presentations mean (the MCAV table, the FP/FN score) is built from them by
// the recorder and analysis.
#include <cstdint>
#include <memory>
#include <optional>
#include <vector>

#include "dcabot/classify/classifier.hpp"
#include "dcabot/classify/fuzzy.hpp"
#include "dcabot/classify/mlp.hpp"
#include "dcabot/config/spec.hpp"
#include "dcabot/dca/dca.hpp"

namespace dcabot::robot {

/// The files a kind reads (the fuzzy rule base, the trained network), loaded
/// once and shared read-only by every run of a configuration.
struct ClassifierModels {
  std::optional<classify::FuzzyModel> fuzzy;  ///< kind fuzzy
  std::optional<classify::MlpModel> mlp;      ///< kind mlp
  /// What config.classifier.kind needs; InputError at the key's file:line:column
  /// when a file is missing or not a valid rule base or model.
  static ClassifierModels load(const config::Config& config);
};

class Classifier {
 public:
  /// The DCA of `params` (dca.variant as given), as before the classifier section.
  Classifier(const dca::Params& params, std::uint64_t seed);
  /// config.classifier.kind; `seed` is the DCA's (the other kinds draw
  /// nothing). `models` must outlive the classifier; null: loaded here.
  Classifier(const config::Config& config, std::uint64_t seed,
             const ClassifierModels* models = nullptr);

  /// One cycle: `copies` copies of `antigen` (none if copies <= 0) enter
  /// tagged with `origin`. Returns this cycle's presentations.
  const std::vector<dca::Presentation>& cycle(double t_s, const dca::Signals& signals,
                                              dca::AntigenType antigen, int copies,
                                              std::uint64_t origin);

  /// End of the run (flush_at_end presents what DCA cells still hold).
  const std::vector<dca::Presentation>& finish(double t_s);

 private:
  std::shared_ptr<const ClassifierModels> own_;  ///< when loaded here
  std::unique_ptr<classify::Classifier> impl_;
  std::vector<dca::Presentation> presented_;
};

}  // namespace dcabot::robot
