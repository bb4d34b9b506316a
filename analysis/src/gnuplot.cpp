#include <spawn.h>
#include <sys/wait.h>

#include <cctype>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <stdexcept>
#include <string>

#include "dcabot/analysis/plot.hpp"
#include "dcabot/common/files.hpp"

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

std::string gnuplot_string(std::string_view text, GnuplotText kind) {
  const bool enhanced = kind != GnuplotText::file_name;
  std::string out = "\"";
  for (char ch : text) {
    const auto byte = static_cast<unsigned char>(ch);
    if (ch == '`') {
      out += "\\140";  // the octal code: gnuplot's scanner runs `...` in "..." as a command
    } else if (ch == '"') {
      out += "\\\"";
    } else if (ch == '\\') {
      out += enhanced ? "\\\\\\\\" : "\\\\";  // \\ in a label's string: a plain \ in enhanced text
    } else if (ch == '\n') {
      out += "\\n";
    } else if (byte == 0) {
      if (!enhanced) throw std::invalid_argument("a file name for gnuplot holds a NUL byte");
    } else if (byte < 0x20 || byte == 0x7f) {
      char code[8];
      std::snprintf(code, sizeof code, "\\%03o", byte);  // a control byte by its octal code
      out += code;
    } else if (enhanced && std::string_view("_^@&~{}").find(ch) != std::string_view::npos) {
      out += "\\\\";  // the string holds \c, which enhanced text reads as a plain c
      out += ch;
    } else if (kind == GnuplotText::tic_label && ch == '%') {
      out += "%%";  // a tic label is a format
    } else {
      out += ch;
    }
  }
  return out + '"';
}

std::string gnuplot_label(std::string_view text) {
  return gnuplot_string(text, GnuplotText::label);
}

std::string gnuplot_file_name(std::string_view path) {
  // "<cmd" is a pipe, "-" the terminal, "+" a pseudo-file and "$name" a data block for
  // gnuplot: a relative name starting so is read as ./name
  const bool plain = !path.empty() && (std::isalnum(static_cast<unsigned char>(path[0])) ||
                                       path[0] == '.' || path[0] == '/' || path[0] == '_');
  return gnuplot_string(plain ? std::string(path) : "./" + std::string(path),
                        GnuplotText::file_name);
}

bool gnuplot_available(const Gnuplot& gnuplot) {
  return spawn_and_wait(gnuplot.program, {"-e", "exit"}, {}) == 0;
}

namespace {

// Runs gnuplot on `run_script`; its errors name `script`, the file a user reruns.
void run_gnuplot(const std::filesystem::path& run_script, const std::filesystem::path& script,
                 const Gnuplot& gnuplot) {
  const auto dir =
      run_script.has_parent_path() ? run_script.parent_path() : std::filesystem::path(".");
  const int rc = spawn_and_wait(gnuplot.program, {run_script.filename().string()}, dir);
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

}  // namespace

void draw_figure(const std::filesystem::path& dir, const std::string& name,
                 const std::string& script, const Gnuplot& gnuplot) {
  namespace fs = std::filesystem;
  const std::string output = "set output '" + name + ".png'\n";
  const auto at = script.find(output);
  if (at == std::string::npos || script.find(output, at + 1) != std::string::npos)
    throw std::logic_error(name + ".gp: expected one line " + output);
  write_file_atomic(dir / (name + ".gp"), script);
  // gnuplot opens its output at `set output`: the copy it runs draws NAME.png.tmp,
  // renamed once gnuplot succeeded, so an interrupted figure leaves no empty NAME.png.
  std::string run = script;
  run.replace(at, output.size(), "set output '" + name + ".png.tmp'\n");
  const fs::path run_script = dir / (name + ".gp.run.tmp");
  const fs::path png = dir / (name + ".png");
  const fs::path png_tmp = dir / (name + ".png.tmp");
  write_file_atomic(run_script, run);
  std::error_code ec;
  try {
    run_gnuplot(run_script, dir / (name + ".gp"), gnuplot);
  } catch (...) {
    fs::remove(run_script, ec);
    fs::remove(png_tmp, ec);
    throw;
  }
  fs::remove(run_script, ec);
  if (!fs::exists(png_tmp)) return;  // a stand-in for gnuplot (tests) drew nothing
  fs::rename(png_tmp, png, ec);
  if (ec) throw std::runtime_error("cannot rename " + png_tmp.string() + ": " + ec.message());
}

}  // namespace dcabot::analysis
