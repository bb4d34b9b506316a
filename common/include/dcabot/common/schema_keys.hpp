#pragma once
// Every key a struct's visit() declares (for --set, command-line options and
// the reference table), and "did you mean" for near misses.
#include <algorithm>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "dcabot/common/schema_validate.hpp"

namespace dcabot::schema {

/// What kind of value a key takes (for --set and the reference table).
enum class Kind { number, integer, boolean, text, numbers, integers, list, section, choice };

struct KeyInfo {
  std::string path;
  Kind kind{Kind::number};
  Field field{};
  Replay level{Replay::world};
};

/// Every key a struct's visit declares, depth first; lists of sections are
/// keys of their own (their items are not addressed one by one).
class KeyLister : public ArchiveBase<KeyLister> {
 public:
  KeyLister(std::vector<KeyInfo>* out, std::string path, Replay level)
      : out_(out), path_(std::move(path)), level_(level) {}

  template <class T>
  void operator()(T& v, const char* key, const Field& f) {
    const Replay level = level_of(f.replay, level_);
    if constexpr (Section<T>) {
      nested(v, key, f, level);
    } else if constexpr (OptionalSection<T>) {
      typename T::value_type fresh{};
      nested(fresh, key, f, level);
    } else {
      out_->push_back({join(path_, key), kind_of<T>(), f, level});
    }
  }
  template <class E, std::size_t N>
  void choice(E&, const char* key, const Choice<E> (&)[N], const Field& f) {
    out_->push_back({join(path_, key), Kind::choice, f, level_of(f.replay, level_)});
  }
  template <class T>
  void file_or_section(T& s, std::string&, const char* key, const Field& f) {
    nested(s, key, f, level_of(f.replay, level_));
  }
  template <class F>
  void group(const char* key, const Field& f, F&& fields) {
    const Replay level = level_of(f.replay, level_);
    out_->push_back({join(path_, key), Kind::section, f, level});
    KeyLister inner(out_, join(path_, key), level);
    fields(inner);
  }

 private:
  template <class T>
  static constexpr Kind kind_of() {
    if constexpr (std::is_same_v<T, bool>) return Kind::boolean;
    if constexpr (std::is_integral_v<T>) return Kind::integer;
    if constexpr (std::is_floating_point_v<T>) return Kind::number;
    if constexpr (std::is_same_v<T, std::string>) return Kind::text;
    if constexpr (std::is_same_v<T, std::vector<int>>) return Kind::integers;
    if constexpr (std::is_same_v<T, std::vector<double>> || detail::is_array<T>::value)
      return Kind::numbers;
    return Kind::list;
  }

  template <class S>
  void nested(S& s, const char* key, const Field& f, Replay level) {
    out_->push_back({join(path_, key), Kind::section, f, level});
    KeyLister inner(out_, join(path_, key), level);
    visit(inner, s);
  }

  std::vector<KeyInfo>* out_;
  std::string path_;
  Replay level_;
};

/// The keys of a default-constructed T.
template <class T>
std::vector<KeyInfo> keys_of() {
  T fresh{};
  std::vector<KeyInfo> out;
  KeyLister lister(&out, "", Replay::world);
  visit(lister, fresh);
  return out;
}

/// Levenshtein distance, for "did you mean".
inline std::size_t edit_distance(std::string_view a, std::string_view b) {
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

/// The known name nearest to `name` if it is a near miss (at most 2 edits), else "".
inline std::string nearest(std::string_view name, const std::vector<std::string>& known) {
  std::string best;
  std::size_t best_distance = 3;
  for (const auto& k : known) {
    const std::size_t d = edit_distance(name, k);
    if (d < best_distance) best_distance = d, best = k;
  }
  return best;
}

}  // namespace dcabot::schema
