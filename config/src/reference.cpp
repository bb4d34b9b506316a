// The README's configuration reference, generated from the schema
// (`dcabot config --reference`; tests/config/reference_test.cpp keeps the
// README equal to it).
#include <fmt/format.h>

#include <cmath>
#include <string>
#include <vector>

#include "dcabot/config/load.hpp"

namespace dcabot::config {
namespace {

const char* level_name(schema::Replay level) {
  switch (level) {
    case schema::Replay::sensors:
      return "sensors";
    case schema::Replay::stream:
      return "stream";
    case schema::Replay::sweep:
      return "sweep";
    default:
      return "world";
  }
}

std::string code(const std::string& text) { return "`" + (text.empty() ? "\"\"" : text) + "`"; }

template <class T>
std::string value_text(const T& v) {
  if constexpr (std::is_same_v<T, double>) {
    return format_double(v);
  } else if constexpr (std::is_same_v<T, bool>) {
    return v ? "true" : "false";
  } else if constexpr (std::is_arithmetic_v<T>) {
    return std::to_string(v);
  } else if constexpr (std::is_same_v<T, std::string>) {
    return v;
  } else if constexpr (std::is_same_v<T, Rgb>) {
    return fmt::format("[{}, {}, {}]", format_double(std::round(v.r * 255 * 1e6) / 1e6),
                       format_double(std::round(v.g * 255 * 1e6) / 1e6),
                       format_double(std::round(v.b * 255 * 1e6) / 1e6));
  } else if constexpr (schema::Section<T>) {
    return "{...}";  // a list item's fields (only an empty list's default is ever shown)
  } else {
    std::string out = "[";
    for (const auto& item : v) out += (out.size() > 1 ? ", " : "") + value_text(item);
    return out + "]";
  }
}

/// The values of a `.tuple` item, e.g. [0, 100].
struct TupleText : schema::ArchiveBase<TupleText> {
  std::string text;
  template <class T>
  void operator()(T& v, const char*, const schema::Field&) {
    text += (text.empty() ? "" : ", ") + value_text(v);
  }
  template <class E, std::size_t N>
  void choice(E& v, const char*, const schema::Choice<E> (&names)[N], const schema::Field&) {
    for (const auto& c : names)
      if (c.value == v) text += (text.empty() ? "" : ", ") + std::string(c.name);
  }
};

/// One table row per key, depth first; list items as `key[].field`.
class Rows : public schema::ArchiveBase<Rows> {
 public:
  Rows(std::string* out, std::string path, schema::Replay level)
      : out_(out), path_(std::move(path)), level_(level) {}

  template <class T>
  void operator()(T& v, const char* key, const schema::Field& f) {
    const schema::Replay level = level_of(f.replay, level_);
    if constexpr (schema::Section<T>) {
      if (f.required) row(key, "section", "required", "", f, level);
      Rows inner(out_, schema::join(path_, key), level);
      visit(inner, v);
    } else if constexpr (schema::OptionalSection<T>) {
      row(key, "section", "none", "may be left out", f, level);
      typename T::value_type fresh{};
      Rows inner(out_, schema::join(path_, key), level);
      visit(inner, fresh);
    } else if constexpr (schema::SectionList<T>) {
      list(v, key, f, level);
    } else {
      row(key, kind<T>(), f.required ? "required" : code(value_text(v)), limits<T>(f), f, level);
    }
  }

  template <class E, std::size_t N>
  void choice(E& v, const char* key, const schema::Choice<E> (&names)[N], const schema::Field& f) {
    std::string all, chosen;
    for (const auto& c : names) {
      all += (all.empty() ? "" : ", ") + code(c.name);
      if (c.value == v) chosen = c.name;
    }
    row(key, "name", f.required ? "required" : code(chosen), all, f, level_of(f.replay, level_));
  }

  template <class T, class V, std::size_t N>
  void one_of(T& v, const char* key, const V (&values)[N], const schema::Field& f) {
    std::string all;
    for (const auto& value : values) all += (all.empty() ? "" : ", ") + code(value_text(T(value)));
    row(key, kind<T>(), f.required ? "required" : code(value_text(v)), all, f,
        level_of(f.replay, level_));
  }

  void path(std::string& v, const char* key, const schema::Field& f) {
    row(key, "path", code(v), "", f, level_of(f.replay, level_));
  }

  template <class S>
  void file_or_section(S&, std::string& file, const char* key, const schema::Field& f) {
    row(key, "path or section", code(file), "see the scenario table", f,
        level_of(f.replay, level_));
  }

  template <class F>
  void group(const char* key, const schema::Field& f, F&& fields) {
    Rows inner(out_, schema::join(path_, key), level_of(f.replay, level_));
    fields(inner);
  }

 private:
  template <class T>
  static std::string kind() {
    if constexpr (std::is_same_v<T, bool>) return "true/false";
    if constexpr (std::is_integral_v<T>) return "integer";
    if constexpr (std::is_floating_point_v<T>) return "number";
    if constexpr (std::is_same_v<T, std::string>) return "text";
    if constexpr (std::is_same_v<T, Rgb>) return "colour";
    if constexpr (std::is_same_v<T, std::vector<int>>) return "integers";
    return "numbers";
  }

  template <class T>
  static std::string limits(const schema::Field& f) {
    const std::string range = schema::range_text(f.range);
    if constexpr (std::is_same_v<T, std::string>) {
      return f.size.min == 0 ? "may be empty" : "";
    } else if constexpr (std::is_same_v<T, Rgb> || std::is_same_v<T, bool>) {
      return std::is_same_v<T, Rgb> ? "each " + range : "";
    } else if constexpr (schema::detail::is_vector<T>::value) {
      return fmt::format("{}..{} items, each {}", f.size.min, f.size.max, range);
    } else if constexpr (schema::detail::is_array<T>::value) {
      return fmt::format("{} items, each {}", std::tuple_size_v<T>, range);
    } else {
      return range == "any" ? "" : range;
    }
  }

  template <class T>
  void list(std::vector<T>& v, const char* key, const schema::Field& f, schema::Replay level) {
    std::string shown;
    if (f.tuple) {
      for (auto& item : v) {
        TupleText t;
        visit(t, item);
        shown += (shown.empty() ? "" : ", ") + ("[" + t.text + "]");
      }
      shown = code("[" + shown + "]");
    } else {
      shown = v.empty() ? "none" : fmt::format("{} items", v.size());
    }
    row(key, f.tuple ? "list of [...]" : "list", shown,
        fmt::format("{}..{} items", f.size.min, f.size.max), f, level);
    T fresh{};
    Rows inner(out_, schema::join(path_, key) + "[]", level);
    visit(inner, fresh);
  }

  void row(const char* key, const std::string& type, const std::string& fallback,
           const std::string& range, const schema::Field& f, schema::Replay level) {
    *out_ += fmt::format("| `{}` | {} | {} | {} | {} | {} | {} |\n", schema::join(path_, key), type,
                         fallback, range, f.unit, level_name(level), f.help);
  }

  std::string* out_;
  std::string path_;
  schema::Replay level_;
};

constexpr const char* kHeader =
    "| key | type | default | range | unit | replay | meaning |\n"
    "|---|---|---|---|---|---|---|\n";

}  // namespace

std::string reference_markdown() {
  std::string out = "An experiment file:\n\n";
  out += kHeader;
  Config config;
  Rows rows(&out, "", schema::Replay::world);
  visit(rows, config);
  out += "\nA scenario file (or the `scenario:` section written inline):\n\n";
  out += kHeader;
  ScenarioSpec scenario;
  Rows scenario_rows(&out, "", schema::Replay::world);
  visit(scenario_rows, scenario);
  return out;
}

}  // namespace dcabot::config
