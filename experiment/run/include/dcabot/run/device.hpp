#pragma once
// The robot a run or a calibration talks to: the simulated P3-DX or the real one.
#include <cstdint>
#include <memory>
#include <optional>
#include <string>

#include "dcabot/config/spec.hpp"
#include "dcabot/record/run_done_file.hpp"
#include "dcabot/robot_io/device.hpp"

namespace dcabot::sim {
class SimDevice;
}
namespace dcabot::p3dx {
class P3dxDevice;
}

namespace dcabot::experiment {

struct DeviceHandle {
  std::unique_ptr<robot::Device> device;
  const sim::SimDevice* sim{nullptr};     ///< when simulated: its collision count
  const p3dx::P3dxDevice* p3dx{nullptr};  ///< when real: the robot model in use
};

/// run.done's lines about the device: for the real robot the model whose units
/// were read and where that came from; none for the simulation.
std::optional<DoneDevice> device_done(const DeviceHandle& handle);

/// config.device: a SimDevice seeded with world_seed, or a P3dxDevice.
DeviceHandle make_device(const config::Config& c, std::uint64_t world_seed);

}  // namespace dcabot::experiment
