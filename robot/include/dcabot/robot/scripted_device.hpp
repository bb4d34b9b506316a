#pragma once
// A device for unit tests: replays given frames in order and records every
// command written (ros2_control's mock GenericSystem in spirit).
#include <cstddef>
#include <utility>
#include <vector>

#include "dcabot/robot/device.hpp"

namespace dcabot::robot {

class ScriptedDevice : public Device {
 public:
  explicit ScriptedDevice(std::vector<SensorFrame> frames) : frames_(std::move(frames)) {}

  /// The next frame; throws std::out_of_range once all have been read.
  SensorFrame read() override;
  void write(const DriveCommand& command) override { commands_.push_back(command); }
  void stop() override { stopped_ = true; }

  bool done() const { return next_ >= frames_.size(); }
  const std::vector<DriveCommand>& commands() const { return commands_; }
  bool stopped() const { return stopped_; }

 private:
  std::vector<SensorFrame> frames_;
  std::size_t next_{0};
  std::vector<DriveCommand> commands_;
  bool stopped_{false};
};

}  // namespace dcabot::robot
