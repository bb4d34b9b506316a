#include "dcabot/cluster/submit.hpp"

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <fmt/format.h>

#include <cerrno>
#include <cstring>
#include <stdexcept>

extern char** environ;

namespace dcabot::cluster {
namespace {

std::string join(const std::vector<std::string>& argv) {
  std::string out;
  for (const auto& arg : argv) out += (out.empty() ? "" : " ") + shell_quote(arg);
  return out;
}

// Closes both pipe ends and the spawn file actions whatever happens.
struct SpawnPipe {
  int fds[2]{-1, -1};
  posix_spawn_file_actions_t actions{};
  SpawnPipe() {
    if (pipe2(fds, O_CLOEXEC) != 0)
      throw std::runtime_error("pipe: " + std::string(strerror(errno)));
    posix_spawn_file_actions_init(&actions);
    posix_spawn_file_actions_adddup2(&actions, fds[1], STDOUT_FILENO);
  }
  ~SpawnPipe() {
    posix_spawn_file_actions_destroy(&actions);
    for (int fd : fds)
      if (fd >= 0) close(fd);
  }
  SpawnPipe(const SpawnPipe&) = delete;
  SpawnPipe& operator=(const SpawnPipe&) = delete;
};

std::string read_all(int fd) {
  std::string out;
  char buffer[4096];
  for (;;) {
    const ssize_t n = read(fd, buffer, sizeof buffer);
    if (n > 0) {
      out.append(buffer, static_cast<std::size_t>(n));
    } else if (n == 0 || errno != EINTR) {
      return out;
    }
  }
}

int wait_exit_code(pid_t pid) {
  int status = 0;
  while (waitpid(pid, &status, 0) < 0) {
    if (errno != EINTR) throw std::runtime_error("waitpid: " + std::string(strerror(errno)));
  }
  if (WIFEXITED(status)) return WEXITSTATUS(status);
  return 128 + WTERMSIG(status);
}

std::uint64_t submit_one(const std::vector<std::string>& argv, const std::string& what) {
  const ProcessResult result = run_process(argv);
  if (result.exit_code != 0)
    throw std::runtime_error(
        fmt::format("{} failed with exit status {}: {}", what, result.exit_code, join(argv)));
  return parse_job_id(result.output);
}

}  // namespace

ProcessResult run_process(const std::vector<std::string>& argv) {
  if (argv.empty()) throw std::runtime_error("run_process: no program given");
  std::vector<char*> args;
  for (const auto& arg : argv) args.push_back(const_cast<char*>(arg.c_str()));
  args.push_back(nullptr);
  SpawnPipe pipe;
  pid_t pid = 0;
  const int rc = posix_spawnp(&pid, argv[0].c_str(), &pipe.actions, nullptr, args.data(), environ);
  if (rc != 0) throw std::runtime_error("cannot run " + argv[0] + ": " + strerror(rc));
  close(pipe.fds[1]);  // the child holds the write end now; EOF comes when it exits
  pipe.fds[1] = -1;
  ProcessResult result;
  result.output = read_all(pipe.fds[0]);
  result.exit_code = wait_exit_code(pid);
  return result;
}

std::vector<std::string> sweep_submit_command(const std::string& sbatch,
                                              const std::filesystem::path& script) {
  return {sbatch, "--parsable", script.string()};
}

std::vector<std::string> merge_submit_command(const std::string& sbatch,
                                              const std::filesystem::path& script,
                                              std::uint64_t array_job_id) {
  return {sbatch, "--parsable", dependency_option(array_job_id), script.string()};
}

SubmittedJobs submit(const SlurmJobSpec& spec, const std::string& sbatch) {
  SubmittedJobs jobs;
  jobs.array_job_id = submit_one(sweep_submit_command(sbatch, sweep_script_path(spec)), "sbatch");
  try {
    jobs.merge_job_id = submit_one(
        merge_submit_command(sbatch, merge_script_path(spec), jobs.array_job_id), "sbatch");
  } catch (const std::exception& e) {
    throw std::runtime_error(
        fmt::format("{} (the sweep array job {} is queued: submit the merge by hand with "
                    "`sbatch {} {}` or cancel the array with `scancel {}`)",
                    e.what(), jobs.array_job_id, dependency_option(jobs.array_job_id),
                    shell_quote(merge_script_path(spec).string()), jobs.array_job_id));
  }
  return jobs;
}

}  // namespace dcabot::cluster
