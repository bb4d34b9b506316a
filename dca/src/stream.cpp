#include "dcabot/dca/stream.hpp"

#include <array>
#include <charconv>
#include <cmath>
#include <fstream>
#include <iterator>
#include <type_traits>

#include "dcabot/common/error.hpp"

namespace dcabot::dca {
namespace {

constexpr std::array<std::string_view, 6> kColumns{"t_s",  "pamp",    "danger",
                                                   "safe", "antigen", "copies"};

std::string_view trim(std::string_view s) {
  const auto first = s.find_first_not_of(" \t\r");
  if (first == std::string_view::npos) return {};
  const auto last = s.find_last_not_of(" \t\r");
  return s.substr(first, last - first + 1);
}

std::vector<std::string_view> split(std::string_view line) {
  std::vector<std::string_view> fields;
  std::size_t start = 0;
  while (true) {
    const auto comma = line.find(',', start);
    fields.push_back(trim(line.substr(start, comma - start)));
    if (comma == std::string_view::npos) return fields;
    start = comma + 1;
  }
}

/// Parses one row's fields; throws InputError naming the column.
class RowParser {
 public:
  RowParser(const std::string& name, int line) : name_(name), line_(line) {}

  [[noreturn]] void fail(std::string_view column, const std::string& what) const {
    throw InputError(located(name_, line_, 0, std::string(column), what));
  }

  double number(std::string_view column, std::string_view text) const {
    double value = 0.0;
    const auto* end = text.data() + text.size();
    const auto result = std::from_chars(text.data(), end, value);
    if (text.empty() || result.ec != std::errc{} || result.ptr != end || !std::isfinite(value)) {
      fail(column, "expected a finite number, got \"" + std::string(text) + "\"");
    }
    return value;
  }

  template <typename Int>
  Int non_negative(std::string_view column, std::string_view text) const {
    Int value = 0;
    const auto* end = text.data() + text.size();
    const auto result = std::from_chars(text.data(), end, value);
    bool ok = !text.empty() && result.ec == std::errc{} && result.ptr == end;
    // from_chars already rejects a leading '-' for unsigned types.
    if constexpr (std::is_signed_v<Int>) ok = ok && value >= 0;
    if (!ok) {
      fail(column, "expected a non-negative integer, got \"" + std::string(text) + "\"");
    }
    return value;
  }

 private:
  const std::string& name_;
  int line_;
};

StreamRow parse_row(std::string_view line, int line_number, const std::string& name) {
  const RowParser parser(name, line_number);
  const auto fields = split(line);
  if (fields.size() < kColumns.size()) {
    parser.fail(kColumns[fields.size()],
                "missing column (expected 6 columns, got " + std::to_string(fields.size()) + ")");
  }
  if (fields.size() > kColumns.size()) {
    parser.fail("", "expected 6 columns, got " + std::to_string(fields.size()));
  }
  StreamRow row;
  row.line = line_number;
  row.t_s = parser.number(kColumns[0], fields[0]);
  row.signals.pamp = parser.number(kColumns[1], fields[1]);
  row.signals.danger = parser.number(kColumns[2], fields[2]);
  row.signals.safe = parser.number(kColumns[3], fields[3]);
  const std::string_view antigen = fields[4];
  const std::string_view copies = fields[5];
  if (antigen.empty()) {
    if (!copies.empty()) parser.non_negative<int>(kColumns[5], copies);  // checked, ignored
    return row;
  }
  row.antigen = parser.non_negative<AntigenType>(kColumns[4], antigen);
  row.copies = parser.non_negative<int>(kColumns[5], copies);
  if (row.copies > kMaxCopiesPerRow)
    parser.fail(kColumns[5], "at most " + std::to_string(kMaxCopiesPerRow) +
                                 " copies in one cycle, got " + std::string(copies));
  return row;
}

/// Lines without their '\n', trailing blank lines dropped.
std::vector<std::string_view> split_lines(std::string_view text) {
  std::vector<std::string_view> lines;
  for (std::size_t start = 0; start < text.size();) {
    const auto newline = text.find('\n', start);
    lines.push_back(text.substr(start, newline - start));
    start = newline == std::string_view::npos ? text.size() : newline + 1;
  }
  while (!lines.empty() && trim(lines.back()).empty()) lines.pop_back();
  return lines;
}

void check_header(const std::vector<std::string_view>& lines, const std::string& name) {
  const std::string expected = "expected \"" + std::string(kStreamHeader) + "\", got ";
  if (lines.empty()) throw InputError(located(name, 1, 0, "header", expected + "an empty file"));
  const std::string_view header = trim(lines[0]);
  if (header != kStreamHeader) {
    throw InputError(located(name, 1, 0, "header", expected + '"' + std::string(header) + '"'));
  }
}

}  // namespace

std::vector<StreamRow> parse_stream(std::string_view text, const std::string& name) {
  if (text.substr(0, 3) == "\xEF\xBB\xBF") text.remove_prefix(3);  // UTF-8 byte order mark
  const std::vector<std::string_view> lines = split_lines(text);
  check_header(lines, name);
  std::vector<StreamRow> rows;
  rows.reserve(lines.size() - 1);
  for (std::size_t i = 1; i < lines.size(); ++i) {
    const int line_number = static_cast<int>(i) + 1;
    if (trim(lines[i]).empty()) {
      throw InputError(located(name, line_number, 0, "", "empty row"));
    }
    StreamRow row = parse_row(lines[i], line_number, name);
    if (!rows.empty() && row.t_s < rows.back().t_s) {
      throw InputError(located(name, line_number, 0, "t_s",
                               "time goes backwards, got \"" + std::string(split(lines[i])[0]) +
                                   "\" after " + std::string(split(lines[i - 1])[0])));
    }
    rows.push_back(row);
  }
  return rows;
}

std::vector<StreamRow> read_stream(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw InputError(located(file.string(), 0, 0, "", "cannot read the signal stream"));
  const std::string text{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
  return parse_stream(text, file.string());
}

}  // namespace dcabot::dca
