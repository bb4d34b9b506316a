// The one-robot device: a fleet of one.
#include "dcabot/sim/sim_device.hpp"

namespace dcabot::sim {

SimDevice::SimDevice(const config::Config& config, std::uint64_t world_seed, SimOptions options)
    : fleet_(config, {Member{&config, world_seed, config.scenario.start, "robot"}}, options) {}

SimDevice::~SimDevice() = default;

}  // namespace dcabot::sim
