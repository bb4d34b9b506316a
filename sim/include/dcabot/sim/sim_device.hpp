#pragma once
// The simulated P3-DX as a robot::Device, in lockstep with simulated time.
// read() first advances the world by one control period (1 / controller
// rate_hz) applying the last written command, then returns the frame stamped
// with the new time: the first read() returns t = period, never t = 0. The
// frame carries the true pose (SensorFrame::true_pose) for the recorder.
// Encoders come every frame; laser and camera when due at their rates (scan k
// at t = k / rate); sonar echoes fired since the previous frame, each stamped.
// Collisions and time are outside Device. It is a one-member SimFleet
// (sim_fleet.hpp): the fleet's code, the same bits.
// A command with DriveCommand::firmware, or any ARCOS motion command given to
// arcos(), runs through the firmware's motion control (motion::MotionControl)
// from then on, fed by the device's own encoder odometry; otherwise the wheels
// take the commanded velocities at once.
#include <vector>

#include "dcabot/config/spec.hpp"
#include "dcabot/motion/arcos_motion.hpp"
#include "dcabot/robot_io/device.hpp"
#include "dcabot/robot_io/wheel_odometry.hpp"
#include "dcabot/sim/sim_fleet.hpp"
#include "dcabot/sim/world.hpp"

namespace dcabot::sim {

class SimDevice : public robot::Device {
 public:
  /// Refers to config's sensors and body (never copies them): `config` must outlive the device.
  SimDevice(const config::Config& config, std::uint64_t world_seed, SimOptions options = {});
  SimDevice(config::Config&&, std::uint64_t, SimOptions = {}) = delete;  // would dangle
  ~SimDevice() override;

  robot::SensorFrame read() override { return fleet_.read(0); }
  void write(const robot::DriveCommand& command) override { fleet_.write(0, command); }
  void deactivate() noexcept override { fleet_.deactivate(0); }
  /// One ARCOS motion command (serve's client); switches on firmware motion control.
  void arcos(const motion::Command& command) { fleet_.arcos(0, command); }
  const motion::MotionControl& firmware() const { return fleet_.firmware(0); }
  /// The firmware's odometry (encoders integrated; the pen frame at the start pose).
  const robot::WheelOdometry& firmware_odometry() const { return fleet_.firmware_odometry(0); }

  config::Pose2 true_pose() const { return fleet_.true_pose(0); }
  double time_s() const { return fleet_.time_s(); }
  int collision_count() const { return fleet_.collision_count(0); }
  const std::vector<Contact>& collisions() const { return fleet_.collisions(0); }

 private:
  SimFleet fleet_;
};

}  // namespace dcabot::sim
