#pragma once
// What the Pioneer's ARCOS firmware does with motion commands: one model,
// shared by the simulated device and `dcabot serve`.
//
// Two channels, each with its own mode. Translation: a velocity setpoint
// (VEL, VEL2, STOP) or a distance to go (MOVE, which ends at its distance).
// Rotation: a velocity setpoint (RVEL, ROTATE, VEL2, STOP) or a heading held by
// a controller (HEAD absolute, DHEAD relative to the heading now) until another
// rotational command replaces it. Position goals follow the time-optimal
// profile under the deceleration limit (speed = min(max, sqrt(2 decel togo))),
// so a move or turn is trapezoidal (or triangular when short); every speed
// change is ramped at SETA/SETRA's acceleration (speeding up) or deceleration
// (slowing down), and capped by SETV/SETRV. ESTOP stops at once.
#include <cstdint>
#include <string_view>

namespace dcabot::motion {

/// The settable limits (SETV, SETRV, SETA, SETRA), at ARCOS's defaults; the
/// CONFIG reply reports these (its current-limit fields).
struct Limits {
  double trans_vel_max_mmps{1500};  ///< SETV: caps VEL, VEL2's mean and MOVE
  double trans_accel_mmps2{300};    ///< SETA +
  double trans_decel_mmps2{300};    ///< SETA -
  double rot_vel_max_dps{300};      ///< SETRV: caps RVEL, ROTATE and heading turns
  double rot_accel_dps2{100};       ///< SETRA +
  double rot_decel_dps2{100};       ///< SETRA -
};

/// The absolute tops (CONFIG's TransVelTop, RotVelTop, TransAccTop, RotAccTop):
/// a SET command beyond them is clipped to them.
struct Tops {
  double trans_vel_mmps{2200};
  double rot_vel_dps{500};
  double trans_accel_mmps2{1000};
  double rot_accel_dps2{300};
};

enum class Op : std::uint8_t {
  vel,     ///< mm/s
  rvel,    ///< deg/s
  vel2,    ///< left mm/s (arg), right mm/s (arg2)
  head,    ///< absolute heading, deg
  dhead,   ///< heading change from the heading now, deg
  move,    ///< mm, forward positive
  rotate,  ///< deg/s (ARCOS: the same as RVEL)
  stop,    ///< both channels to zero, at the deceleration limits
  estop,   ///< both channels to zero at once
  setv,    ///< mm/s
  setrv,   ///< deg/s
  seta,    ///< mm/s^2: positive sets the acceleration, negative the deceleration
  setra,   ///< deg/s^2, likewise
};
std::string_view op_name(Op op);

struct Command {
  Op op{Op::stop};
  int arg{0};
  int arg2{0};  ///< VEL2's right wheel
  bool operator==(const Command&) const = default;
};

/// What the firmware measures from its encoders: heading and the distance the
/// robot's centre has travelled (forward positive, cumulative).
struct Measured {
  double heading_rad{0};
  double travel_m{0};
};

enum class TransMode : std::uint8_t { velocity, distance };
enum class RotMode : std::uint8_t { velocity, heading };

/// The ramped setpoints the wheels are driven at.
struct Drive {
  double v_mps{0};
  double omega_radps{0};
};

class MotionControl {
 public:
  /// `wheel_base_m` converts VEL2's wheel speeds into the two channels.
  explicit MotionControl(double wheel_base_m, Limits limits = {}, Tops tops = {});

  /// Takes one command; `now` is what the encoders say at that moment.
  void apply(const Command& command, const Measured& now);
  /// Advances the control by dt_s and returns the drive to apply over it.
  Drive step(double dt_s, const Measured& now);

  const Limits& limits() const { return limits_; }
  const Drive& drive() const { return drive_; }
  TransMode trans_mode() const { return trans_mode_; }
  RotMode rot_mode() const { return rot_mode_; }
  double heading_goal_rad() const { return heading_goal_rad_; }
  double travel_goal_m() const { return travel_goal_m_; }
  /// True once a MOVE has covered its distance (until the next MOVE).
  bool move_done() const { return trans_mode_ == TransMode::velocity && moved_; }

 private:
  double trans_target_mps(double dt_s, const Measured& now) const;
  double rot_target_radps(double dt_s, const Measured& now) const;

  double wheel_base_m_;
  Limits limits_;
  Tops tops_;
  Drive drive_{};
  TransMode trans_mode_{TransMode::velocity};
  RotMode rot_mode_{RotMode::velocity};
  double vel_set_mps_{0};
  double rvel_set_radps_{0};
  double travel_goal_m_{0};
  double heading_goal_rad_{0};
  int move_sign_{0};  ///< direction of the MOVE under way
  bool moved_{false};
};

/// Wraps an angle to (-pi, pi].
double wrap_pi(double rad);

/// The HEAD argument a client sends to turn by change_deg from heading_now_rad:
/// the sum wrapped to (-180, 180] and rounded to a whole degree (as ArRobot does).
int heading_setpoint_deg(double heading_now_rad, double change_deg);

}  // namespace dcabot::motion
