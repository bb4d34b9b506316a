#pragma once
// classifier: which classifier of the antigen the controller (and a replay)
// runs, and the settings of the non-DCA kinds. Every key here is stream-level:
// a stream replay may vary it, so one simulation serves every classifier
// (`dcabot compare`). Added in schema version 2: a configuration that leaves
// the section at its defaults hashes as before.
#include <string>

#include "dcabot/common/schema.hpp"

namespace dcabot::config {

/// dca: the DCA of the dca section, dca.variant as given (classic by default);
/// ddca: the deterministic DCA, whatever dca.variant says; the others decide
/// every cycle from that cycle's signals (classify/).
enum class ClassifierKind { dca, ddca, threshold, fuzzy, mlp };

inline constexpr schema::Choice<ClassifierKind> kClassifierKinds[] = {
    {"dca", ClassifierKind::dca},
    {"ddca", ClassifierKind::ddca},
    {"threshold", ClassifierKind::threshold},
    {"fuzzy", ClassifierKind::fuzzy},
    {"mlp", ClassifierKind::mlp}};

/// The baseline: anomalous when PAMP >= pamp_min and safe < safe_max.
struct ThresholdSpec {
  double pamp_min{20.0};  ///< 0..100
  double safe_max{20.0};  ///< 0..100
};

template <class Archive>
void visit(Archive& a, ThresholdSpec& t) {
  a(t.pamp_min, "pamp_min", {.range = {0, 100}, .help = "anomalous when PAMP is at least this"});
  a(t.safe_max, "safe_max", {.range = {0, 100}, .help = "... and safe is below this"});
}

struct FuzzySpec {
  std::string rules{"classify/rules/default.fll"};  ///< absolute once resolved
  double decision{0.5};                             ///< anomalous above this defuzzified anomaly
};

template <class Archive>
void visit(Archive& a, FuzzySpec& f) {
  a.path(f.rules, "rules",
         {.help = "the Mamdani rule base (FuzzyLite Language), relative to this file"});
  a(f.decision, "decision",
    {.range = {0, 1}, .help = "a cycle is anomalous when the centroid of anomaly exceeds it"});
}

struct MlpSpec {
  std::string model;  ///< `dcabot train`'s output; absolute once resolved; "": none
};

template <class Archive>
void visit(Archive& a, MlpSpec& m) {
  a.path(m.model, "model",
         {.size = {0, 4096},
          .help = "the trained network (dcabot train), relative to this file; needed by kind mlp"});
}

struct ClassifierSpec {
  ClassifierKind kind{ClassifierKind::dca};
  ThresholdSpec threshold{};
  FuzzySpec fuzzy{};
  MlpSpec mlp{};
};

template <class Archive>
void visit(Archive& a, ClassifierSpec& c) {
  a.choice(c.kind, "kind", kClassifierKinds,
           {.help = "dca (dca.variant as given), ddca (the dDCA whatever dca.variant says), "
                    "threshold, fuzzy or mlp"});
  a(c.threshold, "threshold", {.help = "kind threshold"});
  a(c.fuzzy, "fuzzy", {.help = "kind fuzzy (fuzzylite)"});
  a(c.mlp, "mlp", {.help = "kind mlp (OpenCV's ANN_MLP; supervised)"});
  a.check(c.kind != ClassifierKind::mlp || !c.mlp.model.empty(), "mlp.model",
          "kind mlp needs a trained model (dcabot train ... --out model.yml)");
}

}  // namespace dcabot::config
