#pragma once
// Internal: the Bullet objects behind sim::World (shared by world*.cpp).
#include <btBulletDynamicsCommon.h>

#include <memory>
#include <set>
#include <string>
#include <vector>

#include "dcabot/sim/world.hpp"

namespace dcabot::sim {

/// Collision groups: sensors and the robot see obstacles, never the floor.
enum CollisionGroup : int { kRobotGroup = 1 << 6, kObstacleGroup = 1 << 7, kFloorGroup = 1 << 8 };

struct World::State {
  btDefaultCollisionConfiguration collision_config;
  btCollisionDispatcher dispatcher{&collision_config};
  btDbvtBroadphase broadphase;
  btSequentialImpulseConstraintSolver solver;
  btDiscreteDynamicsWorld world{&dispatcher, &broadphase, &solver, &collision_config};

  std::vector<std::unique_ptr<btTriangleMesh>> meshes;  ///< outlive the shapes using them
  std::vector<std::unique_ptr<btCollisionShape>> shapes;
  std::vector<std::unique_ptr<btCollisionObject>> statics;
  std::vector<std::string> names;  ///< indexed by btCollisionObject::getUserIndex()
  std::unique_ptr<btCompoundShape> body_shape;
  std::unique_ptr<btRigidBody> robot;

  config::BodySpec body;
  double step_s{0.01};
  std::int64_t steps{0};
  double left_mps{0}, right_mps{0};
  std::set<int> touching;  ///< user indices of objects touched after the last step
  std::vector<Contact> contacts;

  ~State();
  void add_static(std::unique_ptr<btCollisionShape> shape, const btTransform& pose,
                  const std::string& name, int group);
  void add_robot(const config::Pose2& start);
  void record_contacts();
};

}  // namespace dcabot::sim
