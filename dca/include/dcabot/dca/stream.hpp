#pragma once
// A recorded stream of signals and antigen, one row per DCA cycle, as read by
// `dcabot dca --signals STREAM.csv`. Format (comma separated, no quoting):
//
//   t_s,pamp,danger,safe,antigen,copies
//   0.1,0,12.5,80,1042,27
//   0.2,0,14,78,,
//
// t_s, pamp, danger, safe: finite decimal numbers; t_s never decreases.
// antigen: a non-negative integer type, or empty: no antigen that cycle.
// copies: an integer in 0..kMaxCopiesPerRow. It may be empty only when antigen is empty;
// when antigen is empty, copies (if given, e.g. by a recorder that writes
// equation 2's count every cycle) must still be valid but is ignored.
// Spaces around fields, a UTF-8 byte order mark, CRLF line ends and blank
// lines at the very end are accepted; a blank line between rows is an error.
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "dcabot/dca/dca.hpp"

namespace dcabot::dca {

inline constexpr std::string_view kStreamHeader = "t_s,pamp,danger,safe,antigen,copies";

/// The most antigen copies one row may hand to the tissue: 1000 times the
/// 102 of equation 2 (a robot standing still); each copy costs the DCA work.
inline constexpr int kMaxCopiesPerRow = 100000;

struct StreamRow {
  double t_s{0};                       ///< time of the cycle, seconds
  Signals signals{};                   ///< the cycle's PAMP, danger and safe
  std::optional<AntigenType> antigen;  ///< empty: no antigen this cycle
  int copies{0};                       ///< copies entering the tissue (0 if no antigen)
  int line{0};                         ///< 1-based line in the file, for messages
};

/// Parses a whole stream. `name` stands for the file in messages. Throws
/// dcabot::InputError as `name:line: column: reason, got "text"`.
std::vector<StreamRow> parse_stream(std::string_view text, const std::string& name);

/// Reads and parses a file; a missing or unreadable file is an InputError too.
std::vector<StreamRow> read_stream(const std::filesystem::path& file);

}  // namespace dcabot::dca
