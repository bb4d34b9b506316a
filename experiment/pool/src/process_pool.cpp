#include "dcabot/pool/process_pool.hpp"

#include <fmt/format.h>
#include <poll.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdint>
#include <cstring>
#include <stdexcept>
#include <system_error>

namespace dcabot::experiment {
namespace {

// A frame from a worker: one type byte, a 4-byte length, the payload.
constexpr char kSimSeconds = 'S';  ///< payload: a double
constexpr char kFinished = 'F';    ///< payload: the run's line
constexpr char kDone = 'D';        ///< the task returned
constexpr char kFailed = 'E';      ///< payload: what it threw
constexpr std::size_t kHeaderBytes = 5;

/// Writes all of `bytes`; false once the other end is gone (no SIGPIPE).
bool send_all(int fd, const void* bytes, std::size_t size) {
  const char* p = static_cast<const char*>(bytes);
  while (size > 0) {
    const ssize_t sent = ::send(fd, p, size, MSG_NOSIGNAL);
    if (sent < 0 && errno == EINTR) continue;
    if (sent <= 0) return false;
    p += sent;
    size -= static_cast<std::size_t>(sent);
  }
  return true;
}

bool send_frame(int fd, char type, std::string_view payload) {
  std::string frame(kHeaderBytes, type);
  const auto size = static_cast<std::uint32_t>(payload.size());
  std::memcpy(frame.data() + 1, &size, sizeof size);
  frame.append(payload);
  return send_all(fd, frame.data(), frame.size());
}

/// Reads exactly `size` bytes; false at the end of the stream.
bool read_exact(int fd, void* bytes, std::size_t size) {
  char* p = static_cast<char*>(bytes);
  while (size > 0) {
    const ssize_t got = ::read(fd, p, size);
    if (got < 0 && errno == EINTR) continue;
    if (got <= 0) return false;
    p += got;
    size -= static_cast<std::size_t>(got);
  }
  return true;
}

class ChildReport final : public TaskReport {
 public:
  explicit ChildReport(int fd) : fd_(fd) {}
  void add_sim_seconds(double s) override {
    send_frame(fd_, kSimSeconds, std::string_view(reinterpret_cast<const char*>(&s), sizeof s));
  }
  void run_finished(const std::string& line) override { send_frame(fd_, kFinished, line); }

 private:
  int fd_;
};

/// A worker's life: run each index the parent sends until it closes the socket.
[[noreturn]] void worker_main(int fd, const PoolTask& task) {
  ChildReport report(fd);
  std::uint64_t index = 0;
  while (read_exact(fd, &index, sizeof index)) {
    try {
      task(static_cast<std::size_t>(index), report);
      send_frame(fd, kDone, {});
    } catch (const std::exception& e) {
      send_frame(fd, kFailed, e.what());
    } catch (...) {
      send_frame(fd, kFailed, "unknown error");
    }
  }
  ::_exit(0);  // not exit(): the parent's atexit handlers and stdio buffers are not ours
}

std::string exit_text(int status) {
  if (WIFSIGNALED(status)) return fmt::format("killed by signal {}", WTERMSIG(status));
  return fmt::format("exited with status {}", WEXITSTATUS(status));
}

}  // namespace

ProcessPool::ProcessPool(int workers, PoolTask task) {
  for (int k = 0; k < std::max(1, workers); ++k) {
    int fds[2];
    if (::socketpair(AF_UNIX, SOCK_STREAM, 0, fds) != 0)
      throw std::system_error(errno, std::generic_category(), "socketpair");
    const pid_t pid = ::fork();
    if (pid < 0) {
      ::close(fds[0]);
      ::close(fds[1]);
      throw std::system_error(errno, std::generic_category(), "fork");
    }
    if (pid == 0) {
      ::close(fds[0]);
      for (const Worker& w : workers_) ::close(w.fd);  // else a worker never sees its EOF
      worker_main(fds[1], task);
    }
    ::close(fds[1]);
    workers_.push_back({pid, fds[0], -1, {}});
  }
}

ProcessPool::~ProcessPool() {
  for (Worker& w : workers_) {
    if (w.fd >= 0) ::close(w.fd);
    if (w.pid > 0) ::waitpid(w.pid, nullptr, 0);
  }
}

/// Sends the next index to an idle worker, or ends it when none is left.
bool ProcessPool::dispatch(Worker& w, std::size_t& next, std::size_t n) {
  if (next >= n) {
    ::shutdown(w.fd, SHUT_WR);  // the worker reads the end and exits
    return false;
  }
  const auto index = static_cast<std::uint64_t>(next);
  if (!send_all(w.fd, &index, sizeof index)) return false;  // dead: read_from() sees the EOF
  w.task = static_cast<std::ptrdiff_t>(next++);
  return true;
}

void ProcessPool::reap(Worker& w, std::vector<TaskFailure>& failures) {
  int status = 0;
  while (::waitpid(w.pid, &status, 0) < 0 && errno == EINTR) {
  }
  if (w.task >= 0) {
    failures.push_back({static_cast<std::size_t>(w.task),
                        fmt::format("its worker process {} {}", w.pid, exit_text(status))});
  }
  ::close(w.fd);
  w = Worker{};
}

void ProcessPool::read_from(Worker& w, TaskReport& report, std::vector<TaskFailure>& failures,
                            std::size_t& next, std::size_t n) {
  char buffer[1 << 16];
  const ssize_t got = ::read(w.fd, buffer, sizeof buffer);
  if (got < 0 && errno == EINTR) return;
  if (got <= 0) return reap(w, failures);
  w.inbox.append(buffer, static_cast<std::size_t>(got));
  std::size_t at = 0;
  while (w.inbox.size() - at >= kHeaderBytes) {
    std::uint32_t size = 0;
    std::memcpy(&size, w.inbox.data() + at + 1, sizeof size);
    if (w.inbox.size() - at - kHeaderBytes < size) break;
    const char type = w.inbox[at];
    const std::string payload = w.inbox.substr(at + kHeaderBytes, size);
    at += kHeaderBytes + size;
    if (type == kSimSeconds && size == sizeof(double)) {
      double s = 0;
      std::memcpy(&s, payload.data(), sizeof s);
      report.add_sim_seconds(s);
    } else if (type == kFinished) {
      report.run_finished(payload);
    } else if (type == kDone || type == kFailed) {
      if (type == kFailed) failures.push_back({static_cast<std::size_t>(w.task), payload});
      w.task = -1;
      dispatch(w, next, n);
    }
  }
  w.inbox.erase(0, at);
}

std::vector<TaskFailure> ProcessPool::run(std::size_t n, TaskReport& report) {
  std::vector<TaskFailure> failures;
  std::size_t next = 0;
  for (Worker& w : workers_) dispatch(w, next, n);
  for (;;) {
    std::vector<pollfd> fds;
    std::vector<Worker*> polled;
    for (Worker& w : workers_) {
      if (w.pid <= 0) continue;
      fds.push_back({w.fd, POLLIN, 0});
      polled.push_back(&w);
    }
    if (fds.empty()) break;
    if (::poll(fds.data(), fds.size(), -1) < 0) {
      if (errno == EINTR) continue;
      throw std::system_error(errno, std::generic_category(), "poll");
    }
    for (std::size_t k = 0; k < fds.size(); ++k)
      if (fds[k].revents != 0) read_from(*polled[k], report, failures, next, n);
  }
  for (; next < n; ++next) failures.push_back({next, "no worker process was left to run it"});
  std::sort(failures.begin(), failures.end(),
            [](const TaskFailure& a, const TaskFailure& b) { return a.index < b.index; });
  return failures;
}

}  // namespace dcabot::experiment
