#include "dcabot/robot/aria_wander.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace dcabot::robot {
namespace {

constexpr double kMinStrength = 0.000001;  ///< ArActionDesired's MIN_STRENGTH
constexpr int kFrontBumpers = 5;           ///< p3dx.p: NumFrontBumpers, NumRearBumpers
constexpr int kRearBumpers = 5;
constexpr double kBumperTurnRangeDeg = 135;
constexpr double kSetHeadingCloseDeg = 3;  ///< StallRecover's and Bumpers' "turned enough"
constexpr double kBumpersMovingMmps = 25;  ///< Bumpers react only when moving faster

/// (-180, 180], as ArMath::fixAngle.
double fix_angle(double deg) {
  double r = std::remainder(deg, 360.0);
  if (r <= -180.0) r += 360.0;
  return r;
}
double sub_angle(double a, double b) { return fix_angle(a - b); }

bool angle_between(double angle, double start, double end) {
  angle = fix_angle(angle);
  start = fix_angle(start);
  end = fix_angle(end);
  return (start < end && angle > start && angle < end) ||
         (start > end && (angle > start || angle < end));
}

/// One channel of ArActionDesiredChannel::merge (no override: strength-weighted).
void merge_channel(AriaChannel& into, const AriaChannel& lower) {
  double other = lower.strength;
  const double old = into.strength;
  if (old + other > 1.0) other = 1.0 - old;
  into.strength = old + other;
  if (into.strength >= kMinStrength)
    into.value = (old * into.value + lower.value * other) / into.strength;
}

}  // namespace

bool AriaDesire::any() const {
  return vel.strength > 0 || delta_heading.strength > 0 || rot_vel.strength > 0 || heading_deg;
}

PolarReading closest_polar(const std::vector<ObstaclePoint>& points, double start_deg,
                           double end_deg) {
  PolarReading best;
  bool found = false;
  for (const ObstaclePoint& p : points) {
    const double angle_deg = std::atan2(p.y_m, p.x_m) * 180.0 / std::numbers::pi;
    if (!angle_between(angle_deg, start_deg, end_deg)) continue;
    const double dist_mm = std::hypot(p.x_m, p.y_m) * 1000.0;
    if (!found || dist_mm < best.dist_mm) best = {dist_mm, angle_deg};
    found = true;
  }
  return best;
}

void merge_desire(AriaDesire& into, const AriaDesire& lower) {
  merge_channel(into.vel, lower.vel);
  // A desire steering by heading keeps to heading; by rotational velocity, to that.
  if (into.delta_heading.strength > 0) {
    merge_channel(into.delta_heading, lower.delta_heading);
  } else if (into.rot_vel.strength > 0) {
    merge_channel(into.rot_vel, lower.rot_vel);
  } else {
    merge_channel(into.delta_heading, lower.delta_heading);
    merge_channel(into.rot_vel, lower.rot_vel);
  }
}

AriaCommand aria_command(const AriaDesire& d, double trans_vel_max_mmps) {
  AriaCommand c;
  if (d.vel.strength >= kMinStrength)
    c.vel_mmps = static_cast<int>(
        std::clamp(std::round(d.vel.value), -trans_vel_max_mmps, trans_vel_max_mmps));
  if (d.delta_heading.strength >= kMinStrength) {
    if (std::lround(d.delta_heading.value) != 0) c.delta_heading_deg = d.delta_heading.value;
  } else if (d.rot_vel.strength >= kMinStrength) {
    c.rot_vel_dps = static_cast<int>(std::lround(d.rot_vel.value));
  }
  return c;  // neither: RVEL 0 (the rotation stops)
}

// --- StallRecover -------------------------------------------------------------

std::optional<AriaDesire> AriaStallRecover::fire(const AriaInputs& in, const AriaDesire& current) {
  if (current.vel.strength >= 1.0 || current.delta_heading.strength >= 1.0 ||
      current.rot_vel.strength >= 1.0) {
    going_ = false;  // a higher priority took over
    count_ = -1;
    return std::nullopt;
  }
  AriaDesire out;
  if (!going_) {
    if (!in.left_stalled && !in.right_stalled) return std::nullopt;
    // Ten ways out, tried in turn while stalls come within 5 s of each other.
    static constexpr int kSequence[] = {kBack | kTurn,
                                        kForward | kTurn,
                                        kBack,
                                        kForward,
                                        kTurnLeft,
                                        kTurnRight,
                                        kBack | kTurnLeft,
                                        kBack | kTurnRight,
                                        kForward | kTurnLeft,
                                        kForward | kTurnRight};
    const auto now_s = static_cast<std::int64_t>(std::floor(in.t_s));  // time(NULL): whole seconds
    sequence_pos_ = now_s - last_fired_s_ <= 5 ? sequence_pos_ + 1 : 0;
    if (sequence_pos_ >= static_cast<int>(std::size(kSequence))) sequence_pos_ = 0;
    doing_ = kSequence[sequence_pos_];
    out.vel.set(0);
    out.delta_heading.set(0);
  }
  last_fired_s_ = static_cast<std::int64_t>(std::floor(in.t_s));
  doit(in, out);
  return out;
}

void AriaStallRecover::doit(const AriaInputs& in, AriaDesire& out) {
  if (count_ == -1 || !going_) {
    count_ = spec_.cycles_to_move;
    going_ = true;
    const int side = (in.left_stalled ? 1 : 0) + (in.right_stalled ? 2 : 0);
    int direction = 0;
    if (doing_ & kTurn) {
      const double right_mm = closest_polar(in.points, -120, -60).dist_mm;
      const double left_mm = closest_polar(in.points, 60, 120).dist_mm;
      if (side == 1)
        direction = -1;
      else if (side == 2)
        direction = 1;
      else
        direction = right_mm < left_mm ? 1 : -1;
    } else if (doing_ & kTurnLeft) {
      direction = 1;
    } else if (doing_ & kTurnRight) {
      direction = -1;
    }
    desired_heading_deg_ = in.heading_deg + direction * spec_.degrees_to_turn;
  } else {
    --count_;
  }
  const bool moving = doing_ & (kBack | kForward);
  const bool turning = doing_ & (kTurn | kTurnLeft | kTurnRight);
  bool trans_fired = false, rot_fired = false;
  if (moving) {
    if (!turning) out.rot_vel.set(0);
    const double dist_mm = (doing_ & kForward) ? closest_polar(in.points, -120, 120).dist_mm
                                               : closest_polar(in.points, 120, -120).dist_mm;
    const double clear_mm = dist_mm - radius_mm_;
    if (count_ <= 0 || (clear_mm > 0 && clear_mm < spec_.obstacle_distance_mm &&
                        count_ <= spec_.cycles_to_move / 2)) {
      out.vel.set(0);
    } else {
      out.vel.set((doing_ & kBack) ? -spec_.speed_mmps : spec_.speed_mmps);
      trans_fired = true;
    }
  }
  if (turning) {
    if (!moving) out.vel.set(0);
    if (count_ <= 0 || spec_.degrees_to_turn == 0 ||
        std::abs(sub_angle(in.heading_deg, desired_heading_deg_)) < kSetHeadingCloseDeg) {
      out.rot_vel.set(0);
    } else {
      out.heading_deg = desired_heading_deg_;
      rot_fired = true;
    }
  }
  if (count_ <= 0 || (!trans_fired && !rot_fired)) {
    going_ = false;  // done: nothing desired this cycle
    out = AriaDesire{};
  }
}

// --- Bumpers --------------------------------------------------------------------

namespace {

/// ArActionBumpers::findDegreesToTurn: away from the mean of the bumpers hit.
double degrees_to_turn(unsigned bumped, int bumpers) {
  double total = 0;
  int hit = 0;
  const double slice = kBumperTurnRangeDeg / bumpers;
  for (int i = 0; i < bumpers; ++i) {
    if (!(bumped & (1U << i))) continue;
    total += i * slice + slice / 2 - kBumperTurnRangeDeg / 2;
    ++hit;
  }
  total /= hit;
  return total < 0 ? -(kBumperTurnRangeDeg / 2 + total) : kBumperTurnRangeDeg / 2 - total;
}

}  // namespace

std::optional<AriaDesire> AriaBumpers::fire(const AriaInputs& in) {
  const unsigned front = in.front_bumpers & ((1U << kFrontBumpers) - 1);
  const unsigned rear = in.rear_bumpers & ((1U << kRearBumpers) - 1);
  AriaDesire out;
  if (firing_) {
    const double since_ms = (in.t_s - start_back_s_) * 1000.0;
    if (since_ms < spec_.back_off_time_ms) {
      const bool blocked = (speed_mmps_ < 0 && rear) || (speed_mmps_ > 0 && front);
      out.vel.set(blocked ? 0 : speed_mmps_);
      out.delta_heading.set(0);
      return out;
    }
    if (since_ms < spec_.back_off_time_ms + spec_.turn_time_ms &&
        std::abs(sub_angle(in.heading_deg, heading_deg_)) > kSetHeadingCloseDeg) {
      out.vel.set(0);
      out.heading_deg = heading_deg_;
      return out;
    }
    firing_ = false;
  }
  if (in.vel_mmps > kBumpersMovingMmps) {
    if (!front) return std::nullopt;
    heading_deg_ = fix_angle(in.heading_deg + degrees_to_turn(front, kFrontBumpers));
    speed_mmps_ = -spec_.back_off_speed_mmps;
  } else if (in.vel_mmps < -kBumpersMovingMmps) {
    if (!rear) return std::nullopt;
    heading_deg_ = sub_angle(in.heading_deg, degrees_to_turn(rear, kRearBumpers));
    speed_mmps_ = spec_.back_off_speed_mmps;
  } else {
    return std::nullopt;
  }
  start_back_s_ = in.t_s;
  firing_ = true;
  out.vel.set(speed_mmps_);
  out.heading_deg = heading_deg_;
  return out;
}

// --- AvoidFront -----------------------------------------------------------------

std::optional<AriaDesire> AriaAvoidFront::fire(const AriaInputs& in, const AriaDesire& current) {
  if (current.delta_heading.strength >= 1.0) turning_ = 0;
  const PolarReading closest = closest_polar(in.points, -70, 70);
  const double dist_mm = closest.dist_mm - radius_mm_;
  AriaDesire out;
  if (dist_mm > spec_.obstacle_distance_mm) {
    if (turning_ == 0) return std::nullopt;
    turning_ = 0;  // clear again: one last "go straight"
    out.delta_heading.set(0);
    return out;
  }
  if (turning_ == 0) {
    turning_ = closest.angle_deg < 0 ? 1 : -1;  // away from the obstacle's side
    turn_amount_deg_ = spec_.turn_amount_deg;
    sectors_ = 0;
  }
  // Turned through every 45-degree sector without getting clear: halve the turn.
  const double h = in.heading_deg - 360.0 * std::floor(in.heading_deg / 360.0);
  sectors_ |= 1U << std::min(7, static_cast<int>(std::floor(h)) / 45);
  if (sectors_ == 0xFFU) {
    sectors_ = 0;
    turn_amount_deg_ /= 2;
    if (turn_amount_deg_ == 0) turn_amount_deg_ = spec_.turn_amount_deg;
  }
  out.delta_heading.set(turning_ * turn_amount_deg_);
  out.vel.set(dist_mm > spec_.obstacle_distance_mm / 2
                  ? spec_.avoid_velocity_mmps * dist_mm / spec_.obstacle_distance_mm
                  : 0.0);
  return out;
}

// --- the wander -----------------------------------------------------------------

AriaWander::AriaWander(const config::ControllerSpec& spec, double radius_m)
    : spec_(spec.aria_wander),
      recover_(spec.aria_wander.stall_recover, radius_m * 1000.0),
      bumpers_(spec.aria_wander.bumpers),
      near_(spec.aria_wander.avoid_front_near, radius_m * 1000.0),
      far_(spec.aria_wander.avoid_front_far, radius_m * 1000.0) {}

Decision AriaWander::decide(const AriaInputs& in, const std::optional<DriveCommand>& route) {
  AriaDesire resolved;
  BehaviourId winner = BehaviourId::none;
  // Each action sees what the higher priorities resolved so far (ArPriorityResolver).
  const auto take = [&](std::optional<AriaDesire> d, BehaviourId id) {
    if (!d) return;
    if (d->heading_deg) {  // accountForRobotHeading: an absolute heading becomes a change
      d->delta_heading.set(sub_angle(*d->heading_deg, in.heading_deg));
      d->heading_deg.reset();
    }
    if (winner == BehaviourId::none && d->any()) winner = id;
    merge_desire(resolved, *d);
  };
  take(recover_.fire(in, resolved), BehaviourId::recovery);
  take(bumpers_.fire(in), BehaviourId::bumpers);
  take(near_.fire(in, resolved), BehaviourId::stop);
  take(far_.fire(in, resolved), BehaviourId::avoid);
  AriaDesire cruise;
  if (route) {
    cruise.vel.set(route->v_mps * 1000.0);
    cruise.rot_vel.set(route->omega_radps * 180.0 / std::numbers::pi);
  } else {
    cruise.vel.set(spec_.constant_velocity.velocity_mmps);
    cruise.delta_heading.set(0);
  }
  take(cruise, route ? BehaviourId::route : BehaviourId::wander);
  resolved_ = resolved;

  const AriaCommand c = aria_command(resolved, config::kMaxSpeedMps * 1000.0);
  DriveCommand command;
  command.firmware = true;
  command.v_mps = c.vel_mmps / 1000.0;
  command.omega_radps = c.rot_vel_dps * std::numbers::pi / 180.0;
  command.heading_change_deg = c.delta_heading_deg;
  return {command, winner};
}

}  // namespace dcabot::robot
