#include "dcabot/robot/controller.hpp"

#include <utility>

#include "dcabot/common/units.hpp"
#include "dcabot/robot_io/antigen.hpp"

namespace dcabot::robot {

Controller::Controller(const config::Config& config, std::uint64_t behaviour_seed,
                       std::uint64_t dca_seed)
    : Controller(config, Vision::from_config(config), behaviour_seed, dca_seed) {}

Controller::Controller(const config::Config& config, Vision vision, std::uint64_t behaviour_seed,
                       std::uint64_t dca_seed, const ClassifierModels* models,
                       const LocalisationMap* map, std::uint64_t localisation_seed)
    : robot_(config.robot),
      sensors_(config.sensors),
      vision_(std::move(vision)),
      signals_(config.robot.signals, static_cast<int>(config.sensors.sonar.transducers.size())),
      odometry_(config.robot.body, config.scenario.start),
      localiser_(config, map, localisation_seed),
      behaviours_(config.robot.controller, behaviour_seed),
      classifier_(config, dca_seed, models) {
  if (config.robot.controller.behaviour == config::Behaviour::aria_wander)
    aria_.emplace(config.robot.controller, config.robot.body.radius_m);
}

Perception Controller::perception(const SensorFrame& frame) const {
  const auto points = obstacle_points(signals_.laser(), sensors_.laser.mount_x_m,
                                      signals_.sonar_ranges_m(), sensors_.sonar);
  Perception p = perceive(frame.stamp_s, points, robot_.body.radius_m);
  p.v_mps = odometry_.v_mps();
  p.omega_radps = odometry_.omega_radps();
  p.stalled = frame.stalled;
  p.previous = previous_;
  return p;
}

Decision Controller::decide(const SensorFrame& frame) {
  if (!aria_) return behaviours_.decide(perception(frame));
  AriaInputs in;
  in.t_s = frame.stamp_s;
  in.points = obstacle_points(signals_.laser(), sensors_.laser.mount_x_m, signals_.sonar_ranges_m(),
                              sensors_.sonar);
  in.heading_deg = odometry_.heading_deg();
  in.vel_mmps = odometry_.v_mps() * 1000.0;
  in.left_stalled = in.right_stalled = frame.stalled;
  in.front_bumpers = frame.front_bumpers;
  in.rear_bumpers = frame.rear_bumpers;
  return aria_->decide(in);
}

CycleRecord Controller::step(const SensorFrame& frame) {
  // Sense: each part of the frame updates its own consumer; the rest holds.
  if (frame.camera) seen_ = vision_.analyse(*frame.camera);
  signals_.update(frame);
  odometry_.update(frame);
  localiser_.update(odometry_, frame);

  CycleRecord r;
  r.cycle = cycle_;
  r.t_s = frame.stamp_s;
  r.area_px = seen_.area_px;
  r.pamp = seen_.pamp;
  r.danger = signals_.danger();
  r.safe = signals_.safe();
  r.v_mps = odometry_.v_mps();
  r.omega_radps = odometry_.omega_radps();
  r.x_m = odometry_.x_m();
  r.y_m = odometry_.y_m();
  r.heading_deg = odometry_.heading_deg();
  const Estimate believed = localiser_.estimate(odometry_);
  r.est_x_m = believed.x_m;
  r.est_y_m = believed.y_m;
  r.est_heading_deg = believed.heading_deg;
  r.antigen = antigen_id(robot_.antigen, r.est_x_m, r.est_y_m, r.est_heading_deg);
  const config::ControllerSpec& c = robot_.controller;
  r.copies = antigen_copies(r.v_mps, rad_to_deg(r.omega_radps), c.v_max_mps, c.omega_max_dps);

  // Classify (never steers), then decide.
  r.presentations =
      classifier_.cycle(frame.stamp_s, {r.pamp, r.danger, r.safe}, r.antigen, r.copies, cycle_);
  const Decision decision = decide(frame);
  r.command = decision.command;
  r.behaviour = decision.winner;
  previous_ = decision.command;
  ++cycle_;
  return r;
}

}  // namespace dcabot::robot
