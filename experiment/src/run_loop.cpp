#include "run_loop.hpp"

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

}  // namespace

void run_loop(robot::Device& device, robot::Controller& controller, std::uint64_t cycles,
              const CycleSink& each, const std::function<void(double t_s)>& on_second) {
  const ActiveDevice active(device);
  double next_second_s = 1.0;
  for (std::uint64_t k = 0; k < cycles; ++k) {
    const robot::SensorFrame frame = device.read();
    const robot::CycleRecord record = controller.step(frame);
    each(frame, record);
    device.write(record.command);
    if (on_second && frame.stamp_s + 1e-9 >= next_second_s) {
      on_second(frame.stamp_s);
      next_second_s += 1.0;
    }
  }
}

}  // namespace dcabot::experiment
