#pragma once
// Output files are written whole or not at all: to a temporary name beside the
// target, flushed, then renamed, so an interrupted run leaves only whole files.
#include <algorithm>
#include <cerrno>
#include <charconv>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <stdexcept>
#include <string>
#include <string_view>
#include <system_error>

namespace dcabot {

/// Why the last file operation failed: strerror(errno), or "unknown error".
inline std::string last_error_text() {
  const int err = errno;
  return err != 0 ? std::strerror(err) : "unknown error";
}

/// Writes `content` to PATH.tmp, then renames it to `path`. On failure (a full
/// disk, a file too large) PATH.tmp is removed and the message says why.
inline void write_file_atomic(const std::filesystem::path& path, std::string_view content) {
  namespace fs = std::filesystem;
  if (path.has_parent_path()) fs::create_directories(path.parent_path());
  const fs::path temp = path.string() + ".tmp";
  auto fail = [&](const std::string& what) {
    const std::string reason = last_error_text();
    std::error_code ignored;
    fs::remove(temp, ignored);
    throw std::runtime_error(what + temp.string() + ": " + reason);
  };
  std::error_code planted;
  fs::remove(temp, planted);  // a NAME.tmp found here (a link, say) is never written through
  {
    errno = 0;
    std::ofstream out(temp, std::ios::binary | std::ios::trunc);
    if (!out) fail("cannot write ");
    out.write(content.data(), static_cast<std::streamsize>(content.size()));
    out.flush();
    if (!out) fail("write failed: ");
    out.close();
    if (!out) fail("write failed: ");
  }
  std::error_code ec;
  fs::rename(temp, path, ec);
  if (ec) {
    std::error_code ignored;
    fs::remove(temp, ignored);
    throw std::runtime_error("cannot rename " + temp.string() + ": " + ec.message());
  }
}

inline std::string read_file(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error("cannot read " + path.string());
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

/// Shortest text that reads back as the same double ("0.1", "600", "1e-05").
inline std::string format_double(double value) {
  char buffer[32];
  const auto result = std::to_chars(buffer, buffer + sizeof buffer, value);
  return {buffer, result.ptr};
}

/// Fixed decimals, for CSV columns people read (0.125, 3 -> "0.125"; never "-0.000").
/// Every double: up to 309 integer digits (1e308 -> "1000...0"), "inf", "-inf", "nan".
inline std::string format_fixed(double value, int decimals) {
  decimals = std::max(decimals, 0);
  char small[64];  // every value a CSV normally holds
  auto result =
      std::to_chars(small, small + sizeof small, value, std::chars_format::fixed, decimals);
  std::string out;
  if (result.ec == std::errc()) {
    out.assign(small, result.ptr);
  } else {
    // The longest fixed text of a double: sign, 309 digits, point and the decimals.
    out.resize(static_cast<std::size_t>(std::numeric_limits<double>::max_exponent10) + 3 +
               static_cast<std::size_t>(decimals));
    result = std::to_chars(out.data(), out.data() + out.size(), value, std::chars_format::fixed,
                           decimals);
    if (result.ec != std::errc()) throw std::logic_error("format_fixed: no room for the digits");
    out.resize(static_cast<std::size_t>(result.ptr - out.data()));
  }
  if (out.front() == '-' && out.find_first_not_of("-0.") == std::string::npos)
    out.erase(0, 1);  // no negative zero in CSVs
  return out;
}

}  // namespace dcabot
