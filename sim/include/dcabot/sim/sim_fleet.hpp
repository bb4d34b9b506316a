#pragma once
// Several simulated P3-DX robots in one World, each a robot::Device, in
// lockstep with simulated time. Member i's k-th read() advances the world by
// its k-th control period unless some member's k-th read already did: every
// member's last written command is applied, each physics step drives every
// member's wheels (its firmware first), steps the world once, then advances
// every member's encoders and samples its sensors when due. Each member's
// frame of a period is kept until that member reads it, so the frames are the
// same whatever order the members read and write in within a cycle.
// Every robot is an obstacle to the others' laser and sonar (World) and is
// drawn in the others' cameras in kOtherRobotColour, a dark grey the vision
// never takes for a pink cylinder. What they see is its body's footprint up
// to 5 cm above its highest sensor (laser or camera, on the top plate): the
// laser's scan plane (0.33 m) lies above the body (0.237 m) and would
// otherwise pass over another robot.
// A one-member fleet is SimDevice, bit for bit.
#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "dcabot/config/spec.hpp"
#include "dcabot/motion/arcos_motion.hpp"
#include "dcabot/render/scene.hpp"
#include "dcabot/robot_io/device.hpp"
#include "dcabot/robot_io/wheel_odometry.hpp"
#include "dcabot/sim/world.hpp"

namespace dcabot::sim {

struct SimOptions {
  bool camera{true};  ///< false: no OpenGL context, frames carry no image
};

/// The colour other robots are drawn in: dark grey, saturation 0.
inline constexpr render::Colour kOtherRobotColour{0.22f, 0.22f, 0.22f};

/// One robot of a fleet.
struct Member {
  /// Its robot.* and sensors.* (body, controller rate, sensors); its scenario
  /// is not used. Referred to, never copied: it must outlive the fleet.
  const config::Config* config{nullptr};
  std::uint64_t world_seed{0};  ///< its sensor noise streams derive from it
  config::Pose2 start{};        ///< true start pose (its firmware odometry starts there too)
  std::string name;             ///< in the other robots' contact lists
};

class SimFleet {
 public:
  /// `world_config` gives the scenario and sim.physics_rate_hz (referred to:
  /// it must outlive the fleet). Every member must have the same controller rate.
  SimFleet(const config::Config& world_config, std::vector<Member> members,
           SimOptions options = {});
  SimFleet(config::Config&&, std::vector<Member>, SimOptions = {}) = delete;  // would dangle
  ~SimFleet();
  SimFleet(const SimFleet&) = delete;
  SimFleet& operator=(const SimFleet&) = delete;

  std::size_t size() const;
  /// Member i as a Device: read, write and deactivate (that member only).
  robot::Device& device(std::size_t i);
  const std::string& name(std::size_t i) const;

  robot::SensorFrame read(std::size_t i);
  void write(std::size_t i, const robot::DriveCommand& command);
  void deactivate(std::size_t i) noexcept;
  /// One ARCOS motion command for member i; switches on its firmware motion control.
  void arcos(std::size_t i, const motion::Command& command);
  const motion::MotionControl& firmware(std::size_t i) const;
  /// Member i's firmware odometry (its encoders integrated from its start pose).
  const robot::WheelOdometry& firmware_odometry(std::size_t i) const;

  config::Pose2 true_pose(std::size_t i) const;
  double time_s() const;
  std::int64_t cycles() const;  ///< control periods advanced so far
  int collision_count(std::size_t i) const;
  const std::vector<Contact>& collisions(std::size_t i) const;
  /// Contacts started between members a and b (a != b).
  int pair_contact_count(std::size_t a, std::size_t b) const;
  const World& world() const;

  struct Part;  ///< opaque: one member's sensors, firmware and frames (sim_fleet.cpp)

 private:
  void advance();
  void physics_step();
  /// The scenario's changing objects placed as they stand at t_s (scenario events).
  void place_objects(double t_s);
  void sample_due_sensors(std::size_t i);

  const config::ScenarioSpec& scenario_;
  std::int64_t steps_per_control_{10};
  std::int64_t cycles_{0};
  std::unique_ptr<World> world_;
  std::vector<std::unique_ptr<Part>> parts_;
  std::vector<config::ObjectRef> changing_;  ///< objects some event changes
  struct Placement {
    bool present{true};
    double x_m{0}, y_m{0};
    bool operator==(const Placement&) const = default;
  };
  std::vector<Placement> placed_;  ///< of changing_, in the world
};

}  // namespace dcabot::sim
