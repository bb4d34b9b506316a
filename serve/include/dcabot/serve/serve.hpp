#pragma once
// The simulated P3-DX served in real time: an ArcosServer fed by a SimDevice,
// and the simulated camera as an MJPEG stream over HTTP. 127.0.0.1 only.
#include <atomic>
#include <cstdint>
#include <functional>

#include "dcabot/config/spec.hpp"

namespace dcabot::serve {

struct ServeOptions {
  int arcos_port{8101};      ///< 0 picks a free port
  int camera_port{8102};     ///< 0 picks a free port; -1 = no camera stream
  std::uint64_t seed{2007};  ///< world seed (sensor noise)
};

/// Runs until `stop` is set. `on_ready(arcos_port, camera_port)` is called once listening.
void serve(const config::Config& config, const ServeOptions& options, const std::atomic<bool>& stop,
           const std::function<void(int, int)>& on_ready);

}  // namespace dcabot::serve
