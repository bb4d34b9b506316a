#pragma once
// The process's one SIGINT/SIGTERM handler. main installs it for every command
// (install_stop_handler); code that can stop cleanly (a simulated run's loop,
// the robot's device, the server) holds a StopScope while it runs and polls
// stop_signal(). A signal inside a scope is only recorded (async-signal-safe);
// outside every scope it ends the process as if no handler were installed (the
// default action, re-raised), so a signal during the analysis still ends dcabot.
#include <atomic>
#include <csignal>

namespace dcabot {
namespace detail {
inline std::atomic<int> g_stop_signal{0};  ///< the signal that arrived in a scope, 0 if none
inline std::atomic<int> g_stop_scopes{0};  ///< StopScopes open now
inline std::atomic<bool> g_stop_requested{
    false};  ///< g_stop_signal != 0, for loops that take a flag
static_assert(std::atomic<int>::is_always_lock_free && std::atomic<bool>::is_always_lock_free,
              "a signal handler needs lock-free atomics");
inline void record_stop(int signal) {
  g_stop_signal.store(signal);
  g_stop_requested.store(signal != 0);
}
}  // namespace detail

extern "C" inline void dcabot_on_stop_signal(int signal) {
  if (detail::g_stop_scopes.load() == 0) {
    std::signal(signal, SIG_DFL);  // nobody stops cleanly now: the default action
    std::raise(signal);
    return;
  }
  detail::record_stop(signal);
}

/// Installs the handler for SIGINT and SIGTERM (main does, before any command runs).
inline void install_stop_handler() {
  struct sigaction action {};
  action.sa_handler = dcabot_on_stop_signal;
  sigemptyset(&action.sa_mask);
  sigaction(SIGINT, &action, nullptr);
  sigaction(SIGTERM, &action, nullptr);
}

/// The signal that arrived while a scope was open (SIGINT or SIGTERM), 0 if none.
inline int stop_signal() { return detail::g_stop_signal.load(); }
/// stop_signal() != 0 as a flag (for a loop that takes a std::atomic<bool>).
inline const std::atomic<bool>& stop_flag() { return detail::g_stop_requested; }
/// "SIGINT", "SIGTERM" or "a signal".
inline const char* stop_signal_name(int signal) {
  if (signal == SIGINT) return "SIGINT";
  if (signal == SIGTERM) return "SIGTERM";
  return "a signal";
}
/// Whether a signal now would be recorded rather than end the process.
inline bool stop_scope_open() { return detail::g_stop_scopes.load() > 0; }
/// For tests: record (as SIGTERM would) or clear a signal.
inline void set_stop_signal_for_test(bool raised) { detail::record_stop(raised ? SIGTERM : 0); }

/// While it lives, SIGINT and SIGTERM are recorded for stop_signal() instead of
/// ending the process. The outermost scope clears what an earlier one recorded;
/// nested ones (a run's loop around the robot's device) share it.
class StopScope {
 public:
  StopScope() {
    if (detail::g_stop_scopes.fetch_add(1) == 0) detail::record_stop(0);
  }
  ~StopScope() { close(); }
  /// Ends the scope early (idempotent): a signal from now on is the default's again.
  void close() {
    if (open_) detail::g_stop_scopes.fetch_sub(1);
    open_ = false;
  }
  StopScope(const StopScope&) = delete;
  StopScope& operator=(const StopScope&) = delete;

 private:
  bool open_{true};
};

}  // namespace dcabot
