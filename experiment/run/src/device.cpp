#include "dcabot/run/device.hpp"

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
    auto device = std::make_unique<p3dx::P3dxDevice>(c);
    handle.p3dx = device.get();
    handle.device = std::move(device);
  }
  return handle;
}

std::optional<DoneDevice> device_done(const DeviceHandle& handle) {
  if (!handle.p3dx) return std::nullopt;
  return DoneDevice{std::string(handle.p3dx->model().name),
                    handle.p3dx->model_from_robot() ? "SYNC2" : "p3dx.model"};
}

}  // namespace dcabot::experiment
