#pragma once
// The DCA beside the behaviours (the paper's Fig. 2): one dca::Dca cycle per
// control cycle, an MCAV table of every presentation so far, and the "MCAVs
// about once a second" clock. Separate from the robot so recorded streams of
// signals and antigen can be replayed through it alone.
#include <cstdint>
#include <optional>
#include <vector>

#include "dcabot/dca/dca.hpp"
#include "dcabot/dca/mcav.hpp"

namespace dcabot::robot {

class Classifier {
 public:
  /// Reports fall due every report_period_s of the cycles' time (the first at
  /// the first cycle at or after first_cycle_t + report_period_s).
  Classifier(const dca::Params& params, std::uint64_t seed, double report_period_s);

  /// One DCA cycle: `copies` copies of `antigen` (none if copies <= 0) enter
  /// the tissue tagged with `origin`. Returns this cycle's presentations,
  /// which are also added to the MCAV table.
  const std::vector<dca::Presentation>& cycle(double t_s, const dca::Signals& signals,
                                              dca::AntigenType antigen, int copies,
                                              std::uint64_t origin);

  /// End of the run (flush_at_end presents what cells still hold).
  const std::vector<dca::Presentation>& finish(double t_s);

  /// True once per report period: after the cycle that reached the period's end.
  bool report_due() const { return report_due_; }
  const dca::McavTable& mcav() const { return mcav_; }
  const std::vector<dca::Presentation>& last_presentations() const { return presented_; }
  std::uint64_t cycles() const { return cycles_; }

 private:
  dca::Dca dca_;
  dca::McavTable mcav_;
  double report_period_s_;
  std::optional<double> next_report_s_;
  bool report_due_{false};
  std::uint64_t cycles_{0};
  std::vector<dca::Presentation> presented_;
};

}  // namespace dcabot::robot
