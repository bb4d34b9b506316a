// The loader's limits, checked on yaml-cpp's event stream before YAML::Load
// builds a node graph: alias cycles (which the graph would hold and every
// walk of it would follow for ever), alias expansion ("billion laughs"),
// nesting depth, more than one document, and quoted values that run across
// lines. yaml-cpp cannot tell an unterminated quote from a quoted value that
// continues on the next line (both are valid YAML when a later quote closes
// it), so every quoted scalar's source text is scanned from its mark: no
// dcabot key takes a value of more than one line, and one that spans lines
// is refused where it starts.
#include <yaml-cpp/eventhandler.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "dcabot/common/error.hpp"
#include "dcabot/common/files.hpp"
#include "dcabot/common/utf8.hpp"
#include "yaml_read.hpp"

namespace dcabot::config::detail {
namespace {

constexpr std::uint64_t kMaxValues = 200000;  ///< values, each alias counted as its expansion
constexpr std::size_t kMaxDepth = 64;         ///< nested lists and mappings
constexpr std::uintmax_t kMaxFileBytes = 16u << 20;

/// Index of the first character after a node's properties (&anchor, !tag).
std::size_t skip_properties(std::string_view text, std::size_t pos) {
  while (pos < text.size() && (text[pos] == '&' || text[pos] == '!')) {
    while (pos < text.size() && text[pos] != ' ' && text[pos] != '\t' && text[pos] != '\n' &&
           text[pos] != '\r')
      ++pos;
    while (pos < text.size() &&
           (text[pos] == ' ' || text[pos] == '\t' || text[pos] == '\n' || text[pos] == '\r'))
      ++pos;
  }
  return pos;
}

/// Whether the quoted scalar opening at text[pos] closes on the same line.
bool closes_on_its_line(std::string_view text, std::size_t pos) {
  const char quote = text[pos];
  for (std::size_t i = pos + 1; i < text.size(); ++i) {
    const char c = text[i];
    if (c == '\n' || c == '\r') return false;
    if (quote == '"' && c == '\\') {
      if (i + 1 < text.size() && (text[i + 1] == '\n' || text[i + 1] == '\r')) return false;
      ++i;  // an escaped character
    } else if (c == quote) {
      if (quote == '\'' && i + 1 < text.size() && text[i + 1] == '\'') {
        ++i;  // '' is a quote inside a single-quoted value
      } else {
        return true;
      }
    }
  }
  return false;
}

class Limits : public YAML::EventHandler {
 public:
  Limits(std::string_view text, const std::string& name) : text_(text), name_(name) {}

  void OnDocumentStart(const YAML::Mark& mark) override {
    if (++documents_ > 1) refuse(mark, "a second YAML document (---): a file holds one");
  }
  void OnDocumentEnd() override {}
  void OnNull(const YAML::Mark& mark, YAML::anchor_t anchor) override { value(mark, anchor); }
  void OnAlias(const YAML::Mark& mark, YAML::anchor_t anchor) override {
    for (const Open& o : open_)
      if (o.anchor == anchor) refuse(mark, "an alias inside the node it refers to (a cycle)");
    const auto it = sizes_.find(anchor);
    add(mark, it == sizes_.end() ? 1 : it->second);
  }
  void OnScalar(const YAML::Mark& mark, const std::string& tag, YAML::anchor_t anchor,
                const std::string& text) override {
    if (text.find_first_of("\n\r") != std::string::npos)
      refuse(mark, "a value of more than one line (no dcabot key takes one)");
    if (tag != "?" && mark.pos >= 0) {  // not plain: it may be quoted
      const std::size_t start = skip_properties(text_, static_cast<std::size_t>(mark.pos));
      if (start < text_.size() && (text_[start] == '"' || text_[start] == '\'') &&
          !closes_on_its_line(text_, start))
        refuse(mark, "a quoted value runs across lines (is its closing quote missing?)");
    }
    value(mark, anchor);
  }
  void OnSequenceStart(const YAML::Mark& mark, const std::string&, YAML::anchor_t anchor,
                       YAML::EmitterStyle::value) override {
    open(mark, anchor);
  }
  void OnSequenceEnd() override { close(); }
  void OnMapStart(const YAML::Mark& mark, const std::string&, YAML::anchor_t anchor,
                  YAML::EmitterStyle::value) override {
    open(mark, anchor);
  }
  void OnMapEnd() override { close(); }

 private:
  struct Open {
    YAML::anchor_t anchor;
    std::uint64_t values_before;
  };

  [[noreturn]] void refuse(const YAML::Mark& mark, const std::string& what) const {
    throw InputError(located(name_, mark.line + 1, mark.column + 1, "", what));
  }

  void add(const YAML::Mark& mark, std::uint64_t n) {
    values_ += n;
    if (values_ > kMaxValues)
      refuse(mark, "more than " + std::to_string(kMaxValues) +
                       " values (each alias counted as what it repeats)");
  }

  void value(const YAML::Mark& mark, YAML::anchor_t anchor) {
    add(mark, 1);
    if (anchor != YAML::NullAnchor) sizes_[anchor] = 1;
  }

  void open(const YAML::Mark& mark, YAML::anchor_t anchor) {
    const std::uint64_t before = values_;
    add(mark, 1);
    open_.push_back({anchor, before});
    if (open_.size() > kMaxDepth)
      refuse(mark, "lists and mappings nested more than " + std::to_string(kMaxDepth) + " deep");
  }

  void close() {
    const Open o = open_.back();
    open_.pop_back();
    if (o.anchor != YAML::NullAnchor) sizes_[o.anchor] = values_ - o.values_before;
  }

  std::string_view text_;
  const std::string& name_;
  int documents_{0};
  std::uint64_t values_{0};
  std::vector<Open> open_;
  std::map<YAML::anchor_t, std::uint64_t> sizes_;
};

void reject_duplicate_keys(const YAML::Node& node, const std::string& name) {
  if (node.IsMap()) {
    std::set<std::string> keys;
    for (const auto& entry : node) {
      const std::string key = entry.first.IsScalar() ? entry.first.Scalar() : "";
      if (!keys.insert(key).second) {
        const auto mark = entry.first.Mark();
        throw InputError(located(name, mark.line + 1, mark.column + 1, key, "duplicate key"));
      }
      reject_duplicate_keys(entry.second, name);
    }
  } else if (node.IsSequence()) {
    for (const auto& item : node) reject_duplicate_keys(item, name);
  }
}

}  // namespace

namespace {

/// yaml-cpp reads a byte that is not UTF-8 as nothing ("got nothing"): name its place instead.
void refuse_non_utf8(std::string_view text, const std::string& name) {
  const auto at = invalid_utf8_at(text);
  if (!at) return;
  const std::string_view before = text.substr(0, *at);
  const auto line = 1 + std::count(before.begin(), before.end(), '\n');
  const auto line_start = before.rfind('\n');
  const auto column = *at - (line_start == std::string_view::npos ? 0 : line_start + 1) + 1;
  char byte[8];
  std::snprintf(byte, sizeof byte, "0x%02X", static_cast<unsigned char>(text[*at]));
  throw InputError(
      located(name, static_cast<int>(line), static_cast<int>(column), "",
              std::string("not UTF-8 text (byte ") + byte + "): save the file as UTF-8"));
}

}  // namespace

YAML::Node parse_yaml(std::string_view text, const std::string& name) {
  if (text.size() > kMaxFileBytes)
    throw InputError(name + ": larger than 16 MiB; no configuration is that large");
  if (text.substr(0, 3) == "\xEF\xBB\xBF") text.remove_prefix(3);  // a UTF-8 byte order mark
  refuse_non_utf8(text, name);
  const std::string owned(text);
  try {
    std::istringstream in(owned);
    YAML::Parser parser(in);
    Limits limits(owned, name);
    while (parser.HandleNextDocument(limits)) {
    }
    YAML::Node root = YAML::Load(owned);
    reject_duplicate_keys(root, name);
    return root;
  } catch (const YAML::ParserException& e) {
    throw InputError(
        located(name, e.mark.line + 1, e.mark.column + 1, "", "invalid YAML: " + e.msg));
  } catch (const YAML::Exception& e) {
    throw InputError(located(name, 0, 0, "", std::string("invalid YAML: ") + e.what()));
  }
}

std::string read_yaml_file(const std::filesystem::path& file, const std::string& what) {
  namespace fs = std::filesystem;
  std::error_code ec;
  if (fs::is_directory(file, ec)) throw InputError(file.string() + ": is a folder, not a file");
  if (!fs::exists(file, ec)) throw InputError(file.string() + ": " + what + " not found");
  if (!fs::is_regular_file(file, ec))
    throw InputError(file.string() + ": not a regular file (" + what + " expected)");
  if (fs::file_size(file, ec) > kMaxFileBytes)
    throw InputError(file.string() + ": larger than 16 MiB; no configuration is that large");
  return read_file(file);
}

}  // namespace dcabot::config::detail
