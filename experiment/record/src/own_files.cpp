// The deletion rule (own_files.hpp): a run's own files, a sweep's manifest of
// its top-level files, and the folder lock.
#include "dcabot/record/own_files.hpp"

#include <fcntl.h>
#include <fmt/format.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <fstream>
#include <map>
#include <vector>

#include "dcabot/common/error.hpp"
#include "dcabot/common/files.hpp"
#include "dcabot/record/localisation_log.hpp"
#include "dcabot/record/recorder.hpp"
#include "dcabot/record/run_done.hpp"
#include "dcabot/stream/camera_jpeg.hpp"
#include "dcabot/stream/cycle_stream.hpp"
#include "dcabot/stream/stream_sensors.hpp"

namespace dcabot::experiment {
namespace fs = std::filesystem;

namespace {

/// The names listed under `files:` in dir/marker (run.done, run.partial), if
/// any. Not read_run_done on purpose: a damaged marker's names still count as
/// the run's, so --force never removes a file a run.done listed.
std::vector<std::string> listed_files(const fs::path& marker) {
  std::vector<std::string> out;
  std::error_code ec;
  if (!fs::is_regular_file(fs::symlink_status(marker, ec))) return out;
  std::ifstream in(marker);
  std::string line;
  bool in_files = false;
  while (std::getline(in, line)) {
    if (line == "files:") {
      in_files = true;
    } else if (in_files && line.rfind("  ", 0) == 0) {
      const std::string name = line.substr(2, line.find(": {") - 2);
      if (!name.empty() && name.find('/') == std::string::npos && name != "." && name != "..")
        out.push_back(name);
    }
  }
  return out;
}

/// What `entry` of a run folder is, when it is not the run's: "" when it is.
std::string foreign_kind(const fs::directory_entry& entry, const std::vector<std::string>& listed) {
  std::error_code ec;
  const fs::file_status st = entry.symlink_status(ec);
  if (fs::is_symlink(st)) return "a symbolic link";
  if (fs::is_directory(st)) return "a folder";
  const std::string name = entry.path().filename().string();
  if (!fs::is_regular_file(st)) return "not a regular file";
  if (own_run_file(name) || std::find(listed.begin(), listed.end(), name) != listed.end())
    return {};
  return "not a file dcabot writes in a run folder";
}

void remove_forced(const fs::path& path, std::ostream& log, const char* who) {
  std::error_code ec;
  log << fmt::format("{}: {}: removed (--force)\n", who, path.string());
  fs::remove_all(path, ec);  // a symbolic link itself, never what it points to
  if (ec)
    throw std::runtime_error(fmt::format("cannot remove {}: {}", path.string(), ec.message()));
}

/// Refuses (or, forced, removes) every entry of `dir` that is not the run's.
void check_entries(const fs::path& dir, bool force, std::ostream& log, const char* who);

void check_entries(const fs::path& dir, bool force, std::ostream& log, const char* who) {
  std::vector<std::string> listed = listed_files(dir / kRunDoneFile);
  const std::vector<std::string> partial = listed_files(dir / kRunPartialFile);
  listed.insert(listed.end(), partial.begin(), partial.end());
  std::vector<fs::path> foreign;
  std::string first_kind;
  std::error_code ec;
  for (const auto& entry : fs::directory_iterator(dir, ec)) {
    std::error_code dir_ec;
    if (is_robot_folder(entry.path().filename().string()) &&
        fs::is_directory(entry.symlink_status(dir_ec))) {
      check_entries(entry.path(), force, log, who);  // a fleet's robot: a run folder itself
      continue;
    }
    const std::string kind = foreign_kind(entry, listed);
    if (kind.empty()) continue;
    if (foreign.empty()) first_kind = kind;
    foreign.push_back(entry.path());
  }
  if (ec) throw InputError(fmt::format("{}: cannot list: {}", dir.string(), ec.message()));
  std::sort(foreign.begin(), foreign.end());
  if (foreign.empty()) return;
  if (!force)
    throw InputError(fmt::format(
        "{}: {}{}; dcabot deletes only what it wrote: move it away, or --force to remove it",
        foreign.front().string(), first_kind,
        foreign.size() > 1 ? fmt::format(" (and {} more entries)", foreign.size() - 1) : ""));
  for (const fs::path& path : foreign) remove_forced(path, log, who);
}

}  // namespace

const std::vector<std::string>& run_file_names() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> n{
        "config.yaml",     "fpfn.csv",        "fpfn_truepose.csv", "events.csv",
        kLocalisationFile, kSensorsFile,      kCameraFile,         kRunDoneFile,
        kRunPartialFile,   kErrorFile,        "camera.part.avi",   kJpegFile,
        kJpegIndexFile,    "fpfn_merged.csv", "fleet_fpfn.csv",    "fleet_coverage.csv",
        "radio.csv",       "own_fpfn.csv",    "merged_fpfn.csv",   "contacts.csv"};
    for (const char* f : kRecordedFiles) n.emplace_back(f);
    return n;
  }();
  return names;
}

bool is_robot_folder(const std::string& name) {
  return name.size() > 5 && name.rfind("robot", 0) == 0 &&
         name.find_first_not_of("0123456789", 5) == std::string::npos;
}

bool own_run_file(const std::string& name) {
  for (const std::string& own : run_file_names()) {
    if (name == own || name == own + ".part" || name == own + ".tmp") return true;
  }
  return false;
}

void refuse_links(const fs::path& root, const fs::path& relative) {
  std::error_code ec;
  fs::path path = root;
  for (const fs::path& part : relative) {
    path /= part;
    const fs::file_status st = fs::symlink_status(path, ec);
    if (fs::is_symlink(st))
      throw InputError(fmt::format(
          "{}: a symbolic link inside the output folder; dcabot writes and deletes only below "
          "--out and follows no link there: replace it by a folder",
          path.string()));
    if (!fs::is_directory(st)) return;
  }
}

void check_out_dir(const fs::path& dir) {
  std::error_code ec;
  const fs::file_status st = fs::status(dir, ec);
  if (fs::exists(st) && !fs::is_directory(st))
    throw InputError(fmt::format("{}: --out names a file, not a folder", dir.string()));
}

void check_run_folder(const fs::path& root, const fs::path& relative, bool force, std::ostream& log,
                      const char* who) {
  refuse_links(root, relative);
  std::error_code ec;
  fs::path path = root;
  for (const fs::path& part : relative) {
    path /= part;
    const fs::file_status st = fs::symlink_status(path, ec);
    if (!fs::exists(st)) return;  // nothing there yet
    if (!fs::is_directory(st) && path != root / relative)
      return;  // a file where a level belongs: the run fails to make its folder, nothing deleted
    if (!fs::is_directory(st)) {
      if (!force)
        throw InputError(fmt::format(
            "{}: a file where a run's folder belongs; dcabot deletes only what it wrote: move it "
            "away, or --force to replace it",
            path.string()));
      remove_forced(path, log, who);
      return;
    }
  }
  check_entries(path, force, log, who);
}

void check_out_folder(const fs::path& dir, const std::string& config_yaml, bool force,
                      std::ostream& log, const char* who) {
  check_out_dir(dir);
  std::error_code ec;
  if (!fs::exists(dir, ec)) return;
  check_entries(dir, force, log, who);
  if (!fs::is_regular_file(dir / kRunDoneFile) || !verify_run(dir)) return;
  std::string recorded;
  try {
    recorded = read_file(dir / "config.yaml");
  } catch (const std::exception&) {
  }
  if (recorded == config_yaml) return;
  if (!force)
    throw InputError(fmt::format(
        "{}: holds a complete run made with a different configuration; use another --out, or "
        "--force to replace it",
        (dir / "config.yaml").string()));
  log << fmt::format("{}: {}: a complete run of another configuration: replaced (--force)\n", who,
                     dir.string());
}

FolderLock::FolderLock(const fs::path& dir, const char* who, Share share) {
  fd_ = ::open(dir.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (fd_ < 0)
    throw InputError(
        fmt::format("{}: cannot open the folder: {}", dir.string(), std::strerror(errno)));
  if (::flock(fd_, (share == Share::shared ? LOCK_SH : LOCK_EX) | LOCK_NB) != 0) {
    const int err = errno;
    ::close(fd_);
    fd_ = -1;
    if (err == EWOULDBLOCK)
      throw InputError(fmt::format(
          "{}: another dcabot is writing into this folder (it holds its lock); {} waits for "
          "nobody: let that one finish, or use another --out",
          dir.string(), who));
    throw std::runtime_error(
        fmt::format("{}: cannot lock the folder: {}", dir.string(), std::strerror(err)));
  }
}

FolderLock::~FolderLock() {
  if (fd_ >= 0) ::close(fd_);  // closing the descriptor releases the lock
}

}  // namespace dcabot::experiment
