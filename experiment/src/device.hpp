#pragma once
// The robot a run or a calibration talks to: the simulated P3-DX or the real one.
#include <cstdint>
#include <memory>

#include "dcabot/config/spec.hpp"
#include "dcabot/robot_io/device.hpp"

namespace dcabot::sim {
class SimDevice;
}

namespace dcabot::experiment {

struct DeviceHandle {
  std::unique_ptr<robot::Device> device;
  const sim::SimDevice* sim{nullptr};  ///< when simulated: its collision count
};

/// config.device: a SimDevice seeded with world_seed, or a P3dxDevice.
DeviceHandle make_device(const config::Config& c, std::uint64_t world_seed);

}  // namespace dcabot::experiment
