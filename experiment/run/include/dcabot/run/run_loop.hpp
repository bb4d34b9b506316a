#pragma once
// The one control loop of dcabot (DESIGN.md section 10), shared by a run, a
// paired or stream replay, a sensors replay and a calibration walk:
//   device.read -> step(frame) -> each(frame, record) -> device.write(command)
// with the device activated before the first cycle and deactivated after the
// last, however the loop ends. `step` is the Controller, or a replay's
// classifier on the recorded cycle.
#include <cstdint>
#include <functional>

#include "dcabot/robot/controller.hpp"
#include "dcabot/robot_io/device.hpp"
#include "dcabot/run/run.hpp"

namespace dcabot::experiment {

/// What decides a cycle from its frame.
using CycleStep = std::function<robot::CycleRecord(const robot::SensorFrame&)>;
/// What the loop hands on every cycle (recorders, calibration).
using CycleSink = std::function<void(const robot::SensorFrame&, const robot::CycleRecord&)>;

/// The Controller as a CycleStep.
CycleStep controller_step(robot::Controller& controller);

/// Runs `cycles` control cycles. hooks.on_second (optional) is called after
/// every whole second of the frames' time; hooks.stop_requested is polled
/// before each cycle and ends the loop with RunStopped; hooks.on_loop_end is
/// called when the loop ends, however it ends, after the device's deactivation.
void run_loop(robot::Device& device, const CycleStep& step, std::uint64_t cycles,
              const CycleSink& each, const RunHooks& hooks = {});

}  // namespace dcabot::experiment
