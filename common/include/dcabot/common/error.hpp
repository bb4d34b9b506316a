#pragma once
// Errors in what the user gave us (a file, a flag, a value): exit status 2.
#include <stdexcept>
#include <string>

namespace dcabot {

/// Thrown for bad input. The message is complete and ready to print, in the
/// form `file:line:column: key.path: expected ..., got ...` where known.
class InputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// `file:line:column: key: what` with the parts that are known (line/column 0 = unknown).
inline std::string located(const std::string& file, int line, int column, const std::string& key,
                           const std::string& what) {
  std::string out = file;
  if (line > 0) out += ":" + std::to_string(line);
  if (line > 0 && column > 0) out += ":" + std::to_string(column);
  out += ": ";
  if (!key.empty()) out += key + ": ";
  return out + what;
}

}  // namespace dcabot
