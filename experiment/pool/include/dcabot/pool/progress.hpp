#pragma once
// Sweep progress: one bar on a terminal (runs done, simulated seconds per wall
// second, time left), a plain line per finished run otherwise.
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <mutex>
#include <ostream>
#include <string>
#include <thread>

#include "dcabot/pool/process_pool.hpp"

namespace dcabot::experiment {

class Progress final : public TaskReport {
 public:
  /// `bar`: redraw one line in place; otherwise print a line per event.
  Progress(std::ostream& out, bool bar, int runs_total, double sim_s_per_run);
  ~Progress();

  void add_sim_seconds(double s) override { sim_ms_.fetch_add(static_cast<long long>(s * 1000.0)); }
  /// A run ended (ok or failed); `line` describes it for the log.
  void run_finished(const std::string& line) override;
  void message(const std::string& line);

 private:
  void draw_locked();
  void ticker();

  std::ostream& out_;
  bool bar_;
  int total_;
  double sim_s_per_run_;
  int done_{0};
  std::atomic<long long> sim_ms_{0};
  std::chrono::steady_clock::time_point start_;
  std::mutex mutex_;
  std::condition_variable wake_;
  bool stop_{false};
  std::thread thread_;
};

}  // namespace dcabot::experiment
