#pragma once
// The device's scope of the process's one SIGINT/SIGTERM handler
// (common/stop.hpp, installed by main): from a P3dxDevice's constructor until
// its stop sequence a signal is recorded, and the device stops the robot.
#include "dcabot/common/stop.hpp"

namespace dcabot::p3dx {

class StopSignals : public StopScope {};

using dcabot::stop_signal;
using dcabot::stop_signal_name;

}  // namespace dcabot::p3dx
