#pragma once
// Command-line options that stand for a schema key (a struct with a visit()):
// the option's default is the schema's (the bound variable starts at it and
// CLI11 prints it in --help) and the field's range, or each item's for a list,
// is the option's check. No default or range is typed into a command.
#include <CLI/CLI.hpp>

#include <memory>
#include <stdexcept>
#include <string>
#include <string_view>
#include <type_traits>
#include <vector>

#include "dcabot/common/schema_keys.hpp"

namespace dcabot::cli {
namespace detail {

/// Copies the value at key path `target` of a struct into *out (when its type is V).
template <class V>
class ValueAt : public schema::ArchiveBase<ValueAt<V>> {
 public:
  ValueAt(std::string_view target, V* out, bool* found, std::string path = {})
      : target_(target), out_(out), found_(found), path_(std::move(path)) {}

  template <class T>
  void operator()(T& v, const char* key, const schema::Field&) {
    const std::string k = schema::join(path_, key);
    if constexpr (schema::Section<T>) {
      if (target_.starts_with(k + ".")) {
        ValueAt inner(target_, out_, found_, k);
        visit(inner, v);
      }
    } else if constexpr (std::is_same_v<T, V>) {
      if (k == target_) {
        *out_ = v;
        *found_ = true;
      }
    }
  }
  template <class F>
  void group(const char* key, const schema::Field&, F&& fields) {
    ValueAt inner(target_, out_, found_, schema::join(path_, key));
    fields(inner);
  }

 private:
  std::string_view target_;
  V* out_;
  bool* found_;
  std::string path_;
};

}  // namespace detail

/// The key `path` of schema struct S, with its field (std::logic_error if S has none).
template <class S>
const schema::KeyInfo& key_of(std::string_view path) {
  static const std::vector<schema::KeyInfo> keys = schema::keys_of<S>();
  for (const auto& k : keys)
    if (k.path == path) return k;
  throw std::logic_error("no key " + std::string(path) + " in the schema");
}

/// The default of key `path` of schema struct S, as a V (std::logic_error if none).
template <class V, class S>
V default_of(std::string_view path) {
  // On the heap: GCC 12 -O2 otherwise warns maybe-uninitialized on a Config's strings.
  const auto fresh = std::make_unique<S>();
  V out{};
  bool found = false;
  detail::ValueAt<V> walk(path, &out, &found);
  visit(walk, *fresh);
  if (!found) throw std::logic_error("no key " + std::string(path) + " of that type in the schema");
  return out;
}

/// A CLI11 check of one value against a field's range: "expected an integer in 1..1000".
inline CLI::Validator range_check(const schema::KeyInfo& key) {
  const bool integer = key.kind == schema::Kind::integer || key.kind == schema::Kind::integers;
  const schema::Field field = key.field;
  const std::string what = schema::expected(integer ? "an integer" : "a number", field);
  return CLI::Validator(
      [field, integer, what](std::string& text) {
        double v = 0;
        std::size_t used = 0;
        try {
          v = std::stod(text, &used);
        } catch (const std::exception&) {
          used = 0;
        }
        const bool whole = !integer || v == static_cast<double>(static_cast<long long>(v));
        if (used != text.size() || !whole || !field.range.contains(v))
          return "expected " + what + ", got " + text;
        return std::string();
      },
      schema::range_text(field.range, field.unit));
}

/// Adds option `names` for key `path` of schema S, bound to `value`, which the
/// caller has set to the schema's default: CLI11 prints it, and values outside
/// the key's range are refused (exit 2). The help is the schema's unless given.
template <class S, class T>
CLI::Option* add_key_option(CLI::App* sub, const std::string& names, T& value,
                            std::string_view path, std::string help = {}) {
  const schema::KeyInfo& key = key_of<S>(path);
  if (help.empty()) help = key.field.help;
  CLI::Option* option = sub->add_option(names, value, help)->capture_default_str();
  if constexpr (std::is_arithmetic_v<T> || std::is_same_v<T, std::vector<int>> ||
                std::is_same_v<T, std::vector<double>>)
    option->check(range_check(key));
  if constexpr (std::is_same_v<T, std::vector<int>> || std::is_same_v<T, std::vector<double>>)
    option->delimiter(',');
  return option;
}

}  // namespace dcabot::cli
