// The lockstep fleet: one world, per-member sensors, firmware and frame queues.
#include "dcabot/sim/sim_fleet.hpp"

#include <algorithm>
#include <cmath>
#include <deque>
#include <numbers>
#include <optional>
#include <string>

#include "dcabot/common/error.hpp"
#include "dcabot/common/rng.hpp"
#include "dcabot/config/load.hpp"
#include "dcabot/sim/camera.hpp"
#include "dcabot/sim/sensors.hpp"

namespace dcabot::sim {
namespace {

constexpr double kDueSlackS = 1e-9;  ///< sensor due times are compared in floating point

/// Where the world and the camera's scene of `s` have an object.
template <class Placement>
Placement placement(const config::ScenarioSpec& s, const config::ObjectRef& o) {
  if (o.box) return {s.boxes[o.index].present, s.boxes[o.index].x_m, s.boxes[o.index].y_m};
  return {s.cylinders[o.index].present, s.cylinders[o.index].x_m, s.cylinders[o.index].y_m};
}

std::optional<Rng> noise_stream(const config::SensorsSpec& s, std::uint64_t seed,
                                const char* purpose) {
  if (!s.noise) return std::nullopt;
  return Rng(derive_seed(seed, purpose));
}

}  // namespace

// Not in the anonymous namespace: SimFleet::Part holds one (a unity batch
// would give Part a member of internal linkage).
namespace fleet_detail {

/// Member i as a robot::Device.
class MemberDevice : public robot::Device {
 public:
  MemberDevice(SimFleet& fleet, std::size_t index) : fleet_(fleet), index_(index) {}
  robot::SensorFrame read() override { return fleet_.read(index_); }
  void write(const robot::DriveCommand& command) override { fleet_.write(index_, command); }
  void deactivate() noexcept override { fleet_.deactivate(index_); }

 private:
  SimFleet& fleet_;
  std::size_t index_;
};

}  // namespace fleet_detail

namespace {

/// A robot's sensors stand on its top plate: the others see it up to this far above
/// its highest sensor (laser or camera), so their scan planes and cameras meet it.
constexpr double kMastAboveSensorsM = 0.05;

std::vector<RobotBody> bodies_of(const std::vector<Member>& members) {
  std::vector<RobotBody> bodies;
  for (const Member& m : members) {
    if (m.config == nullptr) throw InputError("sim::SimFleet: a member without a config");
    const config::SensorsSpec& s = m.config->sensors;
    const double top_m = std::max(s.laser.height_m, s.camera.mount_z_m) + kMastAboveSensorsM;
    bodies.push_back({m.name, m.config->robot.body, m.start, top_m});
  }
  return bodies;
}

/// 0, 1, -1, 2, -2, ... up to +-n.
std::vector<int> outward(int n) {
  std::vector<int> out{0};
  for (int k = 1; k <= n; ++k) out.insert(out.end(), {k, -k});
  return out;
}

bool clear_of(const config::ScenarioSpec& scenario, const config::Pose2& pose, double radius_m,
              const std::vector<config::Pose2>& placed, double spacing_m) {
  for (const config::Pose2& q : placed) {
    if (std::hypot(pose.x_m - q.x_m, pose.y_m - q.y_m) < spacing_m) return false;
  }
  try {
    config::check_pose(scenario, pose, "spread_starts", "pose", radius_m);
  } catch (const InputError&) {
    return false;
  }
  return true;
}

}  // namespace

std::vector<config::Pose2> spread_starts(const config::ScenarioSpec& scenario,
                                         double robot_radius_m, std::size_t robots) {
  constexpr int kReach = 10;  ///< spacings searched each way
  const double spacing_m = 2 * robot_radius_m + 0.1;
  const config::Pose2 start = scenario.start;
  const double yaw = start.heading_deg * std::numbers::pi / 180.0;
  const double fx = std::cos(yaw), fy = std::sin(yaw);  // ahead; left is (-fy, fx)
  std::vector<config::Pose2> placed{start};
  while (placed.size() < robots) {
    bool found = false;
    for (int row : outward(kReach)) {
      for (int side : outward(kReach)) {
        const auto mm = [](double v_m) { return std::round(v_m * 1000.0) / 1000.0; };
        const config::Pose2 p{mm(start.x_m + spacing_m * (row * fx - side * fy)),
                              mm(start.y_m + spacing_m * (row * fy + side * fx)),
                              start.heading_deg};
        if ((row == 0 && side == 0) || !clear_of(scenario, p, robot_radius_m, placed, spacing_m))
          continue;
        placed.push_back(p);
        found = true;
        break;
      }
      if (found) break;
    }
    if (!found) {
      throw InputError("no clear start pose for robot " + std::to_string(placed.size()) + " of " +
                       std::to_string(robots) + " in scenario " + scenario.name);
    }
  }
  return placed;
}

struct SimFleet::Part {
  Part(SimFleet& fleet, std::size_t index, const Member& m, const config::ScenarioSpec& scenario,
       const SimOptions& options)
      : name(m.name),
        sensors(m.config->sensors),
        body(m.config->robot.body),
        sonar(m.config->sensors.sonar),
        encoders(body, sensors.encoders, noise_stream(sensors, m.world_seed, "encoders")),
        laser_noise(noise_stream(sensors, m.world_seed, "laser")),
        sonar_noise(noise_stream(sensors, m.world_seed, "sonar")),
        firmware(body.wheel_base_m),
        firmware_odometry(body, m.start),
        device(fleet, index) {
    if (options.camera) camera = std::make_unique<SimCamera>(scenario, sensors.camera);
  }
  motion::Measured measured() const {
    return {firmware_odometry.heading_rad(), firmware_odometry.travel_m()};
  }

  std::string name;
  const config::SensorsSpec& sensors;
  const config::BodySpec& body;
  SonarRing sonar;
  Encoders encoders;
  std::optional<Rng> laser_noise, sonar_noise;
  std::unique_ptr<SimCamera> camera;
  robot::DriveCommand command{};
  motion::MotionControl firmware;
  robot::WheelOdometry firmware_odometry;
  bool firmware_on{false};
  std::int64_t laser_count{0}, camera_count{0}, sonar_count{0};
  std::vector<Placement> drawn;      ///< of changing_, in this camera's scene
  double left_mps{0}, right_mps{0};  ///< this step's wheel speeds
  std::int64_t reads{0};
  robot::SensorFrame pending;             ///< the period being advanced
  std::deque<robot::SensorFrame> frames;  ///< advanced, not yet read
  fleet_detail::MemberDevice device;
};

SimFleet::SimFleet(const config::Config& world_config, std::vector<Member> members,
                   SimOptions options)
    : scenario_(world_config.scenario), changing_(config::changing_objects(world_config.scenario)) {
  if (members.empty()) throw InputError("sim::SimFleet needs at least one member");
  const double rate_hz = members.front().config ? members.front().config->robot.controller.rate_hz
                                                : world_config.robot.controller.rate_hz;
  for (const Member& m : members) {
    if (m.config != nullptr && m.config->robot.controller.rate_hz != rate_hz)
      throw InputError("robot.controller.rate_hz: every robot of a fleet needs the same rate");
  }
  // The schema refuses such a config with its location; this guards a Config built in code.
  const auto steps = config::physics_steps_per_cycle(world_config.sim.physics_rate_hz, rate_hz);
  if (!steps) {
    throw InputError("sim.physics_rate_hz must be a whole multiple of robot.controller.rate_hz");
  }
  steps_per_control_ = *steps;
  world_ = std::make_unique<World>(scenario_, bodies_of(members), world_config.sim.physics_rate_hz);
  // The world and the scenes were built as the scenario lists its objects.
  for (const config::ObjectRef& o : changing_)
    placed_.push_back(placement<Placement>(scenario_, o));
  for (std::size_t i = 0; i < members.size(); ++i) {
    parts_.push_back(std::make_unique<Part>(*this, i, members[i], scenario_, options));
    parts_.back()->drawn = placed_;
  }
}

SimFleet::~SimFleet() = default;

std::size_t SimFleet::size() const { return parts_.size(); }
robot::Device& SimFleet::device(std::size_t i) { return parts_.at(i)->device; }
const std::string& SimFleet::name(std::size_t i) const { return parts_.at(i)->name; }
const motion::MotionControl& SimFleet::firmware(std::size_t i) const {
  return parts_.at(i)->firmware;
}
const robot::WheelOdometry& SimFleet::firmware_odometry(std::size_t i) const {
  return parts_.at(i)->firmware_odometry;
}
config::Pose2 SimFleet::true_pose(std::size_t i) const { return world_->pose(i); }
double SimFleet::time_s() const { return world_->time_s(); }
std::int64_t SimFleet::cycles() const { return cycles_; }
int SimFleet::collision_count(std::size_t i) const { return world_->collision_count(i); }
const std::vector<Contact>& SimFleet::collisions(std::size_t i) const {
  return world_->collisions(i);
}
int SimFleet::pair_contact_count(std::size_t a, std::size_t b) const {
  return world_->pair_contact_count(a, b);
}
const World& SimFleet::world() const { return *world_; }

void SimFleet::write(std::size_t i, const robot::DriveCommand& command) {
  Part& p = *parts_.at(i);
  p.command = command;
  if (!command.firmware) return;
  // What an Aria client sends for it: VEL, then HEAD or RVEL (whole mm/s and deg).
  arcos(i, {motion::Op::vel, static_cast<int>(std::lround(command.v_mps * 1000.0))});
  if (command.heading_change_deg)
    arcos(i, {motion::Op::head, motion::heading_setpoint_deg(p.firmware_odometry.heading_rad(),
                                                             *command.heading_change_deg)});
  else
    arcos(i, {motion::Op::rvel,
              static_cast<int>(std::lround(command.omega_radps * 180.0 / std::numbers::pi))});
}

void SimFleet::arcos(std::size_t i, const motion::Command& command) {
  Part& p = *parts_.at(i);
  if (!p.firmware_on) p.firmware_odometry.update(p.encoders.reading(world_->time_s()));
  p.firmware_on = true;
  p.firmware.apply(command, p.measured());
}

void SimFleet::deactivate(std::size_t i) noexcept {
  if (i >= parts_.size()) return;
  Part& p = *parts_[i];
  p.command = {};
  if (p.firmware_on) p.firmware.apply({motion::Op::estop}, p.measured());
}

robot::SensorFrame SimFleet::read(std::size_t i) {
  Part& p = *parts_.at(i);
  ++p.reads;
  while (cycles_ < p.reads) advance();
  robot::SensorFrame frame = std::move(p.frames.front());
  p.frames.pop_front();
  return frame;
}

void SimFleet::advance() {
  for (auto& p : parts_) p->pending = {};
  for (std::int64_t s = 0; s < steps_per_control_; ++s) physics_step();
  const double t_s = world_->time_s();
  for (std::size_t i = 0; i < parts_.size(); ++i) {
    Part& p = *parts_[i];
    p.pending.stamp_s = t_s;
    p.pending.encoders = p.encoders.reading(t_s);
    p.pending.true_pose = world_->pose(i);
    p.frames.push_back(std::move(p.pending));
  }
  ++cycles_;
}

void SimFleet::place_objects(double t_s) {
  const config::ScenarioSpec now = config::scenario_at(scenario_, t_s);
  for (std::size_t i = 0; i < changing_.size(); ++i) {
    const auto p = placement<Placement>(now, changing_[i]);
    if (p == placed_[i]) continue;
    world_->place(changing_[i], p.present, p.x_m, p.y_m);
    placed_[i] = p;
  }
}

void SimFleet::physics_step() {
  const double step_s = world_->step_s();
  for (std::size_t i = 0; i < parts_.size(); ++i) {
    Part& p = *parts_[i];
    const double half_base_m = p.body.wheel_base_m / 2;
    robot::DriveCommand drive = p.command;
    if (p.firmware_on) {
      const motion::Drive d = p.firmware.step(step_s, p.measured());
      drive.v_mps = d.v_mps;
      drive.omega_radps = d.omega_radps;
    }
    p.left_mps = drive.v_mps - drive.omega_radps * half_base_m;
    p.right_mps = drive.v_mps + drive.omega_radps * half_base_m;
    world_->set_wheel_speeds(i, p.left_mps, p.right_mps);
  }
  if (!changing_.empty()) place_objects(double(world_->steps() + 1) * step_s);
  world_->step();
  for (std::size_t i = 0; i < parts_.size(); ++i) {
    Part& p = *parts_[i];
    p.encoders.advance(p.left_mps * step_s, p.right_mps * step_s);
    if (p.firmware_on) p.firmware_odometry.update(p.encoders.reading(world_->time_s()));
    const bool driving = p.left_mps != 0.0 || p.right_mps != 0.0;
    p.pending.stalled = p.pending.stalled || (driving && world_->in_contact(i));
    sample_due_sensors(i);
  }
}

void SimFleet::sample_due_sensors(std::size_t i) {
  Part& p = *parts_[i];
  robot::SensorFrame& frame = p.pending;
  const double t_s = world_->time_s();
  const auto due = [t_s](std::int64_t next, double period_s) {
    return t_s + kDueSlackS >= double(next) * period_s;
  };
  if (due(p.laser_count + 1, 1.0 / p.sensors.laser.rate_hz)) {
    ++p.laser_count;
    frame.laser =
        scan_laser(*world_, i, p.sensors.laser, t_s, p.laser_noise ? &*p.laser_noise : nullptr);
  }
  // Front (0..n/2-1) and rear (n/2..n-1) arrays each fire one transducer per period, in order.
  const int per_array = p.sonar.count() / 2;
  while (per_array > 0 && due(p.sonar_count + 1, p.sensors.sonar.fire_period_s)) {
    const int slot = static_cast<int>(p.sonar_count % per_array);
    ++p.sonar_count;
    for (int index : {slot, slot + per_array}) {
      const double range_m =
          p.sonar.fire(*world_, i, index, p.sonar_noise ? &*p.sonar_noise : nullptr);
      frame.sonar.push_back({t_s, index, range_m});
    }
  }
  if (p.camera && due(p.camera_count + 1, 1.0 / p.sensors.camera.rate_hz)) {
    ++p.camera_count;
    if (placed_ != p.drawn) {
      p.camera->set_scene(scene_from_scenario(config::scenario_at(scenario_, t_s)));
      p.drawn = placed_;
    }
    if (parts_.size() > 1) {  // the other robots where they stand now
      std::vector<render::Box> others;
      for (std::size_t o = 0; o < parts_.size(); ++o) {
        if (o == i) continue;
        const BodyBox b = world_->outline(o);
        others.push_back({b.cx_m, b.cy_m, b.cz_m, b.size_x_m, b.size_y_m, b.size_z_m, b.yaw_rad,
                          kOtherRobotColour});
      }
      p.camera->set_moving_boxes(others);
    }
    frame.camera = p.camera->capture(world_->pose(i), t_s);
  }
}

}  // namespace dcabot::sim
