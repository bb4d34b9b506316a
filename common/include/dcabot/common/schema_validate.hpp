#pragma once
// Validation over a struct's visit(): every value in its field's range, size
// and choices, every cross-field rule kept (the DCA checks its parameters
// with it; the YAML reader applies the same fields).
#include <algorithm>
#include <array>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "dcabot/common/files.hpp"
#include "dcabot/common/schema.hpp"

namespace dcabot::schema {
namespace detail {
template <class T>
struct is_array : std::false_type {};
template <class T, std::size_t N>
struct is_array<std::array<T, N>> : std::true_type {};

inline std::string indexed(const std::string& key, std::size_t i) {
  return key + "[" + std::to_string(i) + "]";
}
}  // namespace detail

/// Checks every value against its field's range, size and choices, and every
/// cross-field rule; throws std::invalid_argument("path.key: reason").
class Validator : public ArchiveBase<Validator> {
 public:
  explicit Validator(std::string path) : path_(std::move(path)) {}

  template <class T>
  void operator()(T& v, const char* key, const Field& f) {
    const std::string k = join(path_, key);
    if constexpr (Section<T>) {
      Validator inner(k);
      visit(inner, v);
    } else if constexpr (OptionalSection<T>) {
      if (v) (*this)(*v, key, f);
    } else if constexpr (SectionList<T>) {
      size(v.size(), k, f, "items");
      for (std::size_t i = 0; i < v.size(); ++i) {
        Validator inner(detail::indexed(k, i));
        visit(inner, v[i]);
      }
    } else if constexpr (detail::is_vector<T>::value || detail::is_array<T>::value) {
      if constexpr (detail::is_vector<T>::value) size(v.size(), k, f, "items");
      for (std::size_t i = 0; i < v.size(); ++i) scalar(v[i], detail::indexed(k, i), f);
    } else if constexpr (std::is_same_v<T, std::string>) {
      size(v.size(), k, f, "characters");
    } else {
      scalar(v, k, f);
    }
  }

  template <class E, std::size_t N>
  void choice(E& v, const char* key, const Choice<E> (&names)[N], const Field&) {
    for (const auto& c : names)
      if (c.value == v) return;
    fail(join(path_, key),
         "not one of the named choices (" + std::to_string(static_cast<long long>(v)) + ")");
  }

  template <class T, class V, std::size_t N>
  void one_of(T& v, const char* key, const V (&values)[N], const Field&) {
    if (std::find(std::begin(values), std::end(values), v) == std::end(values))
      fail(join(path_, key), "not one of the allowed values");
  }

  template <class F>
  void group(const char* key, const Field&, F&& fields) {
    Validator inner(join(path_, key));
    fields(inner);
  }

  void check(bool ok, std::string_view key, std::string_view reason) {
    if (!ok) fail(join(path_, key), std::string(reason));
  }

  template <class F>
  void check_with(F&& rule) {
    if (const std::optional<Problem> p = rule()) fail(join(path_, p->key), p->reason);
  }

 private:
  template <class T>
  void scalar(const T& v, const std::string& k, const Field& f) {
    if constexpr (std::is_arithmetic_v<T> && !std::is_same_v<T, bool>) {
      const bool integer = std::is_integral_v<T>;
      const auto value = static_cast<double>(v);
      const bool unbounded = !std::isfinite(f.range.min) && !std::isfinite(f.range.max);
      if (!(unbounded && integer) && !f.range.contains(value))
        fail(k, "expected " + expected(integer ? "an integer" : "a number", f) + ", got " +
                    (integer ? std::to_string(static_cast<long long>(v)) : number_text(value)));
    }
  }

  void size(std::size_t n, const std::string& k, const Field& f, const char* what) const {
    if (n < f.size.min || n > f.size.max)
      fail(k, "expected " + std::to_string(f.size.min) + ".." + std::to_string(f.size.max) + " " +
                  what + ", got " + std::to_string(n));
  }

  [[noreturn]] static void fail(const std::string& key, const std::string& reason) {
    throw std::invalid_argument(key + ": " + reason);
  }

  std::string path_;
};

/// Throws std::invalid_argument naming `prefix.key` and the reason when any
/// value or rule of `s` is out of its schema.
template <class T>
void validate(const T& s, const std::string& prefix) {
  T copy = s;  // visit() takes a mutable struct; validation must not change it
  Validator v(prefix);
  visit(v, copy);
}

}  // namespace dcabot::schema
