#pragma once
// Strict reading of a YAML mapping into typed fields. Every key that is read
// is remembered; finish() rejects the rest by name. Errors name the file,
// line, column, full key path and what was expected.
#include <yaml-cpp/yaml.h>

#include <cstdint>
#include <functional>
#include <initializer_list>
#include <limits>
#include <memory>
#include <set>
#include <string>
#include <utility>
#include <vector>

namespace dcabot::config::detail {

/// Where values come from: the file, and which key paths --set replaced.
struct Source {
  std::string file;                  ///< as the user named it
  std::set<std::string> overridden;  ///< key paths given on the command line
};

/// An inclusive or exclusive numeric range; `what` is the phrase used in errors.
struct Range {
  double min{-std::numeric_limits<double>::infinity()};
  double max{std::numeric_limits<double>::infinity()};
  bool min_open{false};
  bool max_open{false};
  const char* what{"a number"};
};

Range positive(const char* what = "a positive number");
Range non_negative(const char* what = "a non-negative number");
Range within(double min, double max, const char* what);

class MapReader {
 public:
  /// `node` may be null (absent section: every field keeps its default).
  MapReader(YAML::Node node, std::shared_ptr<const Source> source, std::string path);

  void number(const char* key, double& out, const Range& range = {});
  void integer(const char* key, int& out, long long min, long long max, const char* what);
  void unsigned64(const char* key, std::uint64_t& out);
  void boolean(const char* key, bool& out);
  void string(const char* key, std::string& out, bool allow_empty = false);
  void numbers(const char* key, std::vector<double>& out, const Range& range, std::size_t min_size,
               std::size_t max_size = std::numeric_limits<std::size_t>::max());
  /// The same for a node already at hand (an element of a list); `key` labels it.
  void numbers_of(const YAML::Node& value, const std::string& key, std::vector<double>& out,
                  const Range& range, std::size_t min_size, std::size_t max_size) const;
  void integers(const char* key, std::vector<int>& out, long long min, long long max);

  template <class E>
  void choice(const char* key, E& out, std::initializer_list<std::pair<const char*, E>> options) {
    std::vector<std::pair<std::string, int>> names;
    for (const auto& [name, value] : options) names.emplace_back(name, static_cast<int>(value));
    int chosen = static_cast<int>(out);
    choice_impl(key, chosen, names);
    out = static_cast<E>(chosen);
  }

  /// A nested mapping (absent: an empty reader). Its keys are checked by its own finish().
  MapReader map(const char* key);
  /// A sequence of mappings; `each` reads one element.
  void list(const char* key, const std::function<void(MapReader&, std::size_t)>& each);
  /// The raw node of a key (marks it read); null if absent.
  YAML::Node raw(const char* key);
  bool has(const char* key) const;

  /// Throws for every key that was not read, suggesting the closest known one.
  void finish();

  [[noreturn]] void fail(const YAML::Node& at, const std::string& key,
                         const std::string& what) const;
  [[noreturn]] void fail_here(const std::string& what) const;  ///< at this map
  std::string key_path(const std::string& key) const;
  const std::shared_ptr<const Source>& source() const { return source_; }
  const std::string& path() const { return path_; }

 private:
  YAML::Node scalar(const char* key, const char* what);
  void choice_impl(const char* key, int& chosen,
                   const std::vector<std::pair<std::string, int>>& names);

  YAML::Node node_;
  std::shared_ptr<const Source> source_;
  std::string path_;
  std::set<std::string> read_;
};

/// Text of a scalar as it appeared, for "got ..." in messages.
std::string describe(const YAML::Node& node);

}  // namespace dcabot::config::detail
