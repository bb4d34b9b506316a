// run.done's text through its schema (run_done_file.hpp). Needs only common/
// (fuzz/run_done_fuzz.cpp links it alone).
#include "dcabot/record/run_done_file.hpp"

#include "dcabot/common/error.hpp"
#include "dcabot/common/files.hpp"

namespace dcabot::experiment {

std::string manifest_name_problem(const std::string& name) {
  std::string_view file = name;
  // A fleet's robot folders: robot<digits>/NAME, one level down.
  if (const auto slash = file.find('/'); slash != std::string_view::npos) {
    const std::string_view folder = file.substr(0, slash);
    const bool robot = folder.size() > 5 && folder.substr(0, 5) == "robot" &&
                       folder.find_first_not_of("0123456789", 5) == std::string_view::npos;
    if (robot) file = file.substr(slash + 1);
  }
  if (file.find('/') != std::string_view::npos || file.empty() || file == "." || file == "..")
    return "not a file of this folder (a plain name: no '/', not . or ..; or robotN/NAME)";
  return {};
}

std::optional<double> area_fraction(std::uint64_t visited_cells, std::uint64_t free_cells) {
  if (free_cells == 0) return std::nullopt;  // as analysis::AreaCoverage::fraction()
  return static_cast<double>(visited_cells) / static_cast<double>(free_cells);
}

std::string run_done_text(const RunDone& done) {
  RunDone copy = done;
  schema::MapWriter out;
  visit(out, copy);
  return out.text;
}

RunDone parse_run_done(std::string_view text, const std::string& name) {
  const schema::MapText map(text, name);
  const schema::MapNode* files = map.root().find("files");
  if (!files || files->children.empty())
    throw NoManifest(name + ": no manifest (empty, or written by an older dcabot)");
  RunDone done;
  schema::MapReader in(map);
  in.read(done);
  return done;
}

RunDone read_run_done(const std::filesystem::path& file) {
  return parse_run_done(read_file(file), file.string());
}

}  // namespace dcabot::experiment
