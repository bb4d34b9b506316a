// The lockstep device: physics steps, sensor schedules and noise streams.
#include "dcabot/sim/sim_device.hpp"

#include <cmath>
#include <numbers>

#include "dcabot/common/error.hpp"

#include "dcabot/sim/camera.hpp"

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

SimDevice::SimDevice(const config::Config& config, std::uint64_t world_seed, SimOptions options)
    : sensors_(config.sensors),
      body_(config.robot.body),
      world_(config.scenario, config.robot.body, config.sim.physics_rate_hz, config.scenario.start),
      sonar_(config.sensors.sonar),
      encoders_(config.robot.body, config.sensors.encoders,
                noise_stream(config.sensors, world_seed, "encoders")),
      laser_noise_(noise_stream(config.sensors, world_seed, "laser")),
      sonar_noise_(noise_stream(config.sensors, world_seed, "sonar")),
      firmware_(config.robot.body.wheel_base_m),
      firmware_odometry_(config.robot.body, config.scenario.start),
      scenario_(config.scenario),
      changing_(config::changing_objects(config.scenario)) {
  // The schema refuses such a config with its location; this guards a Config built in code.
  const auto steps =
      config::physics_steps_per_cycle(config.sim.physics_rate_hz, config.robot.controller.rate_hz);
  if (!steps) {
    throw InputError("sim.physics_rate_hz must be a whole multiple of robot.controller.rate_hz");
  }
  steps_per_control_ = *steps;
  if (options.camera) {
    camera_ = std::make_unique<SimCamera>(config.scenario, config.sensors.camera);
  }
  // The world and the scene were built as the scenario lists its objects.
  for (const config::ObjectRef& o : changing_)
    placed_.push_back(placement<Placement>(scenario_, o));
  drawn_ = placed_;
}

SimDevice::~SimDevice() = default;

motion::Measured SimDevice::measured() const {
  return {firmware_odometry_.heading_rad(), firmware_odometry_.travel_m()};
}

void SimDevice::write(const robot::DriveCommand& command) {
  command_ = command;
  if (!command.firmware) return;
  // What an Aria client sends for it: VEL, then HEAD or RVEL (whole mm/s and deg).
  arcos({motion::Op::vel, static_cast<int>(std::lround(command.v_mps * 1000.0))});
  if (command.heading_change_deg)
    arcos({motion::Op::head, motion::heading_setpoint_deg(firmware_odometry_.heading_rad(),
                                                          *command.heading_change_deg)});
  else
    arcos({motion::Op::rvel,
           static_cast<int>(std::lround(command.omega_radps * 180.0 / std::numbers::pi))});
}

void SimDevice::arcos(const motion::Command& command) {
  if (!firmware_on_) firmware_odometry_.update(encoders_.reading(world_.time_s()));
  firmware_on_ = true;
  firmware_.apply(command, measured());
}

void SimDevice::deactivate() noexcept {
  command_ = {};
  if (firmware_on_) firmware_.apply({motion::Op::estop}, measured());
}

void SimDevice::place_objects(double t_s) {
  const config::ScenarioSpec now = config::scenario_at(scenario_, t_s);
  for (std::size_t i = 0; i < changing_.size(); ++i) {
    const auto p = placement<Placement>(now, changing_[i]);
    if (p == placed_[i]) continue;
    world_.place(changing_[i], p.present, p.x_m, p.y_m);
    placed_[i] = p;
  }
}

robot::SensorFrame SimDevice::read() {
  robot::SensorFrame frame;
  for (std::int64_t i = 0; i < steps_per_control_; ++i) physics_step(frame);
  frame.stamp_s = world_.time_s();
  frame.encoders = encoders_.reading(frame.stamp_s);
  frame.true_pose = world_.pose();
  return frame;
}

void SimDevice::physics_step(robot::SensorFrame& frame) {
  const double half_base_m = body_.wheel_base_m / 2;
  robot::DriveCommand drive = command_;
  if (firmware_on_) {
    const motion::Drive d = firmware_.step(world_.step_s(), measured());
    drive.v_mps = d.v_mps;
    drive.omega_radps = d.omega_radps;
  }
  const double left_mps = drive.v_mps - drive.omega_radps * half_base_m;
  const double right_mps = drive.v_mps + drive.omega_radps * half_base_m;
  world_.set_wheel_speeds(left_mps, right_mps);
  if (!changing_.empty()) place_objects(double(world_.steps() + 1) * world_.step_s());
  world_.step();
  encoders_.advance(left_mps * world_.step_s(), right_mps * world_.step_s());
  if (firmware_on_) firmware_odometry_.update(encoders_.reading(world_.time_s()));
  const bool driving = left_mps != 0.0 || right_mps != 0.0;
  frame.stalled = frame.stalled || (driving && world_.in_contact());
  sample_due_sensors(frame);
}

void SimDevice::sample_due_sensors(robot::SensorFrame& frame) {
  const double t_s = world_.time_s();
  const auto due = [t_s](std::int64_t next, double period_s) {
    return t_s + kDueSlackS >= double(next) * period_s;
  };
  if (due(laser_count_ + 1, 1.0 / sensors_.laser.rate_hz)) {
    ++laser_count_;
    frame.laser = scan_laser(world_, sensors_.laser, t_s, laser_noise_ ? &*laser_noise_ : nullptr);
  }
  // Front (0..n/2-1) and rear (n/2..n-1) arrays each fire one transducer per period, in order.
  const int per_array = sonar_.count() / 2;
  while (per_array > 0 && due(sonar_count_ + 1, sensors_.sonar.fire_period_s)) {
    const int slot = static_cast<int>(sonar_count_ % per_array);
    ++sonar_count_;
    for (int index : {slot, slot + per_array}) {
      const double range_m = sonar_.fire(world_, index, sonar_noise_ ? &*sonar_noise_ : nullptr);
      frame.sonar.push_back({t_s, index, range_m});
    }
  }
  if (camera_ && due(camera_count_ + 1, 1.0 / sensors_.camera.rate_hz)) {
    ++camera_count_;
    if (placed_ != drawn_) {
      camera_->set_scene(scene_from_scenario(config::scenario_at(scenario_, t_s)));
      drawn_ = placed_;
    }
    frame.camera = camera_->capture(world_.pose(), t_s);
  }
}

}  // namespace dcabot::sim
