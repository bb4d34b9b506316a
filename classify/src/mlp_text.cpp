#include "mlp_text.hpp"

#include <yaml-cpp/eventhandler.h>
#include <yaml-cpp/yaml.h>

#include <sstream>

#include "dcabot/common/error.hpp"
#include "dcabot/common/files.hpp"

namespace dcabot::classify::detail {
namespace {

/// What check_model_text asks of the events: is the first document's root a
/// mapping, and where does a second document start.
class Shape final : public YAML::EventHandler {
 public:
  bool mapping{false};
  int second_line{0};
  void OnDocumentStart(const YAML::Mark& mark) override {
    ++documents_;
    if (documents_ == 2) second_line = mark.line + 1;
  }
  void OnDocumentEnd() override {}
  void OnNull(const YAML::Mark& /*mark*/, YAML::anchor_t /*anchor*/) override { node(false); }
  void OnAlias(const YAML::Mark& /*mark*/, YAML::anchor_t /*anchor*/) override { node(false); }
  void OnScalar(const YAML::Mark& /*mark*/, const std::string& /*tag*/, YAML::anchor_t /*anchor*/,
                const std::string& /*value*/) override {
    node(false);
  }
  void OnSequenceStart(const YAML::Mark& /*mark*/, const std::string& /*tag*/,
                       YAML::anchor_t /*anchor*/, YAML::EmitterStyle::value /*style*/) override {
    node(false);
  }
  void OnSequenceEnd() override {}
  void OnMapStart(const YAML::Mark& /*mark*/, const std::string& /*tag*/, YAML::anchor_t /*anchor*/,
                  YAML::EmitterStyle::value /*style*/) override {
    node(true);
  }
  void OnMapEnd() override {}

 private:
  void node(bool is_map) {
    if (documents_ == 1 && !seen_root_) mapping = is_map;
    seen_root_ = true;
  }
  int documents_{0};
  bool seen_root_{false};
};

/// "an MLP model", "a model of normal" ("MLP" is said em-el-pee).
std::string indefinite(const std::string& what) {
  return (what.rfind("MLP", 0) == 0 ? "an " : "a ") + what;
}

}  // namespace

std::string read_model_file(const std::filesystem::path& file, const std::string& what) {
  std::error_code ec;
  const std::uintmax_t bytes = std::filesystem::file_size(file, ec);
  if (ec) throw InputError(file.string() + ": cannot read the " + what + ": " + ec.message());
  if (bytes > kMaxModelBytes)
    throw InputError(file.string() + ": " + std::to_string(bytes) + " bytes is larger than any " +
                     what + " (at most " + std::to_string(kMaxModelBytes) + ")");
  try {
    return read_file(file);
  } catch (const std::runtime_error&) {
    throw InputError(file.string() + ": cannot read the " + what);
  }
}

void check_model_text(const std::string& text, const std::string& name, const std::string& what) {
  // OpenCV writes "%YAML:1.0", which standard YAML spells "%YAML 1.0".
  const std::string header = "%YAML:1.0";
  const std::size_t eol = text.find('\n');
  std::string first = text.substr(0, eol);
  if (!first.empty() && first.back() == '\r') first.pop_back();
  if (first != header)
    throw InputError(located(
        name, 1, 1, "",
        indefinite(what) + " opens with the line " + header + " (the file dcabot train writes)"));
  if (text.find('\0') != std::string::npos)
    throw InputError(located(name, 0, 0, "", "a NUL byte: a model is a YAML text file"));
  // The header line blanked, so that yaml-cpp's lines are the file's lines.
  std::istringstream body(eol == std::string::npos ? std::string() : text.substr(eol));
  Shape shape;
  try {
    YAML::Parser parser(body);
    parser.HandleNextDocument(shape);
    // yaml-cpp ends a document where a line is indented less than its
    // mapping, and the rest is a second one, which OpenCV loops on. (Asked
    // once, not in a loop: yaml-cpp 0.7's LoadAll never ends on some input.)
    if (parser.HandleNextDocument(shape))
      throw InputError(located(name, shape.second_line, 0, "",
                               "expected one YAML document, the model's fields"));
  } catch (const YAML::Exception& e) {
    throw InputError(
        located(name, e.mark.line + 1, e.mark.column + 1, "", "not well-formed YAML: " + e.msg));
  }
  if (!shape.mapping)
    throw InputError(located(name, 0, 0, "", "expected a mapping of the model's fields"));
}

}  // namespace dcabot::classify::detail
