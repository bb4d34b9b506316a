#include "dcabot/robot/controller.hpp"

#include <numbers>
#include <utility>

#include "dcabot/robot/antigen.hpp"

namespace dcabot::robot {

Controller::Controller(const config::Config& config, std::uint64_t behaviour_seed,
                       std::uint64_t dca_seed)
    : Controller(config, Vision::from_file(config.robot.vision), behaviour_seed, dca_seed) {}

Controller::Controller(const config::Config& config, Vision vision, std::uint64_t behaviour_seed,
                       std::uint64_t dca_seed)
    : robot_(config.robot),
      sensors_(config.sensors),
      vision_(std::move(vision)),
      signals_(config.robot.signals, static_cast<int>(config.sensors.sonar.transducers.size())),
      odometry_(config.robot.body, config.scenario.start),
      behaviours_(config.robot.controller, behaviour_seed),
      classifier_(config.dca, dca_seed, config.analysis.report_period_s) {}

Perception Controller::perception(const SensorFrame& frame) const {
  const auto points = obstacle_points(signals_.laser(), sensors_.laser.mount_x_m,
                                      signals_.sonar_ranges_m(), sensors_.sonar);
  Perception p = perceive(frame.stamp_s, points, robot_.body.radius_m);
  p.v_mps = odometry_.v_mps();
  p.omega_radps = odometry_.omega_radps();
  p.stalled = frame.stalled;
  p.previous = record_.command;
  return p;
}

DriveCommand Controller::step(const SensorFrame& frame) {
  // Sense: each part of the frame updates its own consumer; the rest holds.
  if (frame.camera) {
    const VisionResult seen = vision_.analyse(*frame.camera);
    record_.area_px = seen.area_px;
    record_.pamp = seen.pamp;
  }
  signals_.update(frame);
  odometry_.update(frame);

  record_.cycle = cycle_;
  record_.t_s = frame.stamp_s;
  record_.danger = signals_.danger();
  record_.safe = signals_.safe();
  record_.v_mps = odometry_.v_mps();
  record_.omega_radps = odometry_.omega_radps();
  record_.x_m = odometry_.x_m();
  record_.y_m = odometry_.y_m();
  record_.heading_deg = odometry_.heading_deg();
  record_.antigen = antigen_id(robot_.antigen, record_.x_m, record_.y_m, record_.heading_deg);
  const config::ControllerSpec& c = robot_.controller;
  record_.copies = antigen_copies(record_.v_mps, record_.omega_radps * 180.0 / std::numbers::pi,
                                  c.v_max_mps, c.omega_max_dps);

  // Classify (never steers), then decide.
  record_.presentations =
      classifier_.cycle(frame.stamp_s, {record_.pamp, record_.danger, record_.safe},
                        record_.antigen, record_.copies, cycle_);
  const Decision decision = behaviours_.decide(perception(frame));
  record_.command = decision.command;
  record_.behaviour = decision.winner;
  ++cycle_;
  return decision.command;
}

}  // namespace dcabot::robot
