#include "dcabot/run/run_loop.hpp"

#include <fmt/format.h>

namespace dcabot::experiment {
namespace {

/// Deactivates the device however the loop ends (a real robot must never keep moving).
struct ActiveDevice {
  explicit ActiveDevice(robot::Device& d) : device(d) { device.activate(); }
  ~ActiveDevice() { device.deactivate(); }
  ActiveDevice(const ActiveDevice&) = delete;
  ActiveDevice& operator=(const ActiveDevice&) = delete;
  robot::Device& device;
};

/// Calls a function when it goes out of scope (a hook that must run however the loop ends).
struct AtExit {
  const std::function<void()>& call;
  ~AtExit() {
    if (call) call();
  }
};

}  // namespace

CycleStep controller_step(robot::Controller& controller) {
  return [&controller](const robot::SensorFrame& frame) { return controller.step(frame); };
}

void run_loop(robot::Device& device, const CycleStep& step, std::uint64_t cycles,
              const CycleSink& each, const RunHooks& hooks) {
  const AtExit loop_end{hooks.on_loop_end};  // after the device's deactivation below
  const ActiveDevice active(device);
  double next_second_s = 1.0;
  double t_s = 0;
  for (std::uint64_t k = 0; k < cycles; ++k) {
    if (hooks.stop_requested && hooks.stop_requested())
      throw RunStopped(
          fmt::format("stopped by a signal at {:.1f} s, after {} of {} cycles", t_s, k, cycles));
    const robot::SensorFrame frame = device.read();
    t_s = frame.stamp_s;
    const robot::CycleRecord record = step(frame);
    each(frame, record);
    device.write(record.command);
    if (hooks.on_second && frame.stamp_s + 1e-9 >= next_second_s) {
      hooks.on_second(frame.stamp_s);
      next_second_s += 1.0;
    }
  }
}

}  // namespace dcabot::experiment
