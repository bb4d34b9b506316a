#pragma once
// The one control loop of dcabot (DESIGN.md section 10), shared by a run, a
// sensors replay and a calibration walk:
//   device.read -> controller.step -> each(frame, record) -> device.write(command)
// with the device activated before the first cycle and deactivated after the
// last, however the loop ends.
#include <cstdint>
#include <functional>

#include "dcabot/robot/controller.hpp"
#include "dcabot/robot_io/device.hpp"

namespace dcabot::experiment {

/// What the loop hands on every cycle (recorders, calibration).
using CycleSink = std::function<void(const robot::SensorFrame&, const robot::CycleRecord&)>;

/// Runs `cycles` control cycles. `on_second` (optional) is called after every
/// whole second of the frames' time.
void run_loop(robot::Device& device, robot::Controller& controller, std::uint64_t cycles,
              const CycleSink& each, const std::function<void(double t_s)>& on_second = {});

}  // namespace dcabot::experiment
