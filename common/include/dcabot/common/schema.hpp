#pragma once
// One schema per configuration struct (Drake's Serialize(Archive*) is the
// model). Next to each struct a free function
//
//   template <class Archive> void visit(Archive& a, BodySpec& s) {
//     a(s.length_m, "length_m", {.unit = "m", .range = {0.1, 2.0}, .help = "body length"});
//     a(s.inner, "inner", {.help = "a nested struct: it has its own visit()"});
//     a.check(s.front_m < s.length_m, "front_m", "must be less than length_m");
//   }
//
// lists every key once, in file order, with its metadata. Archives walk it
// (each inherits ArchiveBase, below, and overrides what it treats specially):
// the strict YAML reader and the emitter (config/src/yaml_read.hpp,
// yaml_write.hpp), validation (schema_validate.hpp: the DCA's own check),
// the replay classification (schema_replay.hpp: the stream's configuration
// hash), the list of keys (schema_keys.hpp: --set and command-line options),
// the README's reference table (config/src/reference.cpp), and the files a
// run writes: the stream header (schema_lines.hpp) and run.done
// (schema_mapping.hpp, with `a.entries(map, "key", meta, name_rule)`).
//
// What `a(field, key, meta)` accepts: double, int, std::uint64_t, bool,
// std::string, std::vector<double|int>, std::array<double, N>, a struct with
// its own visit() (a nested section), std::optional<struct> (a section that
// may be absent), std::vector<struct> (a list of mappings; `.tuple` writes
// each as [v1, v2, ...]), and types an archive knows (config's Rgb colour).
// Besides:
//   a.choice(e, "key", kNames, meta)     an enum by name (Choice<E> kNames[])
//   a.one_of(v, "key", kValues, meta)    a value from a fixed set
//   a.path(s, "key", meta)               a file name, resolved against the file's folder
//   a.file_or_section(s, file, "key", meta)  a section given inline or as a file name
//   a.group("key", meta, [&](auto& g) { g(p.x, "x", meta); })  a nested mapping of
//                                        fields that live in this struct
//   a.check(ok, "key", "reason")         a cross-field rule; key relative to the section
//   a.check_with([&] { return problem(); })  a rule whose key the data decides
//                                        (std::optional<Problem>); only validating
//                                        archives evaluate it
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <optional>
#include <string>
#include <string_view>
#include <type_traits>
#include <vector>

#include "dcabot/common/files.hpp"

namespace dcabot::schema {

inline constexpr double kUnbounded = std::numeric_limits<double>::infinity();

/// Numeric bounds, inclusive unless marked open. Values are also always finite.
struct Range {
  double min{-kUnbounded};
  double max{kUnbounded};
  bool min_open{false};
  bool max_open{false};

  constexpr bool contains(double v) const {
    if (!(v == v) || v == kUnbounded || v == -kUnbounded) return false;  // NaN, inf
    return (min_open ? v > min : v >= min) && (max_open ? v < max : v <= max);
  }
};

/// Length limits: characters of a string, items of a list.
struct Size {
  std::size_t min{1};
  std::size_t max{4096};
};

/// What a replay may change without simulating again (experiment/replay.hpp).
enum class Replay : std::uint8_t {
  inherit,  ///< the enclosing section's level (the root is `world`)
  world,    ///< the simulated world and robot: no replay may vary it
  sensors,  ///< a replay of the raw sensors (run --record-sensors) may vary it
  stream,   ///< a replay of the recorded stream (stream.bin) may vary it, and so may `sensors`
  sweep,    ///< the sweep's layout, not a run's: left out of what a run depends on
};

/// Everything said about one key besides its name and type.
struct Field {
  const char* unit{""};  ///< "m", "deg/s", ...; "" for a count or a fraction
  Range range{};         ///< numbers; for lists and arrays, each element
  Size size{};           ///< strings and lists
  bool required{false};  ///< the key must be given (no default)
  Replay replay{Replay::inherit};
  bool flow{false};      ///< written on one line: {a: 1, b: 2} (sections, list items)
  bool tuple{false};     ///< list items written as [v1, v2] in field order
  int since{1};          ///< schema version that added the key (see reset_for_replay)
  const char* help{""};  ///< one line for the reference table
  /// Line files (schema_lines.hpp) only: written only when the value is not
  /// its type's default (false, 0), and an absent key reads as that default.
  bool if_set{false};
  /// Line files only: the key is left out (not written, not read: it keeps
  /// its value), for a key that only some files have, as the data decides.
  bool omit{false};
  /// Mapping files (schema_mapping.hpp) only: a number written with this many
  /// decimals (format_fixed); -1: the shortest exact text.
  int decimals{-1};
  /// Mapping files only: an integer written as 16 hexadecimal digits.
  bool hex{false};
  /// Mapping files only: an absent optional section is written `key: none  # note`.
  const char* note{""};
};

/// One name of an enum: `a.choice(p.variant, "variant", kVariants, {...})`.
template <class E>
struct Choice {
  const char* name;
  E value;
};

/// The name `names` gives `value` (empty when it gives none).
template <class E, std::size_t N>
constexpr std::string_view choice_name(const Choice<E> (&names)[N], E value) {
  for (const auto& c : names)
    if (c.value == value) return c.name;
  return {};
}

/// A rule a validating archive found broken: the key (relative to the
/// section the rule was written in) and the reason.
struct Problem {
  std::string key;
  std::string reason;
};

/// What every archive has, inherited (CRTP: `class Lister : public
/// ArchiveBase<Lister>`): choice, one_of and path go to the archive's
/// operator() as plain fields, file_or_section as its section, a group's
/// fields as this struct's own, and the rules are ignored. An archive defines
/// operator()(T&, const char* key, const Field&) and overrides only the
/// members it treats otherwise.
template <class Derived>
class ArchiveBase {
 public:
  template <class E, std::size_t N>
  void choice(E& v, const char* key, const Choice<E> (&)[N], const Field& f) {
    self()(v, key, f);
  }
  template <class T, class V, std::size_t N>
  void one_of(T& v, const char* key, const V (&)[N], const Field& f) {
    self()(v, key, f);
  }
  void path(std::string& v, const char* key, const Field& f) { self()(v, key, f); }
  template <class T>
  void file_or_section(T& s, std::string&, const char* key, const Field& f) {
    self()(s, key, f);
  }
  template <class F>
  void group(const char*, const Field&, F&& fields) {
    fields(self());
  }
  void check(bool, std::string_view, std::string_view) {}
  template <class F>
  void check_with(F&&) {}

 private:
  Derived& self() { return static_cast<Derived&>(*this); }
};

namespace detail {
/// An archive that accepts every call and does nothing; only used to ask
/// whether a type has a visit().
struct Probe : ArchiveBase<Probe> {
  template <class T>
  void operator()(T&, const char*, const Field&) {}
};
template <class T>
struct is_vector : std::false_type {};
template <class T>
struct is_vector<std::vector<T>> : std::true_type {};
template <class T>
struct is_optional : std::false_type {};
template <class T>
struct is_optional<std::optional<T>> : std::true_type {};
}  // namespace detail

/// A struct with its own visit(): a nested section of keys.
template <class T>
concept Section = requires(detail::Probe& a, T& s) {
  visit(a, s);
};

template <class T>
concept SectionList = detail::is_vector<T>::value && Section<typename T::value_type>;

template <class T>
concept OptionalSection = detail::is_optional<T>::value && Section<typename T::value_type>;

/// The level a field has inside a section of level `outer`.
constexpr Replay level_of(Replay own, Replay outer) { return own == Replay::inherit ? outer : own; }

/// A number as a person writes it, exactly: "100000", "0.25", "1e9", "1e-5".
inline std::string number_text(double v) {
  if (std::isfinite(v) && v == std::floor(v) && std::abs(v) < 1e7)
    return std::to_string(static_cast<long long>(v));
  std::string text = format_double(v);  // shortest round trip: "1e+09", "1e-05"
  const auto e = text.find('e');
  if (e == std::string::npos) return text;
  std::string mantissa = text.substr(0, e), exponent = text.substr(e + 1);
  const bool negative = exponent[0] == '-';
  if (exponent[0] == '+' || exponent[0] == '-') exponent.erase(0, 1);
  exponent.erase(0, std::min(exponent.find_first_not_of('0'), exponent.size() - 1));
  return mantissa + "e" + (negative ? "-" : "") + exponent;
}

/// The bounds as people write them, with the shortest exact numbers:
/// "0.1..2 m", "0..1 (1 excluded)", "at least 0", "any".
inline std::string range_text(const Range& r, std::string_view unit = {}) {
  const bool lo = std::isfinite(r.min), hi = std::isfinite(r.max);
  std::string out;
  if (lo && hi) {
    out = number_text(r.min) + ".." + number_text(r.max);
  } else if (lo) {
    out = (r.min_open ? "above " : "at least ") + number_text(r.min);
  } else if (hi) {
    out = (r.max_open ? "below " : "at most ") + number_text(r.max);
  } else {
    out = "any";
  }
  if (!unit.empty() && (lo || hi)) out += std::string(" ") + std::string(unit);
  if (lo && hi && r.min_open && r.max_open) {
    out += " (both ends excluded)";
  } else if (lo && hi && r.min_open) {
    out += " (" + number_text(r.min) + " excluded)";
  } else if (lo && hi && r.max_open) {
    out += " (" + number_text(r.max) + " excluded)";
  }
  return out;
}

/// "a number in 0.1..2 m", "an integer in 1..100000": what a message says was expected.
inline std::string expected(std::string_view what, const Field& f) {
  const bool bounded = std::isfinite(f.range.min) || std::isfinite(f.range.max);
  return std::string(what) + (bounded ? " in " + range_text(f.range, f.unit) : std::string());
}

/// "a.b" joined, for key paths.
inline std::string join(std::string_view path, std::string_view key) {
  if (path.empty()) return std::string(key);
  if (key.empty()) return std::string(path);
  return std::string(path) + "." + std::string(key);
}

}  // namespace dcabot::schema
