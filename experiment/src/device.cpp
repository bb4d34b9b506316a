#include "device.hpp"

#include "dcabot/p3dx/p3dx_device.hpp"
#include "dcabot/sim/sim_device.hpp"

namespace dcabot::experiment {

DeviceHandle make_device(const config::Config& c, std::uint64_t world_seed) {
  DeviceHandle handle;
  if (c.device == config::DeviceKind::sim) {
    auto device = std::make_unique<sim::SimDevice>(c, world_seed);
    handle.sim = device.get();
    handle.device = std::move(device);
  } else {
    handle.device = std::make_unique<p3dx::P3dxDevice>(c);
  }
  return handle;
}

}  // namespace dcabot::experiment
