#include "dcabot/motion/arcos_motion.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace dcabot::motion {
namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kDegToRad = kPi / 180.0;
constexpr double kMoveDoneM = 0.0005;          ///< a MOVE this close to its goal is done
constexpr double kHeadingDeadbandRad = 0.001;  ///< about 0.06 deg: the heading is held
constexpr double kMinLimit = 1.0;              ///< mm/s, deg/s, /s^2: a zero limit would freeze

double sign(double x) { return x > 0 ? 1.0 : (x < 0 ? -1.0 : 0.0); }

/// The speed at which a goal `togo` away is reached exactly, braking at
/// `decel`: sqrt(2 decel togo) in continuous time; held for dt_s, the largest w
/// with w^2 <= 2 decel (togo - w dt_s), so a sampled controller does not overshoot.
double profile(double togo, double max, double decel, double dt_s) {
  const double b = decel * dt_s;
  return sign(togo) * std::min(max, -b + std::sqrt(b * b + 2.0 * decel * std::abs(togo)));
}

/// One step of an acceleration-limited ramp from `now` towards `target`:
/// speeding up at `accel`, slowing down (or through zero) at `decel`.
double ramp(double now, double target, double accel, double decel, double dt_s) {
  if (now * target < 0) {  // reversing: brake to zero first
    const double next = now - sign(now) * decel * dt_s;
    return sign(next) == sign(now) ? next : 0.0;
  }
  const bool faster = std::abs(target) > std::abs(now);
  const double step = (faster ? accel : decel) * dt_s;
  return now + std::clamp(target - now, -step, step);
}

}  // namespace

std::string_view op_name(Op op) {
  switch (op) {
    case Op::vel:
      return "VEL";
    case Op::rvel:
      return "RVEL";
    case Op::vel2:
      return "VEL2";
    case Op::head:
      return "HEAD";
    case Op::dhead:
      return "DHEAD";
    case Op::move:
      return "MOVE";
    case Op::rotate:
      return "ROTATE";
    case Op::stop:
      return "STOP";
    case Op::estop:
      return "ESTOP";
    case Op::setv:
      return "SETV";
    case Op::setrv:
      return "SETRV";
    case Op::seta:
      return "SETA";
    case Op::setra:
      return "SETRA";
  }
  return "?";
}

double wrap_pi(double rad) {
  double r = std::remainder(rad, 2.0 * kPi);  // [-pi, pi]
  if (r <= -kPi) r += 2.0 * kPi;
  return r;
}

int heading_setpoint_deg(double heading_now_rad, double change_deg) {
  const double goal_rad = wrap_pi(heading_now_rad + change_deg * kDegToRad);
  return static_cast<int>(std::lround(goal_rad / kDegToRad));
}

MotionControl::MotionControl(double wheel_base_m, Limits limits, Tops tops)
    : wheel_base_m_(wheel_base_m), limits_(limits), tops_(tops) {}

void MotionControl::apply(const Command& c, const Measured& now) {
  const double arg = c.arg;
  switch (c.op) {
    case Op::vel:
      trans_mode_ = TransMode::velocity;
      vel_set_mps_ = arg / 1000.0;
      break;
    case Op::vel2:
      trans_mode_ = TransMode::velocity;
      rot_mode_ = RotMode::velocity;
      vel_set_mps_ = (arg + c.arg2) / 2000.0;
      rvel_set_radps_ = (c.arg2 - arg) / 1000.0 / wheel_base_m_;
      break;
    case Op::rvel:
    case Op::rotate:
      rot_mode_ = RotMode::velocity;
      rvel_set_radps_ = arg * kDegToRad;
      break;
    case Op::head:
      rot_mode_ = RotMode::heading;
      heading_goal_rad_ = wrap_pi(arg * kDegToRad);
      break;
    case Op::dhead:
      rot_mode_ = RotMode::heading;
      heading_goal_rad_ = wrap_pi(now.heading_rad + arg * kDegToRad);
      break;
    case Op::move:
      trans_mode_ = TransMode::distance;
      travel_goal_m_ = now.travel_m + arg / 1000.0;
      move_sign_ = c.arg > 0 ? 1 : (c.arg < 0 ? -1 : 0);
      moved_ = false;
      break;
    case Op::stop:
    case Op::estop:
      trans_mode_ = TransMode::velocity;
      rot_mode_ = RotMode::velocity;
      vel_set_mps_ = rvel_set_radps_ = 0;
      if (c.op == Op::estop) drive_ = {};
      break;
    case Op::setv:
      limits_.trans_vel_max_mmps = std::clamp(arg, kMinLimit, tops_.trans_vel_mmps);
      break;
    case Op::setrv:
      limits_.rot_vel_max_dps = std::clamp(arg, kMinLimit, tops_.rot_vel_dps);
      break;
    case Op::seta:
      if (c.arg > 0)
        limits_.trans_accel_mmps2 = std::clamp(arg, kMinLimit, tops_.trans_accel_mmps2);
      if (c.arg < 0)
        limits_.trans_decel_mmps2 = std::clamp(-arg, kMinLimit, tops_.trans_accel_mmps2);
      break;
    case Op::setra:
      if (c.arg > 0) limits_.rot_accel_dps2 = std::clamp(arg, kMinLimit, tops_.rot_accel_dps2);
      if (c.arg < 0) limits_.rot_decel_dps2 = std::clamp(-arg, kMinLimit, tops_.rot_accel_dps2);
      break;
  }
}

double MotionControl::trans_target_mps(double dt_s, const Measured& now) const {
  const double max_mps = limits_.trans_vel_max_mmps / 1000.0;
  if (trans_mode_ == TransMode::velocity) return std::clamp(vel_set_mps_, -max_mps, max_mps);
  return profile(travel_goal_m_ - now.travel_m, max_mps, limits_.trans_decel_mmps2 / 1000.0, dt_s);
}

double MotionControl::rot_target_radps(double dt_s, const Measured& now) const {
  const double max_radps = limits_.rot_vel_max_dps * kDegToRad;
  if (rot_mode_ == RotMode::velocity) return std::clamp(rvel_set_radps_, -max_radps, max_radps);
  const double error_rad = wrap_pi(heading_goal_rad_ - now.heading_rad);
  if (std::abs(error_rad) < kHeadingDeadbandRad) return 0.0;
  return profile(error_rad, max_radps, limits_.rot_decel_dps2 * kDegToRad, dt_s);
}

Drive MotionControl::step(double dt_s, const Measured& now) {
  if (trans_mode_ == TransMode::distance) {
    const double togo_m = travel_goal_m_ - now.travel_m;
    if (std::abs(togo_m) < kMoveDoneM || togo_m * move_sign_ <= 0) {
      trans_mode_ = TransMode::velocity;  // MOVE ends at its distance
      vel_set_mps_ = 0;
      moved_ = true;
    }
  }
  drive_.v_mps = ramp(drive_.v_mps, trans_target_mps(dt_s, now), limits_.trans_accel_mmps2 / 1000.0,
                      limits_.trans_decel_mmps2 / 1000.0, dt_s);
  drive_.omega_radps =
      ramp(drive_.omega_radps, rot_target_radps(dt_s, now), limits_.rot_accel_dps2 * kDegToRad,
           limits_.rot_decel_dps2 * kDegToRad, dt_s);
  return drive_;
}

}  // namespace dcabot::motion
