#pragma once
// A strict reader for the CSV files the runner writes: an exact header, a
// fixed number of comma-separated fields, numbers that parse whole. Every
// error is an InputError naming the file and line. It reads a whole text, or
// a stream line by line (memory of one line, for files that grow with a run).
#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <istream>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "dcabot/common/error.hpp"

namespace dcabot::analysis::csv {

class Reader {
 public:
  Reader(std::string_view text, std::string name, std::string_view header)
      : text_(text), name_(std::move(name)) {
    expect_header(header);
  }
  /// Reads `in` one line at a time; `in` must outlive the reader.
  Reader(std::istream& in, std::string name, std::string_view header)
      : in_(&in), name_(std::move(name)) {
    expect_header(header);
  }

  /// Moves to the next data row (blank lines are skipped); false at the end.
  bool next() {
    while (next_line()) {
      if (line_text_.empty()) continue;
      fields_ = split(line_text_);
      if (fields_.size() != columns_) {
        fail("expected " + std::to_string(columns_) + " fields, got " +
             std::to_string(fields_.size()));
      }
      return true;
    }
    return false;
  }

  double number(std::size_t i) const {
    double value = 0;
    parse(i, value, "a number");
    if (!std::isfinite(value))
      fail("column " + std::to_string(i + 1) + ": expected a finite number");
    return value;
  }
  std::uint64_t unsigned_int(std::size_t i) const {
    std::uint64_t value = 0;
    parse(i, value, "a non-negative integer");
    return value;
  }
  std::int64_t signed_int(std::size_t i) const {
    std::int64_t value = 0;
    parse(i, value, "an integer");
    return value;
  }
  /// An empty field is "undefined" (a rate with an empty denominator).
  std::optional<double> optional_number(std::size_t i) const {
    if (fields_[i].empty()) return std::nullopt;
    return number(i);
  }
  std::string_view field(std::size_t i) const { return fields_[i]; }
  int line() const { return line_; }

  [[noreturn]] void fail(const std::string& what) const {
    throw InputError(located(name_, line_, 0, "", what));
  }

 private:
  void expect_header(std::string_view header) {
    if (!next_line() || line_text_ != header) {
      fail("expected header '" + std::string(header) + "', got '" + std::string(line_text_) + "'");
    }
    columns_ = split(header).size();
  }

  bool next_line() {
    if (in_ != nullptr) {
      if (!std::getline(*in_, line_buffer_)) {
        if (in_->bad()) fail("read error");
        return false;
      }
      line_text_ = line_buffer_;
      if (!line_text_.empty() && line_text_.back() == '\r') line_text_.remove_suffix(1);
      ++line_;
      return true;
    }
    if (pos_ >= text_.size()) return false;
    const std::size_t end = std::min(text_.find('\n', pos_), text_.size());
    line_text_ = text_.substr(pos_, end - pos_);
    if (!line_text_.empty() && line_text_.back() == '\r') line_text_.remove_suffix(1);
    pos_ = end + 1;
    ++line_;
    return true;
  }

  static std::vector<std::string_view> split(std::string_view line) {
    std::vector<std::string_view> out;
    std::size_t start = 0;
    while (true) {
      const std::size_t comma = line.find(',', start);
      out.push_back(line.substr(start, comma == std::string_view::npos ? comma : comma - start));
      if (comma == std::string_view::npos) return out;
      start = comma + 1;
    }
  }

  template <typename T>
  void parse(std::size_t i, T& value, const char* what) const {
    const std::string_view f = fields_[i];
    const auto [ptr, ec] = std::from_chars(f.data(), f.data() + f.size(), value);
    if (f.empty() || ec != std::errc() || ptr != f.data() + f.size()) {
      fail("column " + std::to_string(i + 1) + ": expected " + what + ", got '" + std::string(f) +
           "'");
    }
  }

  std::string_view text_;
  std::istream* in_{nullptr};
  std::string line_buffer_;
  std::string name_;
  std::size_t pos_{0};
  int line_{0};
  std::string_view line_text_;
  std::size_t columns_{0};
  std::vector<std::string_view> fields_;
};

}  // namespace dcabot::analysis::csv
