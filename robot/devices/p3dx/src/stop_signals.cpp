#include "stop_signals.hpp"

#include "dcabot/p3dx/p3dx_device.hpp"

namespace dcabot::p3dx {

bool stop_signal_received() { return stop_signal() != 0; }
void set_stop_signal_for_test(bool raised) { dcabot::set_stop_signal_for_test(raised); }

}  // namespace dcabot::p3dx
