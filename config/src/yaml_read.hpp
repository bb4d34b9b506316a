#pragma once
// The strict YAML reader: an archive over the visit() functions of spec.hpp
// and scenario.hpp. Every key it is asked for is remembered; finish()
// rejects the rest by name with "did you mean". Null and empty values are
// errors, never the default. Errors name file:line:column, the full key path
// and what was expected; values that came from --set are blamed on it.
#include <yaml-cpp/yaml.h>

#include <array>
#include <filesystem>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "dcabot/common/schema_keys.hpp"
#include "dcabot/common/schema_validate.hpp"
#include "dcabot/config/locations.hpp"
#include "dcabot/config/spec.hpp"

namespace dcabot::config::detail {

/// What one reading shares: the file, its folder, --set paths, the locations table.
struct Context {
  std::string file;                  ///< as the user named it (messages)
  std::filesystem::path base_dir;    ///< relative paths in the file resolve against it
  std::set<std::string> overridden;  ///< key paths given with --set
  KeyLocations* locations{nullptr};  ///< where each key was written
  std::string location_prefix;       ///< "scenario." for a scenario file read for a config
};

/// parse_config after the text is parsed: `root` (a mapping) with `overrides`
/// applied, read strictly (the tree is changed: overrides in, study out).
Config read_config(YAML::Node& root, const std::string& name, const std::filesystem::path& base_dir,
                   const std::vector<std::string>& overrides);

/// InputError `file:line:column: key: what` at the node (`--set: key: what`
/// when --set gave the key), for the sections read outside a Reader
/// (study, robots).
[[noreturn]] void fail_at(const Context& ctx, const YAML::Node& at, const std::string& key,
                          const std::string& what);
/// Text of a node as it appeared, for "got ..." in messages.
std::string describe(const YAML::Node& node);
/// `value` made absolute against `base` (lexically normal).
std::string resolve_path(const std::string& value, const std::filesystem::path& base);
/// The folder of the shipped data (scenarios/): defaults resolve against it.
std::filesystem::path data_dir();
/// Parses YAML text after the loader's limits (yaml_guard.cpp); errors become InputError.
YAML::Node parse_yaml(std::string_view text, const std::string& name);
/// A YAML file's text, refusing folders, missing and oversized files ("`what` not found").
std::string read_yaml_file(const std::filesystem::path& file, const std::string& what);
/// Applies `key.path=value` overrides (the CLI's --set) to the tree after
/// checking each key against the schema; returns the paths set.
std::set<std::string> apply_overrides(YAML::Node& root, const std::vector<std::string>& overrides);
/// Reads a scenario file's root for a config (messages in that file, locations as scenario.*).
void read_scenario_file(const std::filesystem::path& file, KeyLocations* locations,
                        ScenarioSpec& out);

bool parse_number(const std::string& text, double& out);
bool parse_integer(const std::string& text, long long& out);
bool parse_boolean(const std::string& text, bool& out);

class Reader : public schema::ArchiveBase<Reader> {
 public:
  /// `map` must be a mapping (or undefined: every key takes its default).
  Reader(YAML::Node map, Context& ctx, std::string path);

  template <class T>
  void operator()(T& v, const char* key, const schema::Field& f) {
    const YAML::Node n = take(key);
    if (n.IsDefined()) return read(n, key, v, f);
    missing(key, f);
    if constexpr (schema::Section<T>) {
      // An absent section keeps its defaults, but they are resolved (paths)
      // and completed (after_reading) as a written one's would be.
      Reader inner(YAML::Node(YAML::NodeType::Undefined), ctx_, schema::join(path_, key));
      inner.absent_ = true;
      visit(inner, v);
      inner.finish();
      if constexpr (requires { after_reading(v); }) after_reading(v);
    }
  }

  template <class E, std::size_t N>
  void choice(E& v, const char* key, const schema::Choice<E> (&names)[N], const schema::Field& f) {
    const YAML::Node n = take(key);
    if (!n.IsDefined()) return missing(key, f);
    read_choice(n, key, v, names);
  }

  /// One of `names` from a node (a key's value, or a tuple's item).
  template <class E, std::size_t N>
  void read_choice(const YAML::Node& n, std::string_view key, E& v,
                   const schema::Choice<E> (&names)[N]) {
    std::string all;
    for (const auto& c : names) all += std::string(all.empty() ? "" : ", ") + c.name;
    if (n.IsScalar())
      for (const auto& c : names)
        if (n.Scalar() == c.name) {
          v = c.value;
          return;
        }
    fail(n, key, "expected one of " + all + ", got " + describe(n));
  }

  template <class T, class V, std::size_t N>
  void one_of(T& v, const char* key, const V (&values)[N], const schema::Field& f) {
    const YAML::Node n = take(key);
    if (!n.IsDefined()) return missing(key, f);
    T parsed{};
    std::string all;
    for (const auto& value : values) all += (all.empty() ? "" : ", ") + text_of(value);
    schema::Field any = f;
    any.range = {};
    any.size = {0, 4096};
    if (n.IsScalar() && scalar_ok(n, parsed, any))
      for (const auto& value : values)
        if (parsed == value) {
          v = parsed;
          return;
        }
    fail(n, key, "expected one of " + all + ", got " + describe(n));
  }

  void path(std::string& v, const char* key, const schema::Field& f);
  void file_or_section(ScenarioSpec& s, std::string& file, const char* key, const schema::Field& f);

  template <class F>
  void group(const char* key, const schema::Field& f, F&& fields) {
    const YAML::Node n = take(key);
    if (!n.IsDefined()) missing(key, f);
    if (n.IsDefined()) {
      if (n.IsNull()) fail(n, key, "expected a mapping of keys, got nothing");
      expect_map(n, key);
    }
    Reader inner(n.IsDefined() ? n : YAML::Node(YAML::NodeType::Undefined), ctx_,
                 schema::join(path_, key));
    inner.absent_ = !n.IsDefined();
    fields(inner);
    inner.finish();
  }

  void check(bool ok, std::string_view key, std::string_view reason);

  template <class F>
  void check_with(F&& rule) {
    if (broken_) return;  // one rule broken is enough; the later ones may assume it
    if (const std::optional<schema::Problem> p = rule()) check(false, p->key, p->reason);
  }

  /// Throws for the first key that was not asked for, suggesting the nearest;
  /// then for the first rule check() found broken.
  void finish();

  [[noreturn]] void fail(const YAML::Node& at, std::string_view key, const std::string& what) const;

  /// One value of a tuple item (TupleReader), read as a key of its own.
  template <class T>
  void read_tuple_item(const YAML::Node& n, const std::string& key, T& v, const schema::Field& f) {
    read(n, key, v, f);
  }

 private:
  YAML::Node take(const char* key);
  void missing(const char* key, const schema::Field& f) const;
  void record(const std::string& key, const YAML::Node& at) const;
  void expect_map(const YAML::Node& n, std::string_view key) const;
  bool from_override(const std::string& full) const;

  static std::string text_of(int v) { return std::to_string(v); }
  static std::string text_of(const char* v) { return v; }

  // Scalars: true when `n` holds a valid value within f's limits.
  bool scalar_ok(const YAML::Node& n, double& out, const schema::Field& f) const;
  bool scalar_ok(const YAML::Node& n, int& out, const schema::Field& f) const;
  bool scalar_ok(const YAML::Node& n, std::uint64_t& out, const schema::Field& f) const;
  bool scalar_ok(const YAML::Node& n, bool& out, const schema::Field& f) const;
  bool scalar_ok(const YAML::Node& n, std::string& out, const schema::Field& f) const;

  template <class T>
  static std::string expected_of(const schema::Field& f);

  template <class T>
  void read(const YAML::Node& n, const std::string& key, T& v, const schema::Field& f);

  template <class T>
  void read_list(const YAML::Node& n, const std::string& key, std::vector<T>& v,
                 const schema::Field& f);

  YAML::Node map_;
  Context& ctx_;
  std::string path_;
  std::vector<std::string> asked_;
  std::optional<std::string> broken_;  ///< the first broken rule, reported after unknown keys
  bool absent_{false};                 ///< a section not written: its keys are not required
};

/// Reads the items of a `.tuple` list element ([v1, v2]) into a struct's fields in order.
class TupleReader : public schema::ArchiveBase<TupleReader> {
 public:
  TupleReader(const YAML::Node& seq, Reader& owner, std::string key)
      : seq_(seq), owner_(owner), key_(std::move(key)) {}
  template <class T>
  void operator()(T& v, const char* name, const schema::Field& f);
  template <class E, std::size_t N>
  void choice(E& v, const char* name, const schema::Choice<E> (&names)[N], const schema::Field&) {
    owner_.read_choice(seq_[next_], key_ + "." + name, v, names);
    ++next_;
  }
  std::size_t used() const { return next_; }

 private:
  const YAML::Node& seq_;
  Reader& owner_;
  std::string key_;
  std::size_t next_{0};
};

/// How many fields a struct's visit() declares (a tuple's length).
struct FieldCounter : schema::ArchiveBase<FieldCounter> {
  std::size_t n{0};
  template <class T>
  void operator()(T&, const char*, const schema::Field&) {
    ++n;
  }
};

inline std::string count_text(const schema::Size& s) {
  return s.min == s.max ? std::to_string(s.min)
                        : std::to_string(s.min) + ".." + std::to_string(s.max);
}

template <class T>
std::string Reader::expected_of(const schema::Field& f) {
  using schema::expected;
  if constexpr (std::is_same_v<T, double>) {
    return expected("a number", f);
  } else if constexpr (std::is_same_v<T, int>) {
    return expected("an integer", f);
  } else if constexpr (std::is_same_v<T, std::uint64_t>) {
    return "a non-negative integer";
  } else if constexpr (std::is_same_v<T, bool>) {
    return "true or false";
  } else if constexpr (std::is_same_v<T, std::string>) {
    return std::string(f.size.min > 0 ? "a non-empty text" : "a text") + " of at most " +
           std::to_string(f.size.max) + " bytes";
  } else if constexpr (std::is_same_v<T, Rgb>) {
    return "[r, g, b] with channels " + schema::range_text(f.range);
  } else if constexpr (std::is_same_v<T, std::vector<double>>) {
    return "a list of " + count_text(f.size) + " " + expected("numbers", f);
  } else if constexpr (std::is_same_v<T, std::vector<int>>) {
    return "a list of " + count_text(f.size) + " " + expected("integers", f);
  } else if constexpr (schema::detail::is_array<T>::value) {
    return "a list of " + std::to_string(std::tuple_size_v<T>) + " " + expected("numbers", f);
  } else if constexpr (schema::SectionList<T>) {
    return "a list of " + count_text(f.size) + (f.tuple ? " [..] items" : " mappings");
  } else {
    return "a mapping of keys";
  }
}

template <class T>
void Reader::read(const YAML::Node& n, const std::string& key, T& v, const schema::Field& f) {
  if (n.IsNull()) fail(n, key, "expected " + expected_of<T>(f) + ", got nothing");
  if constexpr (schema::Section<T>) {
    expect_map(n, key);
    Reader inner(n, ctx_, schema::join(path_, key));
    visit(inner, v);
    inner.finish();
    if constexpr (requires { after_reading(v); }) after_reading(v);
  } else if constexpr (schema::OptionalSection<T>) {
    v.emplace();
    read(n, key, *v, f);
  } else if constexpr (schema::detail::is_vector<T>::value) {
    read_list(n, key, v, f);
  } else if constexpr (schema::detail::is_array<T>::value) {
    if (!n.IsSequence() || n.size() != v.size())
      fail(n, key, "expected " + expected_of<T>(f) + ", got " + describe(n));
    for (std::size_t i = 0; i < v.size(); ++i)
      read(n[i], key + "[" + std::to_string(i) + "]", v[i], f);
  } else if constexpr (std::is_same_v<T, Rgb>) {
    std::array<double, 3> rgb{};
    if (!n.IsSequence() || n.size() != 3)
      fail(n, key, "expected " + expected_of<T>(f) + ", got " + describe(n));
    for (std::size_t i = 0; i < 3; ++i) read(n[i], key + "[" + std::to_string(i) + "]", rgb[i], f);
    v = {rgb[0] / 255.0, rgb[1] / 255.0, rgb[2] / 255.0};
  } else {
    if (!scalar_ok(n, v, f)) fail(n, key, "expected " + expected_of<T>(f) + ", got " + describe(n));
  }
}

template <class T>
void Reader::read_list(const YAML::Node& n, const std::string& key, std::vector<T>& v,
                       const schema::Field& f) {
  if (!n.IsSequence() || n.size() < f.size.min || n.size() > f.size.max)
    fail(n, key,
         "expected " + expected_of<std::vector<T>>(f) + ", got " +
             (n.IsSequence() ? std::to_string(n.size()) + " items" : describe(n)));
  std::vector<T> out(n.size());
  for (std::size_t i = 0; i < n.size(); ++i) {
    const std::string item = key + "[" + std::to_string(i) + "]";
    const YAML::Node element = n[i];
    record(item, element);
    if constexpr (schema::Section<T>) {
      if (element.IsNull()) fail(element, item, "expected a list item, got nothing");
      if (f.tuple) {
        FieldCounter count;
        visit(count, out[i]);
        if (!element.IsSequence() || element.size() != count.n)
          fail(element, item,
               "expected a list of " + std::to_string(count.n) + " values, got " +
                   describe(element));
        TupleReader tuple(element, *this, item);
        visit(tuple, out[i]);
      } else {
        read(element, item, out[i], f);
      }
    } else {
      read(element, item, out[i], f);
    }
  }
  v = std::move(out);
}

template <class T>
void TupleReader::operator()(T& v, const char* name, const schema::Field& f) {
  owner_.read_tuple_item(seq_[next_], key_ + "." + name, v, f);
  ++next_;
}

}  // namespace dcabot::config::detail
