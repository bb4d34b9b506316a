#include "dcabot/robot/controller.hpp"

#include <stdexcept>
#include <utility>

#include "dcabot/robot/normal.hpp"

namespace dcabot::robot {

Controller::Controller(const config::Config& config, std::uint64_t behaviour_seed,
                       std::uint64_t dca_seed)
    : Controller(config, Vision::from_config(config), behaviour_seed, dca_seed) {}

Controller::Controller(const config::Config& config, Vision vision, std::uint64_t behaviour_seed,
                       std::uint64_t dca_seed, const classify::ClassifierModels* models,
                       const LocalisationMap* map, std::uint64_t localisation_seed)
    : robot_(config.robot),
      sensors_(config.sensors),
      vision_(std::move(vision)),
      signals_(config.robot.signals, static_cast<int>(config.sensors.sonar.transducers.size())),
      odometry_(config.robot.body, config.scenario.start),
      localiser_(config, map, localisation_seed),
      behaviours_(config.robot.controller, behaviour_seed) {
  if (!models) {
    own_models_ = std::make_shared<const classify::ClassifierModels>(
        classify::ClassifierModels::load(config));
    models = own_models_.get();
  }
  classifier_ = classify::make_classifier(config, dca_seed, *models);
  if (config.robot.pamp.source == config::PampSource::normal_model) {
    if (!models->normal) throw std::logic_error("robot.pamp.source normal_model without its model");
    normal_ = &*models->normal;
  }
  if (config.robot.controller.behaviour == config::Behaviour::aria_wander)
    aria_.emplace(config.robot.controller, config.robot.body.radius_m);
  if (config.patrol.route == config::Route::coverage) coverage_.emplace(config);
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

Decision Controller::decide(const SensorFrame& frame, const config::Pose2& believed) {
  std::optional<DriveCommand> route;
  if (coverage_) {
    const bool overruled =
        previous_winner_ == BehaviourId::stop || previous_winner_ == BehaviourId::avoid ||
        previous_winner_ == BehaviourId::recovery || previous_winner_ == BehaviourId::bumpers;
    route = coverage_->propose(frame.stamp_s, believed, view_ ? *view_ : own_, overruled);
  }
  if (!aria_) return behaviours_.decide(perception(frame), route);
  AriaInputs in;
  in.t_s = frame.stamp_s;
  in.points = obstacle_points(signals_.laser(), sensors_.laser.mount_x_m, signals_.sonar_ranges_m(),
                              sensors_.sonar);
  in.heading_deg = odometry_.heading_deg();
  in.vel_mmps = odometry_.v_mps() * 1000.0;
  in.left_stalled = in.right_stalled = frame.stalled;
  in.front_bumpers = frame.front_bumpers;
  in.rear_bumpers = frame.rear_bumpers;
  return aria_->decide(in, route);
}

CycleRecord Controller::step(const SensorFrame& frame) {
  // Sense: each part of the frame updates its own consumer; the rest holds.
  if (frame.camera) seen_ = vision_.analyse(*frame.camera);
  signals_.update(frame);
  odometry_.update(frame);
  localiser_.update(odometry_, frame);

  const Estimate believed = localiser_.estimate(odometry_);
  const config::Pose2 pose{believed.x_m, believed.y_m, believed.heading_deg};
  const double normal_error =
      normal_ && signals_.laser()
          ? normal_error_at(*normal_, pose, *signals_.laser(), seen_.area_px)
          : 0.0;  // no scan yet: nothing to compare
  CycleRecord r = cycle_record(
      robot_, {.cycle = cycle_,
               .t_s = frame.stamp_s,
               .area_px = seen_.area_px,
               .danger = signals_.danger(),
               .safe = signals_.safe(),
               .v_mps = odometry_.v_mps(),
               .omega_radps = odometry_.omega_radps(),
               .dead_reckoned = {odometry_.x_m(), odometry_.y_m(), odometry_.heading_deg()},
               .believed = pose,
               .normal_error = normal_error});

  // Classify (never steers), then decide.
  classifier_->cycle({r.t_s, {r.pamp, r.danger, r.safe}, r.antigen, r.copies, r.cycle},
                     r.presentations);
  for (const dca::Presentation& p : r.presentations) own_.add(p);
  const Decision decision = decide(frame, pose);
  r.command = decision.command;
  r.behaviour = decision.winner;
  previous_ = decision.command;
  previous_winner_ = decision.winner;
  ++cycle_;
  return r;
}

std::vector<dca::Presentation> Controller::finish(double t_s) {
  std::vector<dca::Presentation> presented;
  classifier_->finish(t_s, presented);
  for (const dca::Presentation& p : presented) own_.add(p);
  return presented;
}

}  // namespace dcabot::robot
