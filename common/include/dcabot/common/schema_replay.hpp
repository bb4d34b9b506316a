#pragma once
// The replay classification over a struct's visit(): which keys a replay may
// vary (reset_for_replay, for the stream's configuration hash), and which
// keys newer than the first schema still hold their defaults.
#include <algorithm>
#include <any>
#include <string>
#include <tuple>
#include <utility>
#include <vector>

#include "dcabot/common/schema_validate.hpp"

namespace dcabot::schema {

namespace detail {

/// Each direct field's value of a default-constructed struct, in visit order.
class DefaultValues : public ArchiveBase<DefaultValues> {
 public:
  template <class T>
  void operator()(T& v, const char*, const Field&) {
    values.emplace_back(v);
  }

  std::vector<std::any> values;
};

class Resetter : public ArchiveBase<Resetter> {
 public:
  Resetter(std::vector<std::any> defaults, Replay replay, Replay level, int since, std::string path,
           std::vector<std::string>* omit)
      : defaults_(std::move(defaults)),
        replay_(replay),
        level_(level),
        since_(since),
        path_(std::move(path)),
        omit_(omit) {}

  template <class T>
  void operator()(T& v, const char* key, const Field& f) {
    const std::any& fallback = defaults_.at(next_++);
    const Replay level = level_of(f.replay, level_);
    const int since = std::max(f.since, since_);
    const std::string k = join(path_, key);
    ++fields_;
    if (varies(level)) {
      v = level == Replay::sweep ? T{} : std::any_cast<const T&>(fallback);
      if constexpr (Section<T>) {
        // Its newer keys, at their defaults now, are left out as anywhere else.
        if (level != Replay::sweep && section(v, level, since, k)) omitted(k);
        if (level == Replay::sweep && since > 1) omitted(k);
      } else if (since > 1) {
        omitted(k);  // at its default now: left out as a newer key at its default
      }
    } else if constexpr (Section<T>) {
      if (section(v, level, since, k)) omitted(k);
    } else if constexpr (OptionalSection<T>) {
      if (v) section(*v, level, since, k);
    } else if constexpr (SectionList<T>) {
      if (since > 1 && v.empty()) omitted(k);  // a newer list left empty: as if absent
      for (std::size_t i = 0; i < v.size(); ++i) section(v[i], level, since, indexed(k, i));
    } else {
      if (since > 1 && v == std::any_cast<const T&>(fallback)) omitted(k);
    }
  }

  template <class T>
  void file_or_section(T& s, std::string&, const char* key, const Field& f) {
    ++next_;
    ++fields_;
    section(s, level_of(f.replay, level_), std::max(f.since, since_), join(path_, key));
  }
  /// A group's fields belong to this struct: they take their defaults in order.
  template <class F>
  void group(const char* key, const Field& f, F&& fields) {
    const auto saved = std::tuple(path_, level_, since_);
    path_ = join(path_, key);
    level_ = level_of(f.replay, level_);
    since_ = std::max(f.since, since_);
    fields(*this);
    std::tie(path_, level_, since_) = saved;
  }

  /// Whether every field of this section was left out (a new section at its defaults).
  bool all_omitted() const { return fields_ > 0 && omitted_ == fields_; }

 private:
  bool varies(Replay level) const {
    if (replay_ == Replay::world) return false;  // nothing is reset, only new keys found
    return level == Replay::sweep || level == Replay::stream ||
           (replay_ == Replay::sensors && level == Replay::sensors);
  }

  void omitted(const std::string& key) {
    ++omitted_;
    omit_->push_back(key);
  }

  /// Resets one nested struct; true if all of it is left out.
  template <class S>
  bool section(S& s, Replay level, int since, const std::string& key) {
    S fresh{};
    DefaultValues defaults;
    visit(defaults, fresh);
    const std::size_t mark = omit_->size();
    Resetter inner(std::move(defaults.values), replay_, level, since, key, omit_);
    visit(inner, s);
    if (!inner.all_omitted()) return false;
    omit_->resize(mark);  // the section itself is left out, not each of its keys
    return true;
  }

  std::vector<std::any> defaults_;
  std::size_t next_{0};
  Replay replay_;
  Replay level_;
  int since_;
  std::string path_;
  std::vector<std::string>* omit_;
  std::size_t fields_{0};
  std::size_t omitted_{0};
};

}  // namespace detail

/// Sets every field that a replay at `replay` (Replay::stream or
/// Replay::sensors) may vary to its default (Replay::sweep fields to empty or
/// zero: they are no run's property); Replay::world resets nothing. Returns
/// the keys added after schema version 1 (Field::since > 1) that hold their
/// defaults: written files and hashes leave them out, so the files and hashes
/// of runs made before those keys existed still match.
template <class T>
std::vector<std::string> reset_for_replay(T& root, Replay replay) {
  T fresh{};
  detail::DefaultValues defaults;
  visit(defaults, fresh);
  std::vector<std::string> omit;
  detail::Resetter r(std::move(defaults.values), replay, Replay::world, 1, "", &omit);
  visit(r, root);
  return omit;
}

/// The keys added after schema version 1 that hold their defaults (see above).
template <class T>
std::vector<std::string> new_keys_at_default(const T& root) {
  T copy = root;
  return reset_for_replay(copy, Replay::world);
}

}  // namespace dcabot::schema
