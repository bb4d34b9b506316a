#include "dcabot/robot/classifier.hpp"

namespace dcabot::robot {

Classifier::Classifier(const dca::Params& params, std::uint64_t seed) : dca_(params, seed) {}

const std::vector<dca::Presentation>& Classifier::cycle(double t_s, const dca::Signals& signals,
                                                        dca::AntigenType antigen, int copies,
                                                        std::uint64_t origin) {
  presented_.clear();
  const dca::AntigenInput input{antigen, copies, origin};
  dca_.cycle(t_s, signals, copies > 0 ? &input : nullptr, presented_);
  return presented_;
}

const std::vector<dca::Presentation>& Classifier::finish(double t_s) {
  presented_.clear();
  dca_.finish(t_s, presented_);
  return presented_;
}

}  // namespace dcabot::robot
