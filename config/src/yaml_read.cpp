#include "yaml_read.hpp"

#include <algorithm>
#include <charconv>
#include <climits>
#include <utility>

#include "dcabot/common/error.hpp"

#ifndef DCABOT_DATA_DIR
#error "DCABOT_DATA_DIR must name the folder that holds scenarios/"
#endif

namespace dcabot::config::detail {
namespace fs = std::filesystem;

[[noreturn]] void fail_at(const Context& ctx, const YAML::Node& at, const std::string& key,
                          const std::string& what) {
  const bool set = ctx.overridden.count(key) > 0;  // --set study.runs=0
  const YAML::Mark mark = at.IsDefined() ? at.Mark() : YAML::Mark::null_mark();
  if (set || mark.is_null()) throw InputError(located(set ? "--set" : ctx.file, 0, 0, key, what));
  throw InputError(located(ctx.file, mark.line + 1, mark.column + 1, key, what));
}

std::string describe(const YAML::Node& node) {
  if (!node.IsDefined() || node.IsNull()) return "nothing";
  if (node.IsSequence()) return "a list";
  if (node.IsMap()) return "a mapping";
  const std::string& text = node.Scalar();
  if (text.empty()) return "an empty string";
  constexpr std::size_t kShown = 60;  // a message quotes the start of a long value
  return text.size() <= kShown
             ? text
             : text.substr(0, kShown) + "... (" + std::to_string(text.size()) + " bytes)";
}

std::string resolve_path(const std::string& value, const fs::path& base) {
  const fs::path p(value);
  return (p.is_absolute() ? p : fs::absolute(base / p)).lexically_normal().string();
}

fs::path data_dir() { return DCABOT_DATA_DIR; }

bool parse_number(const std::string& text, double& out) {
  const char* begin = text.data();
  if (!text.empty() && text[0] == '+') ++begin;
  const auto [ptr, ec] = std::from_chars(begin, text.data() + text.size(), out);
  return ec == std::errc() && ptr == text.data() + text.size() && std::isfinite(out);
}

bool parse_integer(const std::string& text, long long& out) {
  const char* begin = text.data();
  if (!text.empty() && text[0] == '+') ++begin;
  const auto [ptr, ec] = std::from_chars(begin, text.data() + text.size(), out);
  return ec == std::errc() && ptr == text.data() + text.size();
}

bool parse_boolean(const std::string& text, bool& out) {
  if (text == "true" || text == "True" || text == "TRUE") return out = true, true;
  if (text == "false" || text == "False" || text == "FALSE") return out = false, true;
  return false;
}

Reader::Reader(YAML::Node map, Context& ctx, std::string path)
    : map_(std::move(map)), ctx_(ctx), path_(std::move(path)) {}

bool Reader::from_override(const std::string& full) const {
  for (const auto& given : ctx_.overridden)
    if (full == given || full.rfind(given + ".", 0) == 0 || full.rfind(given + "[", 0) == 0)
      return true;
  return false;
}

void Reader::fail(const YAML::Node& at, std::string_view key, const std::string& what) const {
  const std::string full = schema::join(path_, key);
  if (from_override(full)) throw InputError(located("--set", 0, 0, full, what));
  YAML::Mark mark = YAML::Mark::null_mark();
  if (at.IsDefined()) mark = at.Mark();
  if (mark.is_null() && map_.IsDefined()) mark = map_.Mark();
  if (mark.is_null()) {
    // A section --set created has no place in the file.
    for (const auto& given : ctx_.overridden)
      if (given.rfind(full + ".", 0) == 0) throw InputError(located("--set", 0, 0, full, what));
    throw InputError(located(ctx_.file, 0, 0, full, what));
  }
  throw InputError(located(ctx_.file, mark.line + 1, mark.column + 1, full, what));
}

void Reader::record(const std::string& key, const YAML::Node& at) const {
  if (!ctx_.locations) return;
  const std::string full = schema::join(path_, key);
  Location where{ctx_.file, 0, 0};
  if (from_override(full)) {
    where.file = "--set";
  } else if (const YAML::Mark mark = at.Mark(); !mark.is_null()) {
    where.line = mark.line + 1;
    where.column = mark.column + 1;
  }
  ctx_.locations->by_key[ctx_.location_prefix + full] = where;
}

YAML::Node Reader::take(const char* key) {
  asked_.emplace_back(key);
  if (!map_.IsMap()) return YAML::Node(YAML::NodeType::Undefined);
  YAML::Node value = std::as_const(map_)[key];
  if (value.IsDefined()) record(key, value);
  return value;
}

void Reader::missing(const char* key, const schema::Field& f) const {
  if (f.required && !absent_) fail(map_, "", std::string("missing key ") + key);
}

void Reader::expect_map(const YAML::Node& n, std::string_view key) const {
  if (!n.IsMap()) fail(n, key, "expected a mapping of keys, got " + describe(n));
}

bool Reader::scalar_ok(const YAML::Node& n, double& out, const schema::Field& f) const {
  double v = 0;
  if (!n.IsScalar() || !parse_number(n.Scalar(), v) || !f.range.contains(v)) return false;
  out = v;
  return true;
}

bool Reader::scalar_ok(const YAML::Node& n, int& out, const schema::Field& f) const {
  long long v = 0;
  if (!n.IsScalar() || !parse_integer(n.Scalar(), v) || v < INT_MIN || v > INT_MAX) return false;
  if (!f.range.contains(static_cast<double>(v))) return false;
  out = static_cast<int>(v);
  return true;
}

bool Reader::scalar_ok(const YAML::Node& n, std::uint64_t& out, const schema::Field&) const {
  if (!n.IsScalar()) return false;
  const std::string& text = n.Scalar();
  const auto [ptr, ec] = std::from_chars(text.data(), text.data() + text.size(), out);
  return ec == std::errc() && ptr == text.data() + text.size();
}

bool Reader::scalar_ok(const YAML::Node& n, bool& out, const schema::Field&) const {
  return n.IsScalar() && parse_boolean(n.Scalar(), out);
}

bool Reader::scalar_ok(const YAML::Node& n, std::string& out, const schema::Field& f) const {
  if (!n.IsScalar() || n.Scalar().size() < f.size.min || n.Scalar().size() > f.size.max)
    return false;
  out = n.Scalar();
  return true;
}

void Reader::path(std::string& v, const char* key, const schema::Field& f) {
  const YAML::Node n = take(key);
  if (!n.IsDefined()) {
    missing(key, f);
    if (!v.empty()) v = resolve_path(v, data_dir());  // a default names a shipped file
    return;
  }
  read(n, key, v, f);
  if (!v.empty()) v = resolve_path(v, ctx_.base_dir);  // "" (where allowed): no file
}

void Reader::file_or_section(ScenarioSpec& s, std::string& file, const char* key,
                             const schema::Field& f) {
  const YAML::Node n = take(key);
  if (n.IsDefined() && n.IsMap()) {
    read(n, key, s, f);
    file.clear();
    return;
  }
  if (n.IsDefined() && (!n.IsScalar() || n.Scalar().empty()))
    fail(n, key, "expected a scenario file name or a mapping of keys, got " + describe(n));
  file = n.IsDefined() ? resolve_path(n.Scalar(), ctx_.base_dir) : resolve_path(file, data_dir());
  std::error_code ec;
  if (fs::is_directory(file, ec)) fail(n, key, file + " is a folder, not a file");
  if (!fs::is_regular_file(file, ec)) fail(n, key, "scenario file not found: " + file);
  read_scenario_file(file, ctx_.locations, s);
}

void Reader::check(bool ok, std::string_view key, std::string_view reason) {
  if (ok || broken_) return;
  const std::string full = schema::join(path_, key);
  const std::string what(reason);
  if (from_override(full)) {
    broken_ = located("--set", 0, 0, full, what);
  } else if (const auto where = ctx_.locations ? ctx_.locations->find(ctx_.location_prefix + full)
                                               : std::nullopt) {
    broken_ = located(where->file, where->line, where->column, full, what);
  } else if (!path_.empty() && map_.IsDefined() && !map_.Mark().is_null()) {
    // Not written anywhere: at the section (never at 1:1 of the file).
    broken_ = located(ctx_.file, map_.Mark().line + 1, map_.Mark().column + 1, full, what);
  } else {
    broken_ = located(ctx_.file, 0, 0, full, what);
  }
}

void Reader::finish() {
  for (const auto& entry : map_.IsMap() ? map_ : YAML::Node(YAML::NodeType::Map)) {
    if (!entry.first.IsScalar())
      fail(entry.first, "", "expected a key name, got " + describe(entry.first));
    const std::string key = entry.first.Scalar();
    if (std::find(asked_.begin(), asked_.end(), key) != asked_.end()) continue;
    const std::string best = schema::nearest(key, asked_);
    fail(entry.first, key,
         best.empty() ? "unknown key" : "unknown key (did you mean '" + best + "'?)");
  }
  if (broken_) throw InputError(*broken_);
}

}  // namespace dcabot::config::detail
