#pragma once
// The Bullet world of one run: static floor, walls, cylinders and boxes, and
// the P3-DX body, velocity-driven by its two wheel speeds. Pen frame, z up;
// the robot's pose origin is the wheel axle centre. Bullet stays behind the
// pimpl so users of this header need no Bullet include.
#include <Eigen/Core>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "dcabot/config/scenario.hpp"
#include "dcabot/config/spec.hpp"
#include "dcabot/config/timeline.hpp"

namespace dcabot::sim {

/// The start of a contact between the robot body and a static object.
struct Contact {
  double stamp_s{0};   ///< simulated time of the first touching step
  std::string object;  ///< scenario name of the object touched
};

class World {
 public:
  World(const config::ScenarioSpec& scenario, const config::BodySpec& body, double physics_rate_hz,
        const config::Pose2& start);
  ~World();
  World(const World&) = delete;
  World& operator=(const World&) = delete;

  /// Wheel surface speeds applied from the next step on (m/s, forward positive).
  void set_wheel_speeds(double left_mps, double right_mps);
  /// Advances one fixed physics step.
  void step();
  /// Puts a cylinder or box of the scenario (config/timeline.hpp) at (x_m, y_m),
  /// its yaw kept, or, not present, out of the world (1 km under the floor,
  /// where nothing meets it). Rays see it at once, the robot from the next step:
  /// an object moved into the robot pushes it out (contact resolution).
  void place(const config::ObjectRef& object, bool present, double x_m, double y_m);

  double step_s() const;  ///< fixed step length, s
  double time_s() const;  ///< simulated time: steps() * step_s()
  std::int64_t steps() const;
  config::Pose2 pose() const;  ///< true pose of the axle centre
  /// Distance along the unit vector `dir_world` from `from_world` to the nearest
  /// obstacle (walls, cylinders, boxes; never the floor or the robot) within max_m.
  std::optional<double> cast_ray(const Eigen::Vector3d& from_world,
                                 const Eigen::Vector3d& dir_world, double max_m) const;
  /// The same through Bullet's general btCollisionWorld::rayTest (broadphase
  /// tree and collision filter): the reference cast_ray is tested bit-equal against.
  std::optional<double> cast_ray_broadphase(const Eigen::Vector3d& from_world,
                                            const Eigen::Vector3d& dir_world, double max_m) const;
  /// Robot-frame point (x forward, y left, z up from the floor) in the world frame.
  Eigen::Vector3d to_world(const Eigen::Vector3d& robot_point) const;

  int collision_count() const;  ///< contacts started so far
  const std::vector<Contact>& collisions() const;
  bool in_contact() const;  ///< touching something after the last step
  /// Names of the obstacles the body overlaps now (for validating a placed pose).
  std::vector<std::string> overlapping() const;

  struct State;  ///< opaque: the Bullet objects (src/world_state.hpp)

 private:
  std::unique_ptr<State> state_;
};

}  // namespace dcabot::sim
