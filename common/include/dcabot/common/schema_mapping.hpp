#pragma once
// `key: value` files with one level of nesting, described by a schema
// (schema.hpp): run.done and run.partial. A strict subset of YAML:
//   # a comment line
//   cycles: 600                                a scalar
//   seeds: {world: 1, behaviour: 2, dca: 3}    a section with .flow = true
//   coverage_area: none  # why                 an absent optional flow section (.note)
//   files:                                     a name -> entry map (a.entries)
//     config.yaml: {bytes: 4833, fnv1a64: 64043b6615dc4bd2}
// A section without .flow is flattened: its keys are the enclosing one's.
// MapWriter writes each key in visit() order. MapReader reads them in any
// order: every key required (but an absent optional section's, with
// .if_set), none unknown, none given twice, each number checked against its
// Field's range, then the visit's rules; each refusal an InputError naming
// `file:line:column: key`.
#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <functional>
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <type_traits>
#include <utility>
#include <vector>

#include "dcabot/common/error.hpp"
#include "dcabot/common/files.hpp"
#include "dcabot/common/schema.hpp"

namespace dcabot::schema {

/// A name -> entry map: `key:` then one indented `name: {...}` line per entry, in order.
template <class T>
using Entries = std::vector<std::pair<std::string, T>>;

/// Why a name of an Entries map is refused, or "" when it is fine.
using NameRule = std::string (*)(const std::string& name);

/// A key and its value, or a mapping of them (flow `{...}`, or block: `key:` and indented lines).
struct MapNode {
  std::string key;
  int line{0};
  int key_column{0};
  int column{0};  ///< the value's
  bool mapping{false};
  std::string scalar;
  std::vector<MapNode> children;
  std::map<std::string, std::size_t, std::less<>>
      index;  ///< key -> child: a long manifest reads in O(n log n)

  const MapNode* find(std::string_view k) const {
    const auto it = index.find(k);
    return it == index.end() ? nullptr : &children[it->second];
  }
  void add(MapNode child) {
    index.emplace(child.key, children.size());
    children.push_back(std::move(child));
  }
};

/// A mapping file's text, parsed; errors name `name`:line:column.
class MapText {
 public:
  MapText(std::string_view text, std::string name) : name_(std::move(name)) {
    int number = 0;
    bool in_block = false;
    while (!text.empty()) {
      const auto end = text.find('\n');
      const std::string_view line = text.substr(0, end);
      text = end == std::string_view::npos ? std::string_view{} : text.substr(end + 1);
      ++number;
      if (!line.empty() && line.front() == '#') continue;
      if (line.substr(0, 2) == "  ") {
        if (!in_block)
          fail(number, 1, "", "an indented line, but no 'key:' line above it opens a mapping");
        entry(root_.children.back(), line.substr(2), number, 3, false);
        continue;
      }
      entry(root_, line, number, 1, true);
      in_block = root_.children.back().mapping && root_.children.back().column == 0;
    }
    const MapNode* manifest = root_.children.empty() ? nullptr : &root_.children.back();
    root_.line = manifest && in_block ? manifest->line : number + 1;
    root_.column = 1;
  }

  const MapNode& root() const { return root_; }
  const std::string& name() const { return name_; }
  [[noreturn]] void fail(int line, int column, const std::string& key,
                         const std::string& why) const {
    throw InputError(located(name_, line, column, key, why));
  }

 private:
  /// "key: value" (or, with `block`, "key:" opening a block mapping) into `parent`.
  void entry(MapNode& parent, std::string_view text, int line, int column, bool block) {
    MapNode node;
    node.line = line;
    node.key_column = column;
    const auto colon = text.find(": ");
    if (colon == std::string_view::npos) {
      if (!block || text.size() < 2 || text.back() != ':')
        fail(line, column, "", "expected 'key: value', got '" + std::string(text) + "'");
      node.key = std::string(text.substr(0, text.size() - 1));
      node.mapping = true;  // column 0: a block mapping, its entries on the lines below
    } else {
      node.key = std::string(text.substr(0, colon));
      node.column = column + static_cast<int>(colon) + 2;
      std::string_view value = text.substr(colon + 2);
      if (const auto note = value.find("  #"); note != std::string_view::npos)
        value = value.substr(0, note);  // a comment
      if (value.empty()) fail(line, node.column, node.key, "no value");
      if (value.front() == '{') {
        flow(node, value);
      } else {
        node.scalar = std::string(value);
      }
    }
    if (node.key.empty()) fail(line, column, "", "a line with an empty key");
    if (parent.find(node.key)) fail(line, column, node.key, "given twice");
    parent.add(std::move(node));
  }

  /// "{k1: v1, k2: v2}" -> node's children.
  void flow(MapNode& node, std::string_view value) {
    node.mapping = true;
    if (value.back() != '}') fail(node.line, node.column, node.key, "expected {key: value, ...}");
    std::string_view rest = value.substr(1, value.size() - 2);
    int at = node.column + 1;
    while (!rest.empty()) {
      const auto comma = rest.find(", ");
      const std::string_view item = rest.substr(0, comma);
      const auto colon = item.find(": ");
      if (colon == std::string_view::npos || colon == 0 || item.find_first_of("{}") != item.npos)
        fail(node.line, at, node.key, "expected 'key: value', got '" + std::string(item) + "'");
      MapNode child;
      child.key = std::string(item.substr(0, colon));
      child.line = node.line;
      child.key_column = at;
      child.column = at + static_cast<int>(colon) + 2;
      child.scalar = std::string(item.substr(colon + 2));
      if (node.find(child.key)) fail(node.line, at, join(node.key, child.key), "given twice");
      node.add(std::move(child));
      if (comma == std::string_view::npos) break;
      rest.remove_prefix(comma + 2);
      at += static_cast<int>(comma) + 2;
    }
  }

  std::string name_;
  MapNode root_;
};

/// The keys a section has in its mapping (a flattened section's keys are its own).
class MapKeys : public ArchiveBase<MapKeys> {
 public:
  template <class T>
  void operator()(T& v, const char* key, const Field& f) {
    if constexpr (Section<T>) {
      if (f.flow)
        keys.emplace_back(key);
      else
        visit(*this, v);
    } else if constexpr (OptionalSection<T>) {
      typename T::value_type s{};
      if (f.flow)
        keys.emplace_back(key);
      else
        visit(*this, s);
    } else {
      keys.emplace_back(key);
    }
  }
  template <class T>
  void entries(Entries<T>&, const char* key, const Field&, NameRule) {
    keys.emplace_back(key);
  }
  std::vector<std::string> keys;
};

/// Writes the fields: `key: value` lines, flow sections `{k: v, ...}`, Entries as indented lines.
class MapWriter : public ArchiveBase<MapWriter> {
 public:
  template <class T>
  void operator()(T& v, const char* key, const Field& f) {
    if constexpr (Section<T>) {
      if (f.flow)
        put(key, flow_text(v));
      else
        visit(*this, v);
    } else if constexpr (OptionalSection<T>) {
      if (v) {
        (*this)(*v, key, f);
      } else if (f.flow && !f.if_set) {
        put(key, std::string("none") + (*f.note ? std::string("  # ") + f.note : ""));
      }
    } else {
      if (f.omit || (f.if_set && v == T{})) return;
      put(key, value_text(v, f));
    }
  }
  template <class T>
  void entries(Entries<T>& v, const char* key, const Field&, NameRule) {
    text += std::string(key) + ":\n";
    for (auto& [name, entry] : v) text += "  " + name + ": " + flow_text(entry) + "\n";
  }
  std::string text;

 private:
  template <class T>
  static std::string flow_text(T& section) {
    MapWriter inner;
    inner.flow_ = true;
    visit(inner, section);
    return "{" + inner.text + "}";
  }
  void put(const char* key, const std::string& value) {
    if (flow_ && !text.empty()) text += ", ";
    text += std::string(key) + ": " + value + (flow_ ? "" : "\n");
  }
  static std::string number(double v, const Field& f) {
    return f.decimals >= 0 ? format_fixed(v, f.decimals) : format_double(v);
  }
  template <class T>
  static std::string value_text(const T& v, const Field& f) {
    if constexpr (std::is_same_v<T, bool>) {
      return v ? "true" : "false";
    } else if constexpr (std::is_same_v<T, double>) {
      return number(v, f);
    } else if constexpr (std::is_same_v<T, std::optional<double>>) {
      return v ? number(*v, f) : "undefined";
    } else if constexpr (std::is_same_v<T, std::string>) {
      return v;
    } else if constexpr (std::is_same_v<T, std::uint64_t>) {
      if (!f.hex) return std::to_string(v);
      std::string hex(16, '0');
      std::uint64_t rest = v;
      for (std::size_t i = 16; i-- > 0; rest >>= 4) hex[i] = "0123456789abcdef"[rest & 15];
      return hex;
    } else {
      static_assert(std::is_same_v<T, int>, "a mapping file holds bool, int, u64, double, text");
      return std::to_string(v);
    }
  }
  bool flow_{false};
};

/// Reads the fields back from a MapText: read(root).
class MapReader : public ArchiveBase<MapReader> {
 public:
  explicit MapReader(const MapText& text) : text_(text), node_(&text.root()) {}

  template <class T>
  void operator()(T& v, const char* key, const Field& f) {
    if constexpr (Section<T>) {
      if (f.flow)
        nested(v, need(key), sub(key));
      else
        visit(*this, v);
    } else if constexpr (OptionalSection<T>) {
      optional_section(v, key, f);
    } else {
      if (f.omit) return;
      const MapNode* n = find(key);
      if (!n && f.if_set) {
        v = T{};
      } else {
        scalar(v, n ? *n : *need(key), key, f);
      }
    }
  }
  template <class T>
  void entries(Entries<T>& v, const char* key, const Field&, NameRule rule) {
    const MapNode* n = need(key);
    if (!n->mapping || n->column != 0)
      text_.fail(n->line, n->key_column, sub(key), "expected a mapping on the lines below");
    v.clear();
    for (const MapNode& e : n->children) {
      if (const std::string why = rule(e.key); !why.empty())
        text_.fail(e.line, e.key_column, sub(key), "'" + e.key + "': " + why);
      if (!e.mapping)
        text_.fail(e.line, e.column, sub(key) + ": " + e.key, "expected {key: value, ...}");
      nested(v.emplace_back(e.key, T{}).second, &e, sub(key) + ": " + e.key + ":");
    }
  }
  void check(bool ok, std::string_view key, std::string_view reason) {
    if (ok) return;
    const MapNode* n = key.empty() ? nullptr : node_->find(key);
    const MapNode& at = n ? *n : *node_;
    text_.fail(at.line, at.column, sub(key), std::string(reason));
  }
  /// The whole text into `root`: a key its visit does not know is refused first.
  template <class T>
  void read(T& root) {
    unknown(*node_, root);
    visit(*this, root);
  }

 private:
  const MapNode* find(std::string_view key) {
    const MapNode* n = node_->find(key);
    return n;
  }
  const MapNode* need(const char* key) {
    const MapNode* n = find(key);
    if (!n)
      text_.fail(node_->line, node_->column, sub(key),
                 "missing" + (present_.empty() ? "" : " (it has " + present_ + ")"));
    return n;
  }
  /// Refuses a key of `node` that section `s` does not have.
  template <class T>
  void unknown(const MapNode& node, T& s) const {
    MapKeys keys;
    visit(keys, s);
    for (const MapNode& c : node.children)
      if (std::find(keys.keys.begin(), keys.keys.end(), c.key) == keys.keys.end())
        text_.fail(c.line, c.key_column, sub(c.key), "unknown key");
  }
  template <class T>
  void nested(T& v, const MapNode* n, std::string path) {
    if (!n->mapping || n->column == 0)
      text_.fail(n->line, n->column == 0 ? n->key_column : n->column, path,
                 "expected {key: value, ...}");
    const MapNode* outer = node_;
    std::string outer_path = std::exchange(path_, std::move(path));
    node_ = n;
    unknown(*n, v);
    visit(*this, v);
    node_ = outer;
    path_ = std::move(outer_path);
  }
  /// A key's path below node_: "seeds.world"; an entry's "files: config.yaml: bytes".
  std::string sub(std::string_view key) const {
    const bool entry = !path_.empty() && path_.back() == ':';
    if (path_.empty() || key.empty())
      return path_.empty() ? std::string(key) : path_.substr(0, path_.size() - (entry ? 1 : 0));
    return path_ + (entry ? " " : ".") + std::string(key);
  }
  template <class T>
  void optional_section(std::optional<T>& v, const char* key, const Field& f) {
    if (f.flow) {
      const MapNode* n = find(key);
      if (!n && f.if_set) return v.reset();
      if (!n) need(key);
      if (!n->mapping && n->scalar == "none") return v.reset();
      if (!n->mapping)
        text_.fail(n->line, n->column, sub(key), "expected {key: value, ...} or none");
      nested(v.emplace(), n, sub(key));
      return;
    }
    MapKeys lister;
    T probe{};
    visit(lister, probe);
    std::string present;
    for (const std::string& k : lister.keys)
      if (present.empty() && node_->find(k)) present = k;
    if (present.empty()) {
      if (!f.if_set) need(lister.keys.front().c_str());
      return v.reset();
    }
    std::string outer = std::exchange(present_, present);
    visit(*this, v.emplace());
    present_ = std::move(outer);
  }

  template <class T>
  void scalar(T& v, const MapNode& n, const char* key, const Field& f) {
    const std::string path = sub(key);
    if (n.mapping) text_.fail(n.line, n.column, path, "expected a single value, not a mapping");
    const std::string& s = n.scalar;
    if constexpr (std::is_same_v<T, bool>) {
      if (s != "true" && s != "false")
        text_.fail(n.line, n.column, path, "expected true or false, got '" + s + "'");
      v = s == "true";
    } else if constexpr (std::is_same_v<T, std::string>) {
      v = s;
    } else if constexpr (std::is_same_v<T, std::optional<double>>) {
      if (s == "undefined") return v.reset();
      v.emplace();
      scalar(*v, n, key, f);
    } else {
      const bool hex = std::is_same_v<T, std::uint64_t> && f.hex;
      const char* what = std::is_floating_point_v<T> ? "a number"
                         : hex                       ? "a hexadecimal integer"
                                                     : "an integer";
      const auto [ptr, ec] = std::is_floating_point_v<T>
                                 ? std::from_chars(s.data(), s.data() + s.size(), v)
                                 : from_int(s, v, hex ? 16 : 10);
      if (ec != std::errc() || ptr != s.data() + s.size() || s.empty())
        text_.fail(n.line, n.column, path, std::string("expected ") + what + ", got '" + s + "'");
      if (!f.range.contains(static_cast<double>(v)))
        text_.fail(n.line, n.column, path,
                   "expected " + bounded(what, f.range, f.unit) + ", got " + s);
    }
  }
  /// "a number in 0..1", "an integer at least 0", "a number above 0 m".
  static std::string bounded(const char* what, const Range& r, const char* unit) {
    if (!std::isfinite(r.min) && !std::isfinite(r.max)) return what;
    const bool both = std::isfinite(r.min) && std::isfinite(r.max);
    return std::string(what) + (both ? " in " : " ") + range_text(r, unit);
  }
  template <class T>
  static std::from_chars_result from_int(const std::string& s, T& v, int base) {
    if constexpr (std::is_integral_v<T>)
      return std::from_chars(s.data(), s.data() + s.size(), v, base);
    return {s.data(), std::errc::invalid_argument};
  }

  const MapText& text_;
  const MapNode* node_;
  std::string path_;     ///< the key path of node_, for messages
  std::string present_;  ///< the key that made an optional section present
};

}  // namespace dcabot::schema
