#pragma once
// Internal: the Bullet objects behind sim::World (shared by world*.cpp).
#include <btBulletDynamicsCommon.h>

#include <memory>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "dcabot/sim/world.hpp"

namespace dcabot::sim {

/// Collision groups. Each obstacle has two proxies: a convex one the robot
/// collides with (box-box contacts are analytic and cheap) and an exact
/// triangle mesh that only sensor rays see. Nothing sees the floor.
enum CollisionGroup : int {
  kRobotGroup = 1 << 6,
  kObstacleGroup = 1 << 7,  ///< convex physics proxies
  kSensorGroup = 1 << 8,    ///< triangle meshes for rays
  kRayGroup = 1 << 9,       ///< ray queries
  kFloorGroup = 1 << 10,
};

struct World::State {
  btDefaultCollisionConfiguration collision_config;
  btCollisionDispatcher dispatcher{&collision_config};
  btDbvtBroadphase broadphase;
  btSequentialImpulseConstraintSolver solver;
  btDiscreteDynamicsWorld world{&dispatcher, &broadphase, &solver, &collision_config};

  std::vector<std::unique_ptr<btTriangleMesh>> meshes;  ///< outlive the shapes using them
  std::vector<std::unique_ptr<btCollisionShape>> shapes;
  std::vector<std::unique_ptr<btCollisionObject>> statics;
  /// A kSensorGroup object and its box grown by a margin: every hit on the
  /// mesh lies at least the margin inside it.
  struct RayMesh {
    btCollisionObject* object{nullptr};
    btVector3 box[2];  ///< min, max corners (world frame)
  };
  std::vector<RayMesh> ray_meshes;  ///< in insertion order
  /// A cylinder or box of the scenario: its two proxies, to move them (World::place).
  struct Placed {
    btCollisionObject* convex{nullptr};
    btCollisionObject* mesh{nullptr};
    std::size_t ray{0};  ///< its index in ray_meshes
    double yaw_rad{0};
    double height_m{0};
  };
  std::vector<Placed> cylinders, boxes;  ///< as the scenario lists them
  std::vector<std::string> names;        ///< indexed by btCollisionObject::getUserIndex()
  /// One robot: its rigid box and, with several robots, the exact box mesh the
  /// other robots' rays see (moved with it after every step).
  struct Body {
    std::string name;
    config::BodySpec spec;
    std::unique_ptr<btRigidBody> rigid;            ///< origin at the box centre, not the axle
    double centre_ahead_m{0};                      ///< box centre ahead of the axle centre
    double outline_bottom_m{0}, outline_top_m{0};  ///< what others' sensors see, above the floor
    double left_mps{0}, right_mps{0};
    std::set<int> touching;  ///< user indices of objects touched after the last step
    std::vector<Contact> contacts;
    int name_index{0};           ///< its user index (into names)
    std::optional<RayMesh> ray;  ///< several robots only
  };
  std::vector<Body> bodies;
  std::vector<int> pair_contacts;  ///< robots() x robots(), [a * n + b] with a < b

  double step_s{0.01};
  std::int64_t steps{0};

  ~State();
  void add_static(std::unique_ptr<btCollisionShape> shape, const btTransform& pose, int name_index,
                  int group, int mask);
  void add_robot(const RobotBody& robot, bool several);
  void record_contacts();
  /// The box a ray mesh is tested against: its shape's, grown by a margin.
  static void update_ray_box(RayMesh& ray);
  /// The robot whose rigid body `object` is, or -1.
  int robot_of(const btCollisionObject* object) const;
};

}  // namespace dcabot::sim
