#include "dcabot/classify/threshold.hpp"

namespace dcabot::classify {
namespace {

class Threshold final : public Decider {
 public:
  explicit Threshold(const ThresholdParams& p) : p_(p) {}
  bool anomalous(const dca::Signals& s) override {
    return s.pamp >= p_.pamp_min && s.safe < p_.safe_max;
  }

 private:
  ThresholdParams p_;
};

}  // namespace

std::unique_ptr<Decider> make_threshold(const ThresholdParams& params) {
  return std::make_unique<Threshold>(params);
}

}  // namespace dcabot::classify
