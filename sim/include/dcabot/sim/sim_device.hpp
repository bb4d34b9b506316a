#pragma once
// The simulated P3-DX as a robot::Device, in lockstep with simulated time.
// read() first advances the world by one control period (1 / controller
// rate_hz) applying the last written command, then returns the frame stamped
// with the new time: the first read() returns t = period, never t = 0. The
// frame carries the true pose (SensorFrame::true_pose) for the recorder.
// Encoders come every frame; laser and camera when due at their rates (scan k
// at t = k / rate); sonar echoes fired since the previous frame, each stamped.
// Collisions and time are outside Device.
// A command with DriveCommand::firmware, or any ARCOS motion command given to
// arcos(), runs through the firmware's motion control (motion::MotionControl)
// from then on, fed by the device's own encoder odometry; otherwise the wheels
// take the commanded velocities at once.
#include <cstdint>
#include <memory>
#include <optional>
#include <vector>

#include "dcabot/common/rng.hpp"
#include "dcabot/config/spec.hpp"
#include "dcabot/motion/arcos_motion.hpp"
#include "dcabot/render/scene.hpp"
#include "dcabot/robot_io/device.hpp"
#include "dcabot/robot_io/wheel_odometry.hpp"
#include "dcabot/sim/sensors.hpp"
#include "dcabot/sim/world.hpp"

namespace dcabot::sim {

class SimCamera;

struct SimOptions {
  bool camera{true};  ///< false: no OpenGL context, frames carry no image
};

class SimDevice : public robot::Device {
 public:
  /// Refers to config's sensors and body (never copies them): `config` must outlive the device.
  SimDevice(const config::Config& config, std::uint64_t world_seed, SimOptions options = {});
  SimDevice(config::Config&&, std::uint64_t, SimOptions = {}) = delete;  // would dangle
  ~SimDevice() override;

  robot::SensorFrame read() override;
  void write(const robot::DriveCommand& command) override;
  void deactivate() noexcept override;
  /// One ARCOS motion command (serve's client); switches on firmware motion control.
  void arcos(const motion::Command& command);
  const motion::MotionControl& firmware() const { return firmware_; }
  /// The firmware's odometry (encoders integrated; the pen frame at the start pose).
  const robot::WheelOdometry& firmware_odometry() const { return firmware_odometry_; }

  config::Pose2 true_pose() const { return world_.pose(); }
  double time_s() const { return world_.time_s(); }
  int collision_count() const { return world_.collision_count(); }
  const std::vector<Contact>& collisions() const { return world_.collisions(); }

 private:
  void physics_step(robot::SensorFrame& frame);
  /// The scenario's changing objects placed as they stand at t_s (scenario events).
  void place_objects(double t_s);
  void sample_due_sensors(robot::SensorFrame& frame);

  const config::SensorsSpec& sensors_;
  const config::BodySpec& body_;
  std::int64_t steps_per_control_{10};
  World world_;
  SonarRing sonar_;
  Encoders encoders_;
  std::optional<Rng> laser_noise_, sonar_noise_;
  std::unique_ptr<SimCamera> camera_;
  robot::DriveCommand command_{};
  motion::MotionControl firmware_;
  robot::WheelOdometry firmware_odometry_;
  bool firmware_on_{false};
  motion::Measured measured() const;
  std::int64_t laser_count_{0}, camera_count_{0}, sonar_count_{0};
  const config::ScenarioSpec& scenario_;
  std::vector<config::ObjectRef> changing_;  ///< objects some event changes
  struct Placement {
    bool present{true};
    double x_m{0}, y_m{0};
    bool operator==(const Placement&) const = default;
  };
  std::vector<Placement> placed_, drawn_;  ///< of changing_: in the world, in the camera's scene
};

}  // namespace dcabot::sim
