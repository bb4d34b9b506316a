#include "yaml_reader.hpp"

#include <fmt/format.h>
#include <algorithm>
#include <charconv>
#include <cmath>
#include <utility>

#include "dcabot/common/error.hpp"
#include "dcabot/common/files.hpp"

namespace dcabot::config::detail {
namespace {

std::size_t edit_distance(const std::string& a, const std::string& b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diagonal = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t above = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (a[i - 1] != b[j - 1] ? 1 : 0)});
      diagonal = above;
    }
  }
  return row[b.size()];
}

bool parse_double(const std::string& text, double& out) {
  if (text == ".inf" || text == ".nan" || text == "-.inf") return false;
  const char* begin = text.data();
  if (!text.empty() && text[0] == '+') ++begin;
  const auto [ptr, ec] = std::from_chars(begin, text.data() + text.size(), out);
  return ec == std::errc() && ptr == text.data() + text.size() && std::isfinite(out);
}

bool parse_int(const std::string& text, long long& out) {
  const char* begin = text.data();
  if (!text.empty() && text[0] == '+') ++begin;
  const auto [ptr, ec] = std::from_chars(begin, text.data() + text.size(), out);
  return ec == std::errc() && ptr == text.data() + text.size();
}

bool in_range(double v, const Range& r) {
  const bool above_min = r.min_open ? v > r.min : v >= r.min;
  const bool below_max = r.max_open ? v < r.max : v <= r.max;
  return above_min && below_max;
}

}  // namespace

Range positive(const char* what) { return {0.0, Range{}.max, true, false, what}; }
Range non_negative(const char* what) { return {0.0, Range{}.max, false, false, what}; }
Range within(double min, double max, const char* what) { return {min, max, false, false, what}; }

std::string describe(const YAML::Node& node) {
  if (!node.IsDefined() || node.IsNull()) return "nothing";
  if (node.IsScalar()) return node.Scalar().empty() ? "an empty string" : node.Scalar();
  if (node.IsSequence()) return "a list";
  return "a mapping";
}

MapReader::MapReader(YAML::Node node, std::shared_ptr<const Source> source, std::string path)
    : node_(std::move(node)), source_(std::move(source)), path_(std::move(path)) {
  if (node_.IsDefined() && !node_.IsNull() && !node_.IsMap())
    fail(node_, "", "expected a mapping of keys, got " + describe(node_));
}

std::string MapReader::key_path(const std::string& key) const {
  if (path_.empty()) return key;
  if (key.empty()) return path_;
  return path_ + "." + key;
}

void MapReader::fail(const YAML::Node& at, const std::string& key, const std::string& what) const {
  const std::string full = key_path(key);
  for (const auto& given : source_->overridden) {
    if (full == given || full.rfind(given + ".", 0) == 0 || full.rfind(given + "[", 0) == 0 ||
        given.rfind(full + ".", 0) == 0)
      throw InputError(located("--set", 0, 0, full, what));  // the value came from the command line
  }
  const YAML::Mark mark = at.IsDefined() ? at.Mark() : node_.Mark();
  const int line = mark.line >= 0 ? mark.line + 1 : 0;
  const int column = mark.column >= 0 ? mark.column + 1 : 0;
  throw InputError(located(source_->file, line, column, full, what));
}

void MapReader::fail_here(const std::string& what) const { fail(node_, "", what); }

bool MapReader::has(const char* key) const {
  return node_.IsMap() && std::as_const(node_)[key].IsDefined() &&
         !std::as_const(node_)[key].IsNull();
}

YAML::Node MapReader::raw(const char* key) {
  read_.insert(key);
  if (!node_.IsMap()) return YAML::Node(YAML::NodeType::Undefined);
  YAML::Node value = std::as_const(node_)[key];
  return value.IsDefined() && !value.IsNull() ? value : YAML::Node(YAML::NodeType::Undefined);
}

YAML::Node MapReader::scalar(const char* key, const char* what) {
  YAML::Node value = raw(key);
  if (value && !value.IsScalar())
    fail(value, key, fmt::format("expected {}, got {}", what, describe(value)));
  return value;
}

void MapReader::number(const char* key, double& out, const Range& range) {
  const YAML::Node value = scalar(key, range.what);
  if (!value) return;
  double parsed = 0;
  if (!parse_double(value.Scalar(), parsed) || !in_range(parsed, range))
    fail(value, key, fmt::format("expected {}, got {}", range.what, describe(value)));
  out = parsed;
}

void MapReader::integer(const char* key, int& out, long long min, long long max, const char* what) {
  const YAML::Node value = scalar(key, what);
  if (!value) return;
  long long parsed = 0;
  if (!parse_int(value.Scalar(), parsed) || parsed < min || parsed > max)
    fail(value, key, fmt::format("expected {}, got {}", what, describe(value)));
  out = static_cast<int>(parsed);
}

void MapReader::unsigned64(const char* key, std::uint64_t& out) {
  const char* what = "a non-negative integer";
  const YAML::Node value = scalar(key, what);
  if (!value) return;
  const std::string& text = value.Scalar();
  std::uint64_t parsed = 0;
  const auto [ptr, ec] = std::from_chars(text.data(), text.data() + text.size(), parsed);
  if (ec != std::errc() || ptr != text.data() + text.size())
    fail(value, key, fmt::format("expected {}, got {}", what, describe(value)));
  out = parsed;
}

void MapReader::boolean(const char* key, bool& out) {
  const YAML::Node value = scalar(key, "true or false");
  if (!value) return;
  const std::string& text = value.Scalar();
  if (text == "true" || text == "True" || text == "TRUE") {
    out = true;
  } else if (text == "false" || text == "False" || text == "FALSE") {
    out = false;
  } else {
    fail(value, key, "expected true or false, got " + describe(value));
  }
}

void MapReader::string(const char* key, std::string& out, bool allow_empty) {
  const YAML::Node value = scalar(key, "a string");
  if (!value) {
    if (!allow_empty && node_.IsMap() && std::as_const(node_)[key].IsDefined())
      fail(std::as_const(node_)[key], key, "expected a non-empty string, got nothing");
    if (allow_empty && node_.IsMap() && std::as_const(node_)[key].IsDefined()) out.clear();
    return;
  }
  if (!allow_empty && value.Scalar().empty()) fail(value, key, "expected a non-empty string");
  out = value.Scalar();
}

void MapReader::numbers(const char* key, std::vector<double>& out, const Range& range,
                        std::size_t min_size, std::size_t max_size) {
  const YAML::Node value = raw(key);
  if (value) numbers_of(value, key, out, range, min_size, max_size);
}

void MapReader::numbers_of(const YAML::Node& value, const std::string& key,
                           std::vector<double>& out, const Range& range, std::size_t min_size,
                           std::size_t max_size) const {
  const std::string count = min_size == max_size ? std::to_string(min_size)
                            : max_size == std::numeric_limits<std::size_t>::max()
                                ? fmt::format("at least {}", min_size)
                                : fmt::format("{} to {}", min_size, max_size);
  if (!value.IsSequence() || value.size() < min_size || value.size() > max_size)
    fail(value, key,
         fmt::format("expected a list of {} ({}), got {}", range.what, count, describe(value)));
  std::vector<double> parsed;
  for (std::size_t i = 0; i < value.size(); ++i) {
    const YAML::Node item = value[i];
    double v = 0;
    if (!item.IsScalar() || !parse_double(item.Scalar(), v) || !in_range(v, range))
      fail(item, fmt::format("{}[{}]", key, i),
           fmt::format("expected {}, got {}", range.what, describe(item)));
    parsed.push_back(v);
  }
  out = std::move(parsed);
}

void MapReader::integers(const char* key, std::vector<int>& out, long long min, long long max) {
  const YAML::Node value = raw(key);
  if (!value) return;
  if (!value.IsSequence()) fail(value, key, "expected a list of integers, got " + describe(value));
  std::vector<int> parsed;
  for (std::size_t i = 0; i < value.size(); ++i) {
    long long v = 0;
    if (!value[i].IsScalar() || !parse_int(value[i].Scalar(), v) || v < min || v > max)
      fail(value[i], fmt::format("{}[{}]", key, i),
           fmt::format("expected an integer in {}..{}, got {}", min, max, describe(value[i])));
    parsed.push_back(static_cast<int>(v));
  }
  out = std::move(parsed);
}

void MapReader::choice_impl(const char* key, int& chosen,
                            const std::vector<std::pair<std::string, int>>& names) {
  std::string all;
  for (const auto& [name, value] : names) all += (all.empty() ? "" : ", ") + name;
  const YAML::Node value = scalar(key, "one of the names");
  if (!value) return;
  for (const auto& [name, v] : names) {
    if (value.Scalar() == name) {
      chosen = v;
      return;
    }
  }
  fail(value, key, fmt::format("expected one of {}, got {}", all, describe(value)));
}

MapReader MapReader::map(const char* key) {
  YAML::Node value = raw(key);
  MapReader child(value, source_, key_path(key));
  if (!value && node_.IsMap() && std::as_const(node_)[key].IsDefined())
    child.node_ = std::as_const(node_)[key];
  return child;
}

void MapReader::list(const char* key, const std::function<void(MapReader&, std::size_t)>& each) {
  const YAML::Node value = raw(key);
  if (!value) return;
  if (!value.IsSequence()) fail(value, key, "expected a list, got " + describe(value));
  for (std::size_t i = 0; i < value.size(); ++i) {
    MapReader element(value[i], source_, fmt::format("{}[{}]", key_path(key), i));
    if (!value[i].IsMap()) element.fail_here("expected a mapping, got " + describe(value[i]));
    each(element, i);
    element.finish();
  }
}

void MapReader::finish() {
  if (!node_.IsMap()) return;
  for (const auto& entry : node_) {
    const std::string key = entry.first.Scalar();
    if (read_.count(key)) continue;
    std::string best;
    std::size_t best_distance = 3;  // suggest only near misses
    for (const auto& known : read_) {
      const std::size_t d = edit_distance(key, known);
      if (d < best_distance) best_distance = d, best = known;
    }
    std::string what = "unknown key";
    if (!best.empty()) what += " (did you mean '" + best + "'?)";
    fail(entry.first, key, what);
  }
}

}  // namespace dcabot::config::detail
