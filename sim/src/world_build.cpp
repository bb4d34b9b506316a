// Building the world: static obstacles from the scenario and the robot body.
#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <vector>

#include "dcabot/common/units.hpp"
#include "world_state.hpp"

namespace dcabot::sim {
namespace {

constexpr double kGroundClearanceM = 0.02;  ///< body floats above the floor: no floor friction
constexpr double kMarginM = 0.002;          ///< contact margin: bodies stop 2 mm apart
constexpr int kCircleSegments = 96;         ///< cylinder polygon: within 0.06 mm of r = 0.1 m
/// Added to a mesh's box for the rays' box test: a wall face lies on its
/// box's face, where rounding could put the box entry past the hit.
constexpr double kRayBoxMarginM = 0.01;

btTransform at(double x_m, double y_m, double z_m, double yaw_rad = 0.0) {
  btTransform t;
  t.setIdentity();
  t.setOrigin(btVector3(btScalar(x_m), btScalar(y_m), btScalar(z_m)));
  t.setRotation(btQuaternion(btVector3(0, 0, 1), btScalar(yaw_rad)));
  return t;
}

std::unique_ptr<btCollisionShape> box(double sx_m, double sy_m, double sz_m) {
  auto shape = std::make_unique<btBoxShape>(
      btVector3(btScalar(sx_m / 2), btScalar(sy_m / 2), btScalar(sz_m / 2)));
  shape->setMargin(btScalar(kMarginM));
  return shape;
}

btVector3 v3(double x, double y, double z) { return {btScalar(x), btScalar(y), btScalar(z)}; }

/// A prism standing on z = 0 (local frame) over a convex polygon, counter-clockwise.
/// Obstacles are triangle meshes because Bullet's ray casts against convex
/// primitives (GJK / subsimplex) are only good to a few millimetres; ray-triangle
/// tests are exact to float precision.
std::unique_ptr<btTriangleMesh> prism(const std::vector<btVector3>& base, double height_m) {
  auto mesh = std::make_unique<btTriangleMesh>();
  const btVector3 up = v3(0, 0, height_m);
  for (std::size_t i = 0; i < base.size(); ++i) {
    const btVector3& a = base[i];
    const btVector3& b = base[(i + 1) % base.size()];
    mesh->addTriangle(a, b, b + up);
    mesh->addTriangle(a, b + up, a + up);
    if (i > 0 && i + 1 < base.size()) {
      mesh->addTriangle(base[0] + up, a + up, b + up);  // top (a fan)
      mesh->addTriangle(base[0], b, a);                 // bottom
    }
  }
  return mesh;
}

std::vector<btVector3> rectangle(double sx_m, double sy_m) {
  return {v3(-sx_m / 2, -sy_m / 2, 0), v3(sx_m / 2, -sy_m / 2, 0), v3(sx_m / 2, sy_m / 2, 0),
          v3(-sx_m / 2, sy_m / 2, 0)};
}

/// Vertices on the circle: the polygon lies inside it by at most r (1 - cos(pi / n)).
std::vector<btVector3> circle(double radius_m) {
  std::vector<btVector3> pts;
  for (int i = 0; i < kCircleSegments; ++i) {
    const double a = 2 * std::numbers::pi * i / kCircleSegments;
    pts.push_back(v3(radius_m * std::cos(a), radius_m * std::sin(a), 0));
  }
  return pts;
}

constexpr double kAwayZM = -1000;  ///< where an absent object waits

/// Registers an obstacle: its convex proxy for the robot and its mesh for rays.
World::State::Placed add_obstacle(World::State& s, std::unique_ptr<btCollisionShape> convex,
                                  double height_m, const std::vector<btVector3>& base,
                                  const btTransform& floor_pose, const std::string& name) {
  const int index = static_cast<int>(s.names.size());
  s.names.push_back(name);
  btTransform centre = floor_pose;
  centre.getOrigin().setZ(floor_pose.getOrigin().z() + btScalar(height_m / 2));
  s.add_static(std::move(convex), centre, index, kObstacleGroup, kRobotGroup);
  auto mesh = prism(base, height_m);
  auto shape = std::make_unique<btBvhTriangleMeshShape>(mesh.get(), true);
  s.meshes.push_back(std::move(mesh));
  btCollisionObject* convex_object = s.statics.back().get();
  s.add_static(std::move(shape), floor_pose, index, kSensorGroup, kRayGroup);
  World::State::RayMesh ray{s.statics.back().get(), {}};
  World::State::update_ray_box(ray);
  s.ray_meshes.push_back(ray);
  return {convex_object, ray.object, s.ray_meshes.size() - 1, 0.0, height_m};
}

void add_scenario(World::State& s, const config::ScenarioSpec& scenario) {
  const double pad_m = 2.0;  // the floor reaches past the walls
  const double fx = scenario.max_x_m - scenario.min_x_m + 2 * pad_m;
  const double fy = scenario.max_y_m - scenario.min_y_m + 2 * pad_m;
  s.names.push_back("floor");
  s.add_static(box(fx, fy, 0.1),
               at((scenario.min_x_m + scenario.max_x_m) / 2,
                  (scenario.min_y_m + scenario.max_y_m) / 2, -0.05),
               0, kFloorGroup, 0);
  for (const auto& w : scenario.walls) {
    const double dx = w.x1_m - w.x0_m, dy = w.y1_m - w.y0_m, len = std::hypot(dx, dy);
    add_obstacle(s, box(len, w.thickness_m, w.height_m), w.height_m, rectangle(len, w.thickness_m),
                 at((w.x0_m + w.x1_m) / 2, (w.y0_m + w.y1_m) / 2, 0, std::atan2(dy, dx)), w.name);
  }
  for (const auto& c : scenario.cylinders) {
    auto cylinder = std::make_unique<btCylinderShapeZ>(v3(c.radius_m, c.radius_m, c.height_m / 2));
    cylinder->setMargin(btScalar(kMarginM));
    s.cylinders.push_back(add_obstacle(s, std::move(cylinder), c.height_m, circle(c.radius_m),
                                       at(c.x_m, c.y_m, c.present ? 0 : kAwayZM), c.name));
  }
  for (const auto& b : scenario.boxes) {
    s.boxes.push_back(add_obstacle(
        s, box(b.size_x_m, b.size_y_m, b.height_m), b.height_m, rectangle(b.size_x_m, b.size_y_m),
        at(b.x_m, b.y_m, b.present ? 0 : kAwayZM, b.yaw_deg * kRadPerDeg), b.name));
    s.boxes.back().yaw_rad = b.yaw_deg * kRadPerDeg;
  }
}

}  // namespace

void World::State::add_static(std::unique_ptr<btCollisionShape> shape, const btTransform& pose,
                              int name_index, int group, int mask) {
  auto object = std::make_unique<btCollisionObject>();
  object->setCollisionShape(shape.get());
  object->setWorldTransform(pose);
  object->setUserIndex(name_index);
  object->setFriction(btScalar(0.3));
  world.addCollisionObject(object.get(), group, mask);
  shapes.push_back(std::move(shape));
  statics.push_back(std::move(object));
}

void World::State::update_ray_box(RayMesh& ray) {
  ray.object->getCollisionShape()->getAabb(ray.object->getWorldTransform(), ray.box[0], ray.box[1]);
  const btVector3 margin(kRayBoxMarginM, kRayBoxMarginM, kRayBoxMarginM);
  ray.box[0] -= margin;
  ray.box[1] += margin;
}

void World::State::add_robot(const RobotBody& robot, bool several) {
  Body& b = bodies.emplace_back();
  b.name = robot.name;
  b.spec = robot.body;
  b.name_index = static_cast<int>(names.size());
  names.push_back(robot.name);
  const config::BodySpec& body = robot.body;
  const config::Pose2& start = robot.start;
  const double height_m = body.height_m - kGroundClearanceM;
  // A plain box (not a compound) so contacts with walls and boxes use the
  // analytic box-box detector; its centre sits behind or ahead of the axle.
  b.centre_ahead_m = body.front_m - body.length_m / 2;
  auto hull = box(body.length_m, body.width_m, height_m);
  btVector3 inertia;
  hull->calculateLocalInertia(btScalar(body.mass_kg), inertia);
  btRigidBody::btRigidBodyConstructionInfo info(btScalar(body.mass_kg), nullptr, hull.get(),
                                                inertia);
  const double yaw = start.heading_deg * kRadPerDeg;
  info.m_startWorldTransform =
      at(start.x_m + b.centre_ahead_m * std::cos(yaw), start.y_m + b.centre_ahead_m * std::sin(yaw),
         kGroundClearanceM + height_m / 2, yaw);
  info.m_friction = btScalar(0.3);
  b.rigid = std::make_unique<btRigidBody>(info);
  shapes.push_back(std::move(hull));
  b.rigid->setUserIndex(b.name_index);
  b.rigid->setLinearFactor(btVector3(1, 1, 0));  // planar: x, y and yaw only
  b.rigid->setAngularFactor(btVector3(0, 0, 1));
  b.rigid->setActivationState(DISABLE_DEACTIVATION);
  b.rigid->setCcdMotionThreshold(btScalar(0.01));  // sweep fast steps: never tunnel
  b.rigid->setCcdSweptSphereRadius(btScalar(0.05));
  // Robots meet each other only when there are several (one robot: the old filter).
  world.addRigidBody(b.rigid.get(), kRobotGroup,
                     several ? kObstacleGroup | kRobotGroup : kObstacleGroup);
  b.outline_bottom_m = kGroundClearanceM;
  b.outline_top_m = std::max(body.height_m, robot.outline_top_m);
  if (!several) return;
  // The exact box for the other robots' rays, in the rigid body's own frame
  // (its transform is the body's): the body's footprint up to the outline top.
  std::vector<btVector3> base = rectangle(body.length_m, body.width_m);
  for (btVector3& corner : base) corner.setZ(btScalar(-height_m / 2));
  auto mesh = prism(base, b.outline_top_m - kGroundClearanceM);
  auto shape = std::make_unique<btBvhTriangleMeshShape>(mesh.get(), true);
  meshes.push_back(std::move(mesh));
  add_static(std::move(shape), b.rigid->getWorldTransform(), b.name_index, kSensorGroup, kRayGroup);
  b.ray = RayMesh{statics.back().get(), {}};
  update_ray_box(*b.ray);
}

void World::place(const config::ObjectRef& object, bool present, double x_m, double y_m) {
  State& s = *state_;
  State::Placed& p = (object.box ? s.boxes : s.cylinders).at(object.index);
  const btTransform floor_pose = at(x_m, y_m, present ? 0 : kAwayZM, p.yaw_rad);
  btTransform centre = floor_pose;
  centre.getOrigin().setZ(btScalar((present ? 0 : kAwayZM) + p.height_m / 2));
  p.convex->setWorldTransform(centre);
  p.mesh->setWorldTransform(floor_pose);
  State::update_ray_box(s.ray_meshes.at(p.ray));
}

World::State::~State() {
  for (Body& b : bodies) world.removeRigidBody(b.rigid.get());
  for (auto& object : statics) world.removeCollisionObject(object.get());
}

World::World(const config::ScenarioSpec& scenario, const config::BodySpec& body,
             double physics_rate_hz, const config::Pose2& start)
    : World(scenario, std::vector<RobotBody>{{"robot", body, start}}, physics_rate_hz) {}

World::World(const config::ScenarioSpec& scenario, const std::vector<RobotBody>& robots,
             double physics_rate_hz)
    : state_(std::make_unique<State>()) {
  if (robots.empty()) throw std::invalid_argument("sim::World needs at least one robot");
  state_->step_s = 1.0 / physics_rate_hz;
  state_->world.setGravity(btVector3(0, 0, 0));  // planar body: gravity has nothing to do
  add_scenario(*state_, scenario);
  state_->bodies.reserve(robots.size());
  for (const RobotBody& robot : robots) state_->add_robot(robot, robots.size() > 1);
  state_->pair_contacts.assign(robots.size() * robots.size(), 0);
}

World::~World() = default;

}  // namespace dcabot::sim
