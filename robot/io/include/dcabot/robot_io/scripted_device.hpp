#pragma once
// A device for unit tests: replays given frames in order and records every
// command written (ros2_control's mock GenericSystem in spirit).
#include <cstddef>
#include <utility>
#include <vector>

#include "dcabot/robot_io/device.hpp"

namespace dcabot::robot {

class ScriptedDevice : public Device {
 public:
  explicit ScriptedDevice(std::vector<SensorFrame> frames) : frames_(std::move(frames)) {}

  /// The next frame; throws std::out_of_range once all have been read.
  SensorFrame read() override;
  void write(const DriveCommand& command) override { commands_.push_back(command); }
  void activate() override { active_ = true; }
  void deactivate() noexcept override {
    active_ = false;
    deactivated_ = true;
  }

  bool done() const { return next_ >= frames_.size(); }
  const std::vector<DriveCommand>& commands() const { return commands_; }
  bool active() const { return active_; }
  bool deactivated() const { return deactivated_; }

 private:
  std::vector<SensorFrame> frames_;
  std::size_t next_{0};
  std::vector<DriveCommand> commands_;
  bool active_{false};
  bool deactivated_{false};
};

}  // namespace dcabot::robot
