#include "dcabot/robot/classifier.hpp"

#include <stdexcept>

namespace dcabot::robot {

Classifier::Classifier(const dca::Params& params, std::uint64_t seed, double report_period_s)
    : dca_(params, seed), report_period_s_(report_period_s) {
  if (!(report_period_s > 0)) throw std::invalid_argument("Classifier: report period must be > 0");
}

const std::vector<dca::Presentation>& Classifier::cycle(double t_s, const dca::Signals& signals,
                                                        dca::AntigenType antigen, int copies,
                                                        std::uint64_t origin) {
  presented_.clear();
  const dca::AntigenInput input{antigen, copies, origin};
  dca_.cycle(t_s, signals, copies > 0 ? &input : nullptr, presented_);
  for (const dca::Presentation& p : presented_) mcav_.add(p);
  ++cycles_;
  if (!next_report_s_) next_report_s_ = t_s + report_period_s_;
  report_due_ = t_s >= *next_report_s_;
  // Skip whole periods if cycles were sparse, so reports stay on the period grid.
  while (t_s >= *next_report_s_) *next_report_s_ += report_period_s_;
  return presented_;
}

const std::vector<dca::Presentation>& Classifier::finish(double t_s) {
  presented_.clear();
  dca_.finish(t_s, presented_);
  for (const dca::Presentation& p : presented_) mcav_.add(p);
  return presented_;
}

}  // namespace dcabot::robot
