#pragma once
// Flat `key: value` files described by a schema (schema.hpp): the stream
// header, its trailer. LineWriter writes each key in visit() order; LineReader
// reads them back, every key required (but `.if_set` and `.omit` ones), each number
// checked against its Field's range, then the visit's rules. Nested sections
// are flattened: their keys are the struct's own.
#include <charconv>
#include <cmath>
#include <cstdint>
#include <map>
#include <string>
#include <string_view>
#include <type_traits>
#include <utility>

#include "dcabot/common/error.hpp"
#include "dcabot/common/files.hpp"
#include "dcabot/common/schema.hpp"

namespace dcabot::schema {

/// The `key: value` lines of a text, looked up by key; errors name `name` and `what`.
class LineFields {
 public:
  LineFields(std::string_view text, std::string name, std::string what)
      : name_(std::move(name)), what_(std::move(what)) {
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
  std::uint64_t u64(const std::string& key) const { return number<std::uint64_t>(key); }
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
  double f64(const std::string& key) const { return number<double>(key); }
  [[noreturn]] void fail(const std::string& why) const {
    throw InputError(name_ + ": " + what_ + ": " + why);
  }

 private:
  template <class T>
  T number(const std::string& key) const {
    const std::string& v = text(key);
    T out{};
    const auto [ptr, ec] = std::from_chars(v.data(), v.data() + v.size(), out);
    if (ec != std::errc() || ptr != v.data() + v.size())
      fail(key + (std::is_integral_v<T> ? ": not an integer: " : ": not a number: ") + v);
    return out;
  }
  std::string name_;
  std::string what_;
  std::map<std::string, std::string> fields_;
};

/// Appends `key: value\\n` per field: numbers exactly (format_double), bools as true/false.
class LineWriter : public ArchiveBase<LineWriter> {
 public:
  template <class T>
  void operator()(T& v, const char* key, const Field& f) {
    if constexpr (Section<T>) {
      visit(*this, v);
    } else {
      if (f.omit || (f.if_set && v == T{})) return;
      text += std::string(key) + ": " + value_text(v) + "\n";
    }
  }
  std::string text;

 private:
  template <class T>
  static std::string value_text(const T& v) {
    if constexpr (std::is_same_v<T, bool>)
      return v ? "true" : "false";
    else if constexpr (std::is_same_v<T, double>)
      return format_double(v);
    else if constexpr (std::is_same_v<T, std::string>)
      return v;
    else
      return std::to_string(v);
  }
};

/// Reads the fields back from `lines`; the visit's rules throw through `lines.fail`.
class LineReader : public ArchiveBase<LineReader> {
 public:
  explicit LineReader(const LineFields& lines) : lines_(lines) {}

  template <class T>
  void operator()(T& v, const char* key, const Field& f) {
    if constexpr (Section<T>) {
      visit(*this, v);
    } else {
      if (f.omit) return;
      if (f.if_set && !lines_.has(key)) {
        v = T{};
        return;
      }
      read(v, key, f);
    }
  }
  void check(bool ok, std::string_view key, std::string_view reason) {
    if (!ok) lines_.fail(std::string(key) + ": " + std::string(reason));
  }

 private:
  template <class T>
  void read(T& v, const char* key, const Field& f) {
    if constexpr (std::is_same_v<T, bool>) {
      v = lines_.boolean(key);
    } else if constexpr (std::is_same_v<T, std::string>) {
      v = lines_.text(key);
    } else if constexpr (std::is_same_v<T, int>) {
      v = lines_.index(key);
      in_range(static_cast<double>(v), key, f, "an integer");
    } else if constexpr (std::is_same_v<T, double>) {
      v = lines_.f64(key);
      in_range(v, key, f);
    } else {
      static_assert(std::is_same_v<T, std::uint64_t>,
                    "a line file holds bool, int, u64, double, text");
      v = lines_.u64(key);
    }
  }
  void in_range(double v, const char* key, const Field& f, const char* what = "a number") const {
    if (f.range.contains(v)) return;
    const bool both = std::isfinite(f.range.min) && std::isfinite(f.range.max);
    lines_.fail(std::string(key) + ": expected " + what + (both ? " in " : " ") +
                range_text(f.range, f.unit) + ", got " + format_double(v));
  }
  const LineFields& lines_;
};

}  // namespace dcabot::schema
