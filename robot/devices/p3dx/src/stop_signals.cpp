#include "stop_signals.hpp"

#include "dcabot/p3dx/p3dx_device.hpp"

namespace dcabot::p3dx {
namespace {

using Handler = void (*)(int);

// Globals: a signal handler can reach nothing else.
volatile std::sig_atomic_t g_stop_signal = 0;
Handler g_chained_int = nullptr;
Handler g_chained_term = nullptr;

extern "C" void on_stop_signal(int signal) {
  g_stop_signal = signal;
  const Handler chained = signal == SIGINT ? g_chained_int : g_chained_term;
  if (chained != nullptr) chained(signal);
}

Handler chainable(const struct sigaction& previous) {
  if ((previous.sa_flags & SA_SIGINFO) != 0) return nullptr;
  if (previous.sa_handler == SIG_DFL || previous.sa_handler == SIG_IGN) return nullptr;
  if (previous.sa_handler == on_stop_signal) return nullptr;
  return previous.sa_handler;
}

}  // namespace

StopSignals::StopSignals() {
  struct sigaction action {};
  action.sa_handler = on_stop_signal;
  sigemptyset(&action.sa_mask);
  sigaction(SIGINT, nullptr, &previous_int_);
  sigaction(SIGTERM, nullptr, &previous_term_);
  g_chained_int = chainable(previous_int_);
  g_chained_term = chainable(previous_term_);
  g_stop_signal = 0;
  sigaction(SIGINT, &action, nullptr);
  sigaction(SIGTERM, &action, nullptr);
}

StopSignals::~StopSignals() {
  sigaction(SIGINT, &previous_int_, nullptr);
  sigaction(SIGTERM, &previous_term_, nullptr);
  g_chained_int = g_chained_term = nullptr;
}

int stop_signal() { return g_stop_signal; }

const char* stop_signal_name(int signal) {
  if (signal == SIGINT) return "SIGINT";
  if (signal == SIGTERM) return "SIGTERM";
  return "a signal";
}

bool stop_signal_received() { return g_stop_signal != 0; }
void set_stop_signal_for_test(bool raised) { g_stop_signal = raised ? SIGTERM : 0; }

}  // namespace dcabot::p3dx
