// The top level of a sweep folder: sweep.files and the user's files beside it.
#include "dcabot/study/top_files.hpp"

#include <fmt/format.h>
#include <sys/stat.h>

#include <fstream>
#include <set>

#include "dcabot/common/error.hpp"
#include "dcabot/common/files.hpp"
#include "dcabot/record/own_files.hpp"

namespace dcabot::experiment {
namespace fs = std::filesystem;

namespace {

std::set<std::string> read_top_manifest(const fs::path& dir) {
  std::set<std::string> out;
  std::error_code ec;
  if (!fs::is_regular_file(fs::symlink_status(dir / kSweepFilesFile, ec))) return out;
  std::ifstream in(dir / kSweepFilesFile);
  std::string line;
  while (std::getline(in, line))
    if (!line.empty() && line[0] != '#') out.insert(line);
  return out;
}

std::uint64_t inode(const fs::path& path) {
  struct stat st {};
  return ::lstat(path.c_str(), &st) == 0 ? static_cast<std::uint64_t>(st.st_ino) : 0;
}

/// The first folder of every run folder of the design ("M030").
std::set<std::string> top_folders(const Design& design) {
  std::set<std::string> out;
  for (const Job& job : job_list(design)) out.insert(job_folder(design, job).begin()->string());
  return out;
}

bool ends_with(const std::string& s, std::string_view tail) {
  return s.size() >= tail.size() && s.compare(s.size() - tail.size(), tail.size(), tail) == 0;
}

}  // namespace

ForeignFiles foreign_top_files(const fs::path& dir, const Design& design) {
  const std::set<std::string> own = read_top_manifest(dir);
  const std::set<std::string> levels = top_folders(design);
  ForeignFiles out;
  std::error_code ec;
  for (const auto& entry : fs::directory_iterator(dir, ec)) {
    const fs::file_status st = entry.symlink_status(ec);
    if (fs::is_directory(st)) continue;  // levels and cells; merge names the foreign ones
    const std::string name = entry.path().filename().string();
    if (name == "config.yaml" || name == kSweepFilesFile || ends_with(name, ".tmp")) continue;
    if ((fs::is_regular_file(st) && own.count(name)) || levels.count(name)) continue;
    out[name] = inode(entry.path());
  }
  return out;
}

void check_top_files(const fs::path& dir, const ForeignFiles& foreign, bool force,
                     std::ostream& log) {
  if (foreign.empty()) return;
  if (!force)
    throw InputError(fmt::format(
        "{}: not written by dcabot (not in {}); dcabot replaces only its own files at the top of "
        "a sweep folder: move it away, or --force to let dcabot replace it{}",
        (dir / foreign.begin()->first).string(), kSweepFilesFile,
        foreign.size() > 1 ? fmt::format(" (and {} more files)", foreign.size() - 1) : ""));
  for (const auto& [name, ino] : foreign)
    log << fmt::format("merge: {}: not written by dcabot: replaced if merge writes it (--force)\n",
                       (dir / name).string());
}

void record_top_files(const fs::path& dir, const ForeignFiles& foreign_before,
                      const Design& design) {
  const std::set<std::string> levels = top_folders(design);
  std::set<std::string> own;
  std::error_code ec;
  for (const auto& entry : fs::directory_iterator(dir, ec)) {
    if (!fs::is_regular_file(entry.symlink_status(ec))) continue;
    const std::string name = entry.path().filename().string();
    if (name == "config.yaml" || name == kSweepFilesFile || ends_with(name, ".tmp") ||
        levels.count(name))
      continue;
    const auto before = foreign_before.find(name);
    if (before != foreign_before.end() && before->second == inode(entry.path())) continue;
    own.insert(name);
  }
  std::string text =
      "# The files dcabot wrote at the top of this sweep folder, one a line: it replaces only\n"
      "# these (and config.yaml); any other file here is the user's.\n";
  for (const std::string& name : own) text += name + "\n";
  write_file_atomic(dir / kSweepFilesFile, text);
}

}  // namespace dcabot::experiment
