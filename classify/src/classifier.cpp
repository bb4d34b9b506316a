#include "dcabot/classify/classifier.hpp"

#include <utility>

namespace dcabot::classify {

std::string_view kind_name(Kind kind) {
  switch (kind) {
    case Kind::dca:
      return "dca";
    case Kind::ddca:
      return "ddca";
    case Kind::threshold:
      return "threshold";
    case Kind::fuzzy:
      return "fuzzy";
    case Kind::mlp:
      return "mlp";
  }
  return "unknown";
}

namespace {

class DcaClassifier final : public Classifier {
 public:
  DcaClassifier(const dca::Params& params, std::uint64_t seed) : dca_(params, seed) {}
  void cycle(const CycleInput& in, std::vector<dca::Presentation>& out) override {
    const dca::AntigenInput antigen{in.antigen, in.copies, in.origin};
    dca_.cycle(in.t_s, in.signals, in.copies > 0 ? &antigen : nullptr, out);
  }
  void finish(double t_s, std::vector<dca::Presentation>& out) override { dca_.finish(t_s, out); }

 private:
  dca::Dca dca_;
};

class DecidingClassifier final : public Classifier {
 public:
  explicit DecidingClassifier(std::unique_ptr<Decider> decider) : decider_(std::move(decider)) {}
  void cycle(const CycleInput& in, std::vector<dca::Presentation>& out) override {
    // Decide every cycle (a decider with history must see every one), present only with antigen.
    const int context = decider_->anomalous(in.signals) ? 1 : 0;
    for (int i = 0; i < in.copies; ++i)
      out.push_back({in.t_s, kNoCell, in.antigen, in.origin, context});
  }
  void finish(double, std::vector<dca::Presentation>&) override {}

 private:
  std::unique_ptr<Decider> decider_;
};

}  // namespace

std::unique_ptr<Classifier> make_dca(const dca::Params& params, std::uint64_t seed) {
  return std::make_unique<DcaClassifier>(params, seed);
}

std::unique_ptr<Classifier> make_deciding(std::unique_ptr<Decider> decider) {
  return std::make_unique<DecidingClassifier>(std::move(decider));
}

}  // namespace dcabot::classify
