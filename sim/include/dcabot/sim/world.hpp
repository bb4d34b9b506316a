#pragma once
// The Bullet world of one run: static floor, walls, cylinders and boxes, and
// one or more P3-DX bodies, each velocity-driven by its two wheel speeds. Pen
// frame, z up; a robot's pose origin is its wheel axle centre. Bullet stays
// behind the pimpl so users of this header need no Bullet include.
// Robots are indexed 0..robots()-1; the calls without an index mean robot 0.
// With several robots each is an obstacle to the others: its box collides
// with them, and an exact box mesh moving with it answers every other robot's
// rays (never its own). With one robot the world is built and stepped exactly
// as it was before robots had indices (no robot mesh, no robot-robot pairs).
#include <Eigen/Core>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "dcabot/config/scenario.hpp"
#include "dcabot/config/spec.hpp"
#include "dcabot/config/timeline.hpp"

namespace dcabot::sim {

/// The start of a contact between a robot body and an object or another robot.
struct Contact {
  double stamp_s{0};   ///< simulated time of the first touching step
  std::string object;  ///< scenario name of the object touched, or the other robot's name
};

/// One robot of a world: its name (in the others' contact lists), body and start pose.
struct RobotBody {
  std::string name;
  config::BodySpec body;
  config::Pose2 start;
  /// Top of what the other robots' sensors see (body, laser, camera mast);
  /// 0 or below the body: the body's height.
  double outline_top_m{0};
};

/// A robot as the other robots' sensors see it (world frame): its body's
/// footprint from the body's underside up to its outline top; centre, full sizes, yaw.
struct BodyBox {
  double cx_m{0}, cy_m{0}, cz_m{0};
  double size_x_m{0}, size_y_m{0}, size_z_m{0};
  double yaw_rad{0};
};

class World {
 public:
  /// One robot, named "robot".
  World(const config::ScenarioSpec& scenario, const config::BodySpec& body, double physics_rate_hz,
        const config::Pose2& start);
  /// Several robots (at least one), added in this order.
  World(const config::ScenarioSpec& scenario, const std::vector<RobotBody>& robots,
        double physics_rate_hz);
  ~World();
  World(const World&) = delete;
  World& operator=(const World&) = delete;

  std::size_t robots() const;
  const std::string& name(std::size_t robot) const;

  /// Wheel surface speeds applied from the next step on (m/s, forward positive).
  void set_wheel_speeds(double left_mps, double right_mps) {
    set_wheel_speeds(0, left_mps, right_mps);
  }
  void set_wheel_speeds(std::size_t robot, double left_mps, double right_mps);
  /// Advances every robot one fixed physics step (one Bullet step for all).
  void step();
  /// Puts a cylinder or box of the scenario (config/timeline.hpp) at (x_m, y_m),
  /// its yaw kept, or, not present, out of the world (1 km under the floor,
  /// where nothing meets it). Rays see it at once, the robot from the next step:
  /// an object moved into the robot pushes it out (contact resolution).
  void place(const config::ObjectRef& object, bool present, double x_m, double y_m);

  double step_s() const;  ///< fixed step length, s
  double time_s() const;  ///< simulated time: steps() * step_s()
  std::int64_t steps() const;
  config::Pose2 pose() const { return pose(0); }  ///< true pose of the axle centre
  config::Pose2 pose(std::size_t robot) const;
  BodyBox outline(std::size_t robot) const;
  /// Distance along the unit vector `dir_world` from `from_world` to the nearest
  /// obstacle (walls, cylinders, boxes, the other robots; never the floor or
  /// robot `robot` itself) within max_m. Without an index: robot 0's rays.
  std::optional<double> cast_ray(const Eigen::Vector3d& from_world,
                                 const Eigen::Vector3d& dir_world, double max_m) const {
    return cast_ray(0, from_world, dir_world, max_m);
  }
  std::optional<double> cast_ray(std::size_t robot, const Eigen::Vector3d& from_world,
                                 const Eigen::Vector3d& dir_world, double max_m) const;
  /// The same through Bullet's general btCollisionWorld::rayTest (broadphase
  /// tree and collision filter): the reference cast_ray is tested bit-equal
  /// against. It sees every robot's mesh, robot 0's too.
  std::optional<double> cast_ray_broadphase(const Eigen::Vector3d& from_world,
                                            const Eigen::Vector3d& dir_world, double max_m) const;
  /// Robot-frame point (x forward, y left, z up from the floor) in the world frame.
  Eigen::Vector3d to_world(const Eigen::Vector3d& robot_point) const {
    return to_world(0, robot_point);
  }
  Eigen::Vector3d to_world(std::size_t robot, const Eigen::Vector3d& robot_point) const;

  int collision_count() const { return collision_count(0); }  ///< contacts started so far
  int collision_count(std::size_t robot) const;
  const std::vector<Contact>& collisions() const { return collisions(0); }
  const std::vector<Contact>& collisions(std::size_t robot) const;
  /// Contacts started between robots a and b (a != b; symmetric).
  int pair_contact_count(std::size_t a, std::size_t b) const;
  bool in_contact() const { return in_contact(0); }  ///< touching something after the last step
  bool in_contact(std::size_t robot) const;
  /// Names of the obstacles (and other robots) the body overlaps now (for
  /// validating a placed pose).
  std::vector<std::string> overlapping() const { return overlapping(0); }
  std::vector<std::string> overlapping(std::size_t robot) const;

  struct State;  ///< opaque: the Bullet objects (src/world_state.hpp)

 private:
  std::unique_ptr<State> state_;
};

}  // namespace dcabot::sim
