#pragma once
// Runs of a sweep in worker processes instead of threads. llvmpipe rasterises
// every GL context of one process under one lock (Mesa's rast_mutex), so two
// threads render one frame at a time; two processes render two. A worker is
// forked from the sweep after its RunModel is built, so it shares the model
// (copy on write) and builds nothing again; it takes task indices from the
// parent over a socket and sends its progress and its outcome back.
#include <sys/types.h>

#include <cstddef>
#include <functional>
#include <ostream>
#include <string>
#include <vector>

namespace dcabot::experiment {

/// What a task tells the sweep while it runs (Progress implements it).
class TaskReport {
 public:
  virtual ~TaskReport() = default;
  virtual void add_sim_seconds(double s) = 0;
  /// A run ended (ok or failed); `line` describes it for the log.
  virtual void run_finished(const std::string& line) = 0;
};

/// A TaskReport that writes each finished run's line to a log (no progress bar).
class LineReport final : public TaskReport {
 public:
  explicit LineReport(std::ostream& log) : log_(log) {}
  void add_sim_seconds(double) override {}
  void run_finished(const std::string& line) override { log_ << line << "\n" << std::flush; }

 private:
  std::ostream& log_;
};

/// One task; it throws to fail (the message is kept).
using PoolTask = std::function<void(std::size_t index, TaskReport& report)>;

struct TaskFailure {
  std::size_t index{0};
  std::string what;
};

class ProcessPool {
 public:
  /// Forks `workers` processes (at least one) that wait for task indices.
  /// Call it before this process starts any thread: a child has only the
  /// forking thread, and `task` runs there on what the parent held at the fork.
  ProcessPool(int workers, PoolTask task);
  ~ProcessPool();  ///< ends and reaps the workers
  ProcessPool(const ProcessPool&) = delete;
  ProcessPool& operator=(const ProcessPool&) = delete;

  /// Hands 0..n-1 to idle workers, each index once, and relays their reports
  /// to `report`. A task that throws, or whose worker dies (a crash, a kill),
  /// fails with its reason while the other workers go on; the failures come
  /// back in index order. Once only.
  std::vector<TaskFailure> run(std::size_t n, TaskReport& report);

 private:
  struct Worker {
    pid_t pid{-1};
    int fd{-1};               ///< the parent's end of the socket pair
    std::ptrdiff_t task{-1};  ///< index being run, or -1
    std::string inbox;        ///< bytes received, not yet a whole frame
  };
  bool dispatch(Worker& w, std::size_t& next, std::size_t n);
  void read_from(Worker& w, TaskReport& report, std::vector<TaskFailure>& failures,
                 std::size_t& next, std::size_t n);
  void reap(Worker& w, std::vector<TaskFailure>& failures);

  std::vector<Worker> workers_;
};

}  // namespace dcabot::experiment
