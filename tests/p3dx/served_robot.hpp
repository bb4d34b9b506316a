#pragma once
// An ArcosServer on a free loopback port, run on its own thread, serving a
// fixed state and recording the commands it applies and the sessions it
// ends. Shared by the p3dx tests.
#include <atomic>
#include <chrono>
#include <mutex>
#include <thread>
#include <vector>

#include "dcabot/p3dx/arcos_server.hpp"

namespace dcabot::p3dx::testing {

class ServedRobot {
 public:
  explicit ServedRobot(ServerOptions options = {}, ServedState state = {})
      : state_(std::move(state)) {
    options.port = 0;
    ServerCallbacks callbacks;
    callbacks.state = [this] {  // the same readings and scan every cycle
      std::lock_guard lock(mutex_);
      return state_;
    };
    callbacks.command = [this](const ServedCommand& c) {
      std::lock_guard lock(mutex_);
      commands_.push_back(c);
    };
    callbacks.session_ended = [this](const SessionReport& r) {
      std::lock_guard lock(mutex_);
      sessions_.push_back(r);
    };
    server_ = std::make_unique<ArcosServer>(std::move(options), callbacks);
    thread_ = std::thread([this] { server_->run(stop_); });
  }
  ~ServedRobot() { halt(); }
  ServedRobot(const ServedRobot&) = delete;
  ServedRobot& operator=(const ServedRobot&) = delete;

  int port() const { return server_->port(); }
  std::unique_ptr<ByteStream> connect() { return connect_tcp("127.0.0.1", port(), 1.0); }
  void set_state(const ServedState& s) {
    std::lock_guard lock(mutex_);
    state_ = s;
  }
  std::vector<ServedCommand> commands() {
    std::lock_guard lock(mutex_);
    return commands_;
  }
  ServedCommand last() {
    std::lock_guard lock(mutex_);
    return commands_.empty() ? ServedCommand{} : commands_.back();
  }
  std::vector<SessionReport> sessions() {
    std::lock_guard lock(mutex_);
    return sessions_;
  }
  /// Stops the serve loop (ending the live session); stats are read after it.
  ServerStats stats() {
    halt();
    return server_->stats();
  }
  /// Waits up to 2 s for the last command to satisfy pred.
  template <typename Pred>
  bool wait_last(Pred pred) {
    for (int i = 0; i < 200; ++i) {
      {
        std::lock_guard lock(mutex_);
        if (!commands_.empty() && pred(commands_.back())) return true;
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
    return false;
  }
  /// Waits up to wait_s for the server to have ended n sessions.
  bool wait_sessions(std::size_t n, double wait_s = 3.0) {
    for (int i = 0; i < static_cast<int>(wait_s * 100); ++i) {
      if (sessions().size() >= n) return true;
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
    return false;
  }

 private:
  std::unique_ptr<ArcosServer> server_;
  std::atomic<bool> stop_{false};
  std::thread thread_;
  std::mutex mutex_;
  ServedState state_;
  std::vector<ServedCommand> commands_;
  std::vector<SessionReport> sessions_;

  void halt() {
    stop_ = true;
    if (thread_.joinable()) thread_.join();
  }
};

}  // namespace dcabot::p3dx::testing
