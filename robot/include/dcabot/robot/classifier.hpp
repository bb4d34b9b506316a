#pragma once
// The DCA beside the behaviours (the paper's Fig. 2): one dca::Dca cycle per
// control cycle. Separate from the robot so recorded streams of signals and
// antigen can be replayed through it alone; what its presentations mean (the
// MCAV table, the FP/FN score) is built from them by the recorder and analysis.
#include <cstdint>
#include <vector>

#include "dcabot/dca/dca.hpp"

namespace dcabot::robot {

class Classifier {
 public:
  Classifier(const dca::Params& params, std::uint64_t seed);

  /// One DCA cycle: `copies` copies of `antigen` (none if copies <= 0) enter
  /// the tissue tagged with `origin`. Returns this cycle's presentations.
  const std::vector<dca::Presentation>& cycle(double t_s, const dca::Signals& signals,
                                              dca::AntigenType antigen, int copies,
                                              std::uint64_t origin);

  /// End of the run (flush_at_end presents what cells still hold).
  const std::vector<dca::Presentation>& finish(double t_s);

 private:
  dca::Dca dca_;
  std::vector<dca::Presentation> presented_;
};

}  // namespace dcabot::robot
