#pragma once
// The text header of the recorded streams: `key: value` lines, looked up by key.
#include <charconv>
#include <cstdint>
#include <map>
#include <string>
#include <string_view>
#include <utility>

#include "dcabot/common/error.hpp"

namespace dcabot::experiment {

class HeaderFields {
 public:
  HeaderFields(std::string_view text, std::string name) : name_(std::move(name)) {
    while (!text.empty()) {
      const auto end = text.find('\n');
      const std::string_view line = text.substr(0, end);
      text = end == std::string_view::npos ? std::string_view{} : text.substr(end + 1);
      const auto colon = line.find(": ");
      if (colon == std::string_view::npos) {
        if (line.empty() || line.back() != ':') fail("header line without 'key: value'");
        fields_[std::string(line.substr(0, line.size() - 1))] = "";
        continue;
      }
      fields_[std::string(line.substr(0, colon))] = std::string(line.substr(colon + 2));
    }
  }

  bool has(const std::string& key) const { return fields_.count(key) != 0; }
  const std::string& text(const std::string& key) const {
    const auto it = fields_.find(key);
    if (it == fields_.end()) fail("header has no '" + key + "'");
    return it->second;
  }
  std::uint64_t u64(const std::string& key) const {
    const std::string& v = text(key);
    std::uint64_t out = 0;
    const auto [ptr, ec] = std::from_chars(v.data(), v.data() + v.size(), out);
    if (ec != std::errc() || ptr != v.data() + v.size()) fail(key + ": not an integer: " + v);
    return out;
  }
  /// An index (median, run): 0..2^31-1, so it never wraps when made an int.
  int index(const std::string& key) const {
    const std::uint64_t v = u64(key);
    if (v > 2147483647U) fail(key + ": " + std::to_string(v) + " is out of range 0..2147483647");
    return static_cast<int>(v);
  }
  bool boolean(const std::string& key) const {
    const std::string& v = text(key);
    if (v != "true" && v != "false") fail(key + ": expected true or false, got " + v);
    return v == "true";
  }
  double f64(const std::string& key) const {
    const std::string& v = text(key);
    double out = 0;
    const auto [ptr, ec] = std::from_chars(v.data(), v.data() + v.size(), out);
    if (ec != std::errc() || ptr != v.data() + v.size()) fail(key + ": not a number: " + v);
    return out;
  }
  [[noreturn]] void fail(const std::string& why) const {
    throw InputError(name_ + ": stream header: " + why);
  }

 private:
  std::string name_;
  std::map<std::string, std::string> fields_;
};

}  // namespace dcabot::experiment
