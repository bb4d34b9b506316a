#include "dcabot/robot/behaviours.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace dcabot::robot {
namespace {

constexpr double kPi = std::numbers::pi;
constexpr double deg_to_rad(double deg) { return deg * kPi / 180.0; }
constexpr double rad_to_deg(double rad) { return rad * 180.0 / kPi; }

}  // namespace

Perception perceive(double t_s, const std::vector<ObstaclePoint>& points, double body_radius_m) {
  Perception p;
  p.t_s = t_s;
  for (const ObstaclePoint& point : points) {
    const double clearance_m = std::max(0.0, std::hypot(point.x_m, point.y_m) - body_radius_m);
    const double bearing_deg = rad_to_deg(std::atan2(point.y_m, point.x_m));
    if (std::abs(bearing_deg) <= Perception::kFrontHalfDeg)
      p.front_m = std::min(p.front_m, clearance_m);
    if (std::abs(bearing_deg) < 90.0)  // what lies on the path counts more than what is beside it
      p.ahead_m = std::min(p.ahead_m, clearance_m / std::cos(deg_to_rad(bearing_deg)));
    if (bearing_deg > 0.0 && bearing_deg <= 90.0) p.left_m = std::min(p.left_m, clearance_m);
    if (bearing_deg < 0.0 && bearing_deg >= -90.0) p.right_m = std::min(p.right_m, clearance_m);
  }
  return p;
}

std::vector<ObstaclePoint> obstacle_points(const std::optional<LaserScan>& scan,
                                           double laser_mount_x_m,
                                           const std::vector<std::optional<double>>& sonar_m,
                                           const config::SonarSpec& sonar) {
  std::vector<ObstaclePoint> points;
  if (scan) {
    for (std::size_t i = 0; i < scan->range_m.size(); ++i) {
      const double r = scan->range_m[i];
      if (!std::isfinite(r) || r < 0.0 || r >= scan->range_max_m) continue;
      const double a = scan->angle_min_rad + static_cast<double>(i) * scan->angle_increment_rad;
      points.push_back({laser_mount_x_m + r * std::cos(a), r * std::sin(a)});
    }
  }
  const std::size_t count = std::min(sonar_m.size(), sonar.transducers.size());
  for (std::size_t i = 0; i < count; ++i) {
    if (!sonar_m[i] || *sonar_m[i] >= sonar.range_max_m) continue;
    const config::SonarTransducer& t = sonar.transducers[i];
    const double h = deg_to_rad(t.heading_deg);
    points.push_back({t.x_m + *sonar_m[i] * std::cos(h), t.y_m + *sonar_m[i] * std::sin(h)});
  }
  return points;
}

std::string_view behaviour_name(BehaviourId id) {
  switch (id) {
    case BehaviourId::teleop:
      return "teleop";
    case BehaviourId::recovery:
      return "recovery";
    case BehaviourId::stop:
      return "stop";
    case BehaviourId::avoid:
      return "avoid";
    case BehaviourId::wander:
      return "wander";
    case BehaviourId::bumpers:
      return "bumpers";
    case BehaviourId::route:
      return "route";
    case BehaviourId::none:
      break;
  }
  return "none";
}

int TurnLatch::choose(const Perception& p) {
  if (direction == 0) direction = p.left_m >= p.right_m ? 1 : -1;
  return direction;
}

void Teleop::set(const DriveCommand& command, double until_s) {
  command_ = command;
  until_s_ = until_s;
}

std::optional<DriveCommand> Teleop::propose(const Perception& p) const {
  if (p.t_s < until_s_) return command_;
  return std::nullopt;
}

Recovery::Recovery(const config::ControllerSpec& spec, const RecoveryTuning& tuning,
                   TurnLatch& latch)
    : spec_(spec), tuning_(tuning), latch_(latch) {}

std::optional<DriveCommand> Recovery::propose(const Perception& p) {
  const double omega_max = deg_to_rad(spec_.omega_max_dps);
  if (p.t_s < turn_until_s_) return DriveCommand{0.0, turn_rad_s_};
  const bool commanded = p.previous.v_mps >= 0.5 * spec_.cruise_speed_mps ||
                         std::abs(p.previous.omega_radps) >= 0.5 * omega_max;
  const bool still = std::abs(p.v_mps) < tuning_.moving_fraction * spec_.cruise_speed_mps &&
                     std::abs(p.omega_radps) < tuning_.moving_fraction * omega_max;
  if (!p.stalled && !(commanded && still)) {
    stuck_since_s_.reset();
    return std::nullopt;
  }
  if (!stuck_since_s_) stuck_since_s_ = p.t_s;
  if (!p.stalled && p.t_s - *stuck_since_s_ < tuning_.stuck_s) return std::nullopt;
  // A blocked turn is undone the other way; a blocked drive turns to the freer side.
  int direction = latch_.choose(p);
  if (std::abs(p.previous.omega_radps) >= 0.5 * omega_max)
    direction = p.previous.omega_radps > 0 ? -1 : 1;
  turn_rad_s_ = direction * omega_max;
  turn_until_s_ = p.t_s + tuning_.turn_s;
  stuck_since_s_.reset();
  return DriveCommand{0.0, turn_rad_s_};
}

std::optional<DriveCommand> Stop::propose(const Perception& p) {
  if (p.front_m >= spec_.stop_distance_m) return std::nullopt;
  return DriveCommand{0.0, latch_.choose(p) * deg_to_rad(spec_.omega_max_dps)};
}

std::optional<DriveCommand> Avoid::propose(const Perception& p) {
  if (p.ahead_m >= spec_.avoid_distance_m && p.front_m >= spec_.stop_distance_m) {
    latch_.direction = 0;  // clear: the next obstacle chooses afresh
    return std::nullopt;
  }
  const double band_m = spec_.avoid_distance_m - spec_.stop_distance_m;
  const double fraction =
      band_m > 0 ? std::clamp((p.ahead_m - spec_.stop_distance_m) / band_m, 0.0, 1.0) : 0.0;
  return DriveCommand{spec_.cruise_speed_mps * fraction,
                      latch_.choose(p) * deg_to_rad(spec_.omega_max_dps)};
}

Wander::Wander(const config::ControllerSpec& spec, std::uint64_t seed) : spec_(spec), rng_(seed) {}

std::optional<DriveCommand> Wander::propose(const Perception& p) {
  if (!next_change_s_ || p.t_s >= *next_change_s_) {
    turn_radps_ = deg_to_rad(rng_.uniform(-spec_.wander_turn_dps, spec_.wander_turn_dps));
    next_change_s_ = p.t_s + spec_.wander_change_s * rng_.uniform(0.5, 1.5);
  }
  return DriveCommand{spec_.cruise_speed_mps, turn_radps_};
}

Behaviours::Behaviours(const config::ControllerSpec& spec, std::uint64_t seed,
                       const RecoveryTuning& tuning)
    : spec_(spec),
      recovery_(spec, tuning, latch_),
      stop_(spec, latch_),
      avoid_(spec, latch_),
      wander_(spec, seed) {}

Decision Behaviours::decide(const Perception& p, const std::optional<DriveCommand>& route) {
  // Every layer runs each cycle so latches and timers follow time; the first wins.
  const std::optional<DriveCommand> proposals[] = {
      spec_.teleop ? teleop_.propose(p) : std::nullopt, recovery_.propose(p), stop_.propose(p),
      avoid_.propose(p), route ? route : wander_.propose(p)};
  const BehaviourId ids[] = {BehaviourId::teleop, BehaviourId::recovery, BehaviourId::stop,
                             BehaviourId::avoid, route ? BehaviourId::route : BehaviourId::wander};
  for (std::size_t i = 0; i < std::size(ids); ++i) {
    if (!proposals[i]) continue;
    const double omega_max = deg_to_rad(spec_.omega_max_dps);
    return {DriveCommand{
                std::clamp(proposals[i]->v_mps, -spec_.cruise_speed_mps, spec_.cruise_speed_mps),
                std::clamp(proposals[i]->omega_radps, -omega_max, omega_max)},
            ids[i]};
  }
  return {};
}

}  // namespace dcabot::robot
