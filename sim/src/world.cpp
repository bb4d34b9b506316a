// Stepping the world, ray casts and contact bookkeeping.
#include <array>
#include <cmath>

#include "dcabot/common/units.hpp"
#include "world_state.hpp"

namespace dcabot::sim {
namespace {

constexpr btScalar kTouchM = btScalar(0.001);    ///< contact points closer than this touch
constexpr std::size_t kMaxSortedRayMeshes = 16;  ///< boxes one ray meets, sorted on the stack

btVector3 bt(const Eigen::Vector3d& v) {
  return {btScalar(v.x()), btScalar(v.y()), btScalar(v.z())};
}

double yaw_of(const btRigidBody& body) {
  const btQuaternion q = body.getWorldTransform().getRotation();
  // Rotation is about z only (angular factor 0, 0, 1).
  return 2.0 * std::atan2(double(q.z()), double(q.w()));
}

}  // namespace

void World::set_wheel_speeds(double left_mps, double right_mps) {
  state_->left_mps = left_mps;
  state_->right_mps = right_mps;
}

void World::step() {
  State& s = *state_;
  const double v = (s.right_mps + s.left_mps) / 2;
  const double omega = (s.right_mps - s.left_mps) / s.body.wheel_base_m;
  const double dt = s.step_s, yaw0 = yaw_of(*s.robot), yaw1 = yaw0 + omega * dt;
  // The axle centre moves along the chord of this step's arc (direction
  // heading + half the turn, length scaled by sinc), so the integrated points
  // lie exactly on the arc; the box centre, offset from the axle, follows rigidly.
  const double half_turn = omega * dt / 2;
  const double chord = std::abs(half_turn) > 1e-9 ? std::sin(half_turn) / half_turn : 1.0;
  const double dx = v * dt * chord * std::cos(yaw0 + half_turn) +
                    s.centre_ahead_m * (std::cos(yaw1) - std::cos(yaw0));
  const double dy = v * dt * chord * std::sin(yaw0 + half_turn) +
                    s.centre_ahead_m * (std::sin(yaw1) - std::sin(yaw0));
  s.robot->setLinearVelocity(btVector3(btScalar(dx / dt), btScalar(dy / dt), 0));
  s.robot->setAngularVelocity(btVector3(0, 0, btScalar(omega)));
  s.world.stepSimulation(btScalar(dt), 0);  // 0 substeps: exactly one fixed step
  ++s.steps;
  s.record_contacts();
}

void World::State::record_contacts() {
  std::set<int> now;
  const int manifolds = dispatcher.getNumManifolds();
  for (int i = 0; i < manifolds; ++i) {
    const btPersistentManifold* m = dispatcher.getManifoldByIndexInternal(i);
    const btCollisionObject* other = m->getBody0() == robot.get() ? m->getBody1() : m->getBody0();
    if (other == robot.get() || (m->getBody0() != robot.get() && m->getBody1() != robot.get())) {
      continue;
    }
    for (int p = 0; p < m->getNumContacts(); ++p) {
      if (m->getContactPoint(p).getDistance() < kTouchM) now.insert(other->getUserIndex());
    }
  }
  for (int index : now) {
    if (!touching.contains(index)) {
      contacts.push_back({double(steps) * step_s, names.at(std::size_t(index))});
    }
  }
  touching = std::move(now);
}

double World::step_s() const { return state_->step_s; }
double World::time_s() const { return double(state_->steps) * state_->step_s; }
std::int64_t World::steps() const { return state_->steps; }

config::Pose2 World::pose() const {
  const btVector3 c = state_->robot->getWorldTransform().getOrigin();
  const double yaw = yaw_of(*state_->robot);
  return {double(c.x()) - state_->centre_ahead_m * std::cos(yaw),
          double(c.y()) - state_->centre_ahead_m * std::sin(yaw), rad_to_deg(yaw)};
}

Eigen::Vector3d World::to_world(const Eigen::Vector3d& robot_point) const {
  const config::Pose2 p = pose();
  const double yaw = deg_to_rad(p.heading_deg);
  const double c = std::cos(yaw), s = std::sin(yaw);
  return {p.x_m + c * robot_point.x() - s * robot_point.y(),
          p.y_m + s * robot_point.x() + c * robot_point.y(), robot_point.z()};
}

// Bullet's btCollisionWorld::rayTest walks the broadphase tree and calls
// rayTestSingle on each proxy the ray's box meets and the filter lets through
// (with USE_BRUTEFORCE_RAYBROADPHASE, on every proxy). Here the only proxies
// rays may see are the sensor meshes, so they are visited directly: the same
// rayTestSingle, the same closest-hit callback, hence the same bits. Meshes go
// nearest box first, and a box entered beyond the closest hit so far is
// skipped: every hit lies a margin inside its grown box, so neither the order
// nor the skip changes the closest hit.
std::optional<double> World::cast_ray(const Eigen::Vector3d& from_world,
                                      const Eigen::Vector3d& dir_world, double max_m) const {
  const btVector3 from = bt(from_world);
  const btVector3 to = bt(from_world + dir_world * max_m);
  btCollisionWorld::ClosestRayResultCallback hit(from, to);
  btTransform from_pose, to_pose;
  from_pose.setIdentity();
  from_pose.setOrigin(from);
  to_pose.setIdentity();
  to_pose.setOrigin(to);

  // The slab test of Bullet's broadphase (btRayAabb2), in metres along the ray.
  btVector3 dir = to - from;
  const btScalar length_m = dir.length();
  dir /= length_m;
  btVector3 inverse;
  unsigned int sign[3];
  for (int k = 0; k < 3; ++k) {
    inverse[k] = dir[k] == btScalar(0) ? btScalar(BT_LARGE_FLOAT) : btScalar(1) / dir[k];
    sign[k] = inverse[k] < btScalar(0) ? 1U : 0U;
  }
  struct Candidate {
    btScalar entry_m;
    btCollisionObject* object;
  };
  std::array<Candidate, kMaxSortedRayMeshes> sorted{};
  std::size_t count = 0;
  for (const State::RayMesh& mesh : state_->ray_meshes) {
    btScalar entry_m = 0;
    if (!btRayAabb2(from, inverse, sign, mesh.box, entry_m, 0, length_m)) continue;
    if (count == sorted.size()) {  // more boxes on one ray than sorted: test in insertion order
      btCollisionWorld::rayTestSingle(from_pose, to_pose, mesh.object,
                                      mesh.object->getCollisionShape(),
                                      mesh.object->getWorldTransform(), hit);
      continue;
    }
    std::size_t i = count++;
    for (; i > 0 && sorted[i - 1].entry_m > entry_m; --i) sorted[i] = sorted[i - 1];
    sorted[i] = {entry_m, mesh.object};
  }
  for (std::size_t i = 0; i < count; ++i) {
    if (hit.m_closestHitFraction == btScalar(0)) break;  // as btSingleRayCallback::process
    if (sorted[i].entry_m >= hit.m_closestHitFraction * length_m)
      break;  // all the rest are farther
    btCollisionObject* object = sorted[i].object;
    btCollisionWorld::rayTestSingle(from_pose, to_pose, object, object->getCollisionShape(),
                                    object->getWorldTransform(), hit);
  }
  if (!hit.hasHit()) return std::nullopt;
  return double(hit.m_closestHitFraction) * max_m;
}

std::optional<double> World::cast_ray_broadphase(const Eigen::Vector3d& from_world,
                                                 const Eigen::Vector3d& dir_world,
                                                 double max_m) const {
  const btVector3 from = bt(from_world);
  const btVector3 to = bt(from_world + dir_world * max_m);
  btCollisionWorld::ClosestRayResultCallback hit(from, to);
  hit.m_collisionFilterGroup = kRayGroup;  // only the exact sensor meshes answer
  hit.m_collisionFilterMask = kSensorGroup;
  state_->world.rayTest(from, to, hit);
  if (!hit.hasHit()) return std::nullopt;
  return double(hit.m_closestHitFraction) * max_m;
}

int World::collision_count() const { return static_cast<int>(state_->contacts.size()); }
const std::vector<Contact>& World::collisions() const { return state_->contacts; }
bool World::in_contact() const { return !state_->touching.empty(); }

std::vector<std::string> World::overlapping() const {
  struct Collect : btCollisionWorld::ContactResultCallback {
    const State* s{nullptr};
    std::set<int> hits;
    btScalar addSingleResult(btManifoldPoint& point, const btCollisionObjectWrapper* a, int, int,
                             const btCollisionObjectWrapper* b, int, int) override {
      const btCollisionObject* other = a->getCollisionObject() == s->robot.get()
                                           ? b->getCollisionObject()
                                           : a->getCollisionObject();
      if (point.getDistance() < 0) hits.insert(other->getUserIndex());
      return 0;
    }
  } collect;
  collect.s = state_.get();
  collect.m_collisionFilterGroup = kRobotGroup;
  collect.m_collisionFilterMask = kObstacleGroup;
  state_->world.contactTest(state_->robot.get(), collect);
  std::vector<std::string> out;
  for (int index : collect.hits) out.push_back(state_->names.at(std::size_t(index)));
  return out;
}

}  // namespace dcabot::sim
