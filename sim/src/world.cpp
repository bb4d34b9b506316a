// Stepping the world, ray casts and contact bookkeeping.
#include <algorithm>
#include <array>
#include <cmath>
#include <stdexcept>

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

std::size_t World::robots() const { return state_->bodies.size(); }
const std::string& World::name(std::size_t robot) const { return state_->bodies.at(robot).name; }

void World::set_wheel_speeds(std::size_t robot, double left_mps, double right_mps) {
  State::Body& b = state_->bodies.at(robot);
  b.left_mps = left_mps;
  b.right_mps = right_mps;
}

namespace {

/// Sets the body's velocities for one step of its wheel speeds.
void drive(World::State::Body& b, double dt) {
  const double v = (b.right_mps + b.left_mps) / 2;
  const double omega = (b.right_mps - b.left_mps) / b.spec.wheel_base_m;
  const double yaw0 = yaw_of(*b.rigid), yaw1 = yaw0 + omega * dt;
  // The axle centre moves along the chord of this step's arc (direction
  // heading + half the turn, length scaled by sinc), so the integrated points
  // lie exactly on the arc; the box centre, offset from the axle, follows rigidly.
  const double half_turn = omega * dt / 2;
  const double chord = std::abs(half_turn) > 1e-9 ? std::sin(half_turn) / half_turn : 1.0;
  const double dx = v * dt * chord * std::cos(yaw0 + half_turn) +
                    b.centre_ahead_m * (std::cos(yaw1) - std::cos(yaw0));
  const double dy = v * dt * chord * std::sin(yaw0 + half_turn) +
                    b.centre_ahead_m * (std::sin(yaw1) - std::sin(yaw0));
  b.rigid->setLinearVelocity(btVector3(btScalar(dx / dt), btScalar(dy / dt), 0));
  b.rigid->setAngularVelocity(btVector3(0, 0, btScalar(omega)));
}

}  // namespace

void World::step() {
  State& s = *state_;
  for (State::Body& b : s.bodies) drive(b, s.step_s);
  s.world.stepSimulation(btScalar(s.step_s), 0);  // 0 substeps: exactly one fixed step
  ++s.steps;
  for (State::Body& b : s.bodies) {
    if (!b.ray) continue;
    b.ray->object->setWorldTransform(b.rigid->getWorldTransform());
    State::update_ray_box(*b.ray);
  }
  s.record_contacts();
}

int World::State::robot_of(const btCollisionObject* object) const {
  for (std::size_t i = 0; i < bodies.size(); ++i) {
    if (bodies[i].rigid.get() == object) return static_cast<int>(i);
  }
  return -1;
}

void World::State::record_contacts() {
  std::vector<std::set<int>> now(bodies.size());
  const int manifolds = dispatcher.getNumManifolds();
  for (int i = 0; i < manifolds; ++i) {
    const btPersistentManifold* m = dispatcher.getManifoldByIndexInternal(i);
    const int r0 = robot_of(m->getBody0()), r1 = robot_of(m->getBody1());
    if (r0 < 0 && r1 < 0) continue;
    bool touch = false;
    for (int p = 0; p < m->getNumContacts(); ++p) {
      if (m->getContactPoint(p).getDistance() < kTouchM) touch = true;
    }
    if (!touch) continue;
    if (r0 >= 0) now[std::size_t(r0)].insert(m->getBody1()->getUserIndex());
    if (r1 >= 0) now[std::size_t(r1)].insert(m->getBody0()->getUserIndex());
  }
  const std::size_t n = bodies.size();
  for (std::size_t r = 0; r < n; ++r) {
    Body& b = bodies[r];
    for (int index : now[r]) {
      if (b.touching.contains(index)) continue;
      b.contacts.push_back({double(steps) * step_s, names.at(std::size_t(index))});
      for (std::size_t o = r + 1; o < n; ++o) {  // a robot pair, counted once
        if (bodies[o].name_index == index) ++pair_contacts[r * n + o];
      }
    }
    b.touching = std::move(now[r]);
  }
}

double World::step_s() const { return state_->step_s; }
double World::time_s() const { return double(state_->steps) * state_->step_s; }
std::int64_t World::steps() const { return state_->steps; }

config::Pose2 World::pose(std::size_t robot) const {
  const State::Body& b = state_->bodies.at(robot);
  const btVector3 c = b.rigid->getWorldTransform().getOrigin();
  const double yaw = yaw_of(*b.rigid);
  return {double(c.x()) - b.centre_ahead_m * std::cos(yaw),
          double(c.y()) - b.centre_ahead_m * std::sin(yaw), rad_to_deg(yaw)};
}

BodyBox World::outline(std::size_t robot) const {
  const State::Body& b = state_->bodies.at(robot);
  const btVector3 c = b.rigid->getWorldTransform().getOrigin();
  const double height_m = b.outline_top_m - b.outline_bottom_m;
  return {double(c.x()),   double(c.y()),  b.outline_bottom_m + height_m / 2,
          b.spec.length_m, b.spec.width_m, height_m,
          yaw_of(*b.rigid)};
}

Eigen::Vector3d World::to_world(std::size_t robot, const Eigen::Vector3d& robot_point) const {
  const config::Pose2 p = pose(robot);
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
std::optional<double> World::cast_ray(std::size_t robot, const Eigen::Vector3d& from_world,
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
  // The scenario's meshes, then the other robots' (with one robot: none).
  const std::size_t statics = state_->ray_meshes.size();
  for (std::size_t m = 0; m < statics + state_->bodies.size(); ++m) {
    const State::RayMesh* found = nullptr;
    if (m < statics) {
      found = &state_->ray_meshes[m];
    } else if (m - statics != robot && state_->bodies[m - statics].ray) {
      found = &*state_->bodies[m - statics].ray;
    }
    if (found == nullptr) continue;
    const State::RayMesh& mesh = *found;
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

int World::collision_count(std::size_t robot) const {
  return static_cast<int>(state_->bodies.at(robot).contacts.size());
}
const std::vector<Contact>& World::collisions(std::size_t robot) const {
  return state_->bodies.at(robot).contacts;
}
bool World::in_contact(std::size_t robot) const {
  return !state_->bodies.at(robot).touching.empty();
}

int World::pair_contact_count(std::size_t a, std::size_t b) const {
  const std::size_t n = state_->bodies.size();
  if (a >= n || b >= n || a == b) throw std::out_of_range("pair_contact_count: robot index");
  return state_->pair_contacts[std::min(a, b) * n + std::max(a, b)];
}

std::vector<std::string> World::overlapping(std::size_t robot) const {
  struct Collect : btCollisionWorld::ContactResultCallback {
    const btCollisionObject* self{nullptr};
    std::set<int> hits;
    btScalar addSingleResult(btManifoldPoint& point, const btCollisionObjectWrapper* a, int, int,
                             const btCollisionObjectWrapper* b, int, int) override {
      const btCollisionObject* other =
          a->getCollisionObject() == self ? b->getCollisionObject() : a->getCollisionObject();
      if (point.getDistance() < 0) hits.insert(other->getUserIndex());
      return 0;
    }
  } collect;
  btRigidBody* body = state_->bodies.at(robot).rigid.get();
  collect.self = body;
  collect.m_collisionFilterGroup = kRobotGroup;
  collect.m_collisionFilterMask = body->getBroadphaseHandle()->m_collisionFilterMask;
  state_->world.contactTest(body, collect);
  std::vector<std::string> out;
  for (int index : collect.hits) out.push_back(state_->names.at(std::size_t(index)));
  return out;
}

}  // namespace dcabot::sim
