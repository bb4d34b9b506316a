// dcabot compare: a study of classifier.kind at one median (compare.hpp).
#include "dcabot/study/compare.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "dcabot/common/error.hpp"

namespace dcabot::experiment {
namespace fs = std::filesystem;
using config::ClassifierKind;

namespace {

std::string kind_text(ClassifierKind kind) {
  const std::string_view name = schema::choice_name(config::kClassifierKinds, kind);
  return name.empty() ? "unknown" : std::string(name);
}

std::vector<ClassifierKind> default_kinds(const config::Config& c) {
  std::vector<ClassifierKind> kinds{ClassifierKind::dca, ClassifierKind::ddca,
                                    ClassifierKind::threshold, ClassifierKind::fuzzy};
  if (!c.classifier.mlp.model.empty()) kinds.push_back(ClassifierKind::mlp);
  return kinds;
}

}  // namespace

std::vector<ClassifierKind> parse_kinds(const std::string& text) {
  std::vector<ClassifierKind> kinds;
  std::size_t start = 0;
  while (start <= text.size()) {
    const std::size_t end = std::min(text.find(',', start), text.size());
    const std::string name = text.substr(start, end - start);
    bool found = false;
    for (const auto& c : config::kClassifierKinds)
      if (name == c.name) {
        if (std::find(kinds.begin(), kinds.end(), c.value) != kinds.end())
          throw InputError("--kinds: " + name + " is listed twice");
        kinds.push_back(c.value);
        found = true;
      }
    if (!found)
      throw InputError("--kinds: unknown classifier kind '" + name +
                       "' (expected dca, ddca, threshold, fuzzy or mlp, comma-separated)");
    start = end + 1;
  }
  return kinds;
}

config::Config compare_study(const config::Config& base, const CompareOptions& options) {
  if (base.study && !base.study->factors.empty())
    throw InputError(
        "compare: the experiment file has study.factors of its own; add classifier.kind to "
        "them and run `dcabot sweep`");
  const double median = base.dca.migration_median;
  if (median != std::round(median) || median < 1)
    throw InputError(fmt::format(
        "dca.migration.median {} is not a whole number: runs are keyed by integer medians",
        median));
  config::Config c = base;
  config::Factor kinds{"classifier.kind", {}};
  for (ClassifierKind k : options.kinds.empty() ? default_kinds(base) : options.kinds)
    kinds.levels.push_back(kind_text(k));
  // --runs, else the file's (or --set) study.runs, else experiment.runs_per_median.
  const int runs = options.runs > 0 ? options.runs : base.study ? base.study->runs : 0;
  c.study = config::StudySpec{{kinds}, runs};
  c.experiment.medians = {static_cast<int>(median)};
  c.sweep.pairing = config::Pairing::automatic;
  c.experiment.output = (fs::path(c.experiment.output) / "compare").string();  // default folder
  return c;
}

SweepResult compare_classifiers(const config::Config& base, const CompareOptions& options) {
  SweepOptions o;
  o.out = options.out;
  o.jobs = options.jobs;
  o.figures = options.figures;
  o.force = options.force;
  o.log = options.log;
  o.progress = ProgressStyle::lines;
  return sweep(compare_study(base, options), o);
}

}  // namespace dcabot::experiment
