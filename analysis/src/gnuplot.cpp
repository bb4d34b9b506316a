#include <spawn.h>
#include <sys/wait.h>

#include <cerrno>
#include <cstring>
#include <stdexcept>
#include <string>

#include "dcabot/analysis/plot.hpp"

extern char** environ;

namespace dcabot::analysis {
namespace {

// Spawns `program args...` in `dir`; returns the exit status, or -errno when it cannot start.
int spawn_and_wait(const std::string& program, const std::vector<std::string>& args,
                   const std::filesystem::path& dir) {
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  if (!dir.empty()) posix_spawn_file_actions_addchdir_np(&actions, dir.c_str());
  std::vector<std::string> storage{program};
  storage.insert(storage.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (auto& s : storage) argv.push_back(s.data());
  argv.push_back(nullptr);
  pid_t pid = 0;
  const int rc = posix_spawnp(&pid, program.c_str(), &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  if (rc != 0) return -rc;
  int status = 0;
  while (waitpid(pid, &status, 0) < 0) {
    if (errno != EINTR) return -errno;
  }
  return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
}

}  // namespace

std::string gnuplot_label(std::string_view text) {
  std::string out = "\"";
  for (char ch : text) {
    switch (ch) {
      case '_':
      case '^':
      case '@':
      case '&':
      case '~':
      case '{':
      case '}':
        out += "\\\\";  // the string holds \c, which enhanced text reads as a plain c
        out += ch;
        break;
      case '\\':
        out += "\\\\\\\\";  // \\ in the string, a plain \ in enhanced text
        break;
      case '"':
        out += "\\\"";
        break;
      case '\n':
        out += "\\n";
        break;
      default:
        out += ch;
    }
  }
  return out + '"';
}

bool gnuplot_available(const Gnuplot& gnuplot) {
  return spawn_and_wait(gnuplot.program, {"-e", "exit"}, {}) == 0;
}

void run_gnuplot(const std::filesystem::path& script, const Gnuplot& gnuplot) {
  const auto dir = script.has_parent_path() ? script.parent_path() : std::filesystem::path(".");
  const int rc = spawn_and_wait(gnuplot.program, {script.filename().string()}, dir);
  if (rc == -ENOENT) {
    throw std::runtime_error("gnuplot not found ('" + gnuplot.program +
                             "'): install gnuplot-nox (scripts/install-deps.sh) to draw " +
                             script.string());
  }
  if (rc < 0) {
    throw std::runtime_error("cannot start " + gnuplot.program + ": " + std::strerror(-rc));
  }
  if (rc != 0) {
    throw std::runtime_error(gnuplot.program + " failed (status " + std::to_string(rc) + ") on " +
                             script.string());
  }
}

}  // namespace dcabot::analysis
