#pragma once
// SIGINT/SIGTERM handlers that only record the signal (async-signal-safe),
// installed from a P3dxDevice's constructor until its stop sequence, then the
// previous ones are restored. A handler that was installed before (a
// function, not SIG_DFL/SIG_IGN) is still called.
#include <csignal>

namespace dcabot::p3dx {

class StopSignals {
 public:
  StopSignals();   ///< installs the handlers and clears the flag
  ~StopSignals();  ///< restores the previous handlers
  StopSignals(const StopSignals&) = delete;
  StopSignals& operator=(const StopSignals&) = delete;

 private:
  struct sigaction previous_int_ {};
  struct sigaction previous_term_ {};
};

/// The signal that arrived (SIGINT or SIGTERM), 0 if none.
int stop_signal();
/// "SIGINT", "SIGTERM" or "signal N".
const char* stop_signal_name(int signal);

}  // namespace dcabot::p3dx
