#include "dcabot/robot_io/scripted_device.hpp"

#include <stdexcept>

namespace dcabot::robot {

SensorFrame ScriptedDevice::read() {
  if (next_ >= frames_.size()) throw std::out_of_range("ScriptedDevice: no more frames");
  return frames_[next_++];
}

}  // namespace dcabot::robot
