#pragma once
// The DCA alone on a recorded stream (`dcabot dca`): what the paper did to
// verify its implementation. The CLI only reads files and calls these.
#include <cstdint>
#include <functional>
#include <string>
#include <string_view>
#include <vector>

#include "dcabot/dca/dca.hpp"
#include "dcabot/dca/mcav.hpp"
#include "dcabot/dca/stream.hpp"

namespace dcabot::dca {

struct ReplayResult {
  std::vector<Presentation> presentations;  ///< in the order presented (empty when streamed)
  std::uint64_t presented{0};               ///< presentations made
  McavTable mcav;                           ///< per antigen type
  std::uint64_t cycles{0};                  ///< rows replayed
  std::uint64_t copies{0};                  ///< antigen copies that entered the tissue
};

/// One Dca::cycle per row (origin = row index), then Dca::finish at the last
/// row's time. Throws std::invalid_argument for invalid params.
ReplayResult replay(const Params& params, std::uint64_t seed, const std::vector<StreamRow>& rows);

/// Each cycle's presentations, as they are made.
using PresentationSink = std::function<void(const std::vector<Presentation>&)>;

/// The same, streamed: each cycle's presentations go to `sink` and are not
/// kept (only the MCAV table grows), so memory does not grow with the stream.
ReplayResult replay(const Params& params, std::uint64_t seed, const std::vector<StreamRow>& rows,
                    const PresentationSink& sink);

/// The header line of presentations.csv, and one presentation's line (with '\n').
inline constexpr std::string_view kPresentationsHeader = "t_s,cell,antigen,context\n";
std::string presentation_line(const Presentation& p);

/// `t_s,cell,antigen,context` with one line per presentation, in order.
std::string presentations_csv(const std::vector<Presentation>& presentations);

/// `antigen,presentations,mature,mcav`, sorted by antigen (`k_alpha`: and
/// each type's K-alpha, a last column for the dDCA).
std::string mcav_csv(const McavTable& table, bool k_alpha = false);

/// Antigen types whose MCAV is strictly greater than `threshold`.
std::uint64_t count_anomalous(const McavTable& table, double threshold);

}  // namespace dcabot::dca
