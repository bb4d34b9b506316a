#pragma once
// Subsumption (Brooks 1986; the paper's Figs. 1-2), highest priority first:
// tele-operation (optional), recovery (unstick), stop, avoid, wander. Every
// behaviour sees every cycle (so its state follows time, not who won); the
// arbiter takes the highest that proposes. Classification never steers.
#include <cstdint>
#include <limits>
#include <optional>
#include <string_view>
#include <vector>

#include "dcabot/common/rng.hpp"
#include "dcabot/config/spec.hpp"
#include "dcabot/robot_io/device.hpp"

namespace dcabot::robot {

/// An obstacle point in the robot frame (x forward, y left), metres.
struct ObstaclePoint {
  double x_m{0};
  double y_m{0};
};

/// What the behaviours see: obstacle clearances from the body edge (a circle
/// of BodySpec.radius_m), from laser and sonar together.
struct Perception {
  static constexpr double kClear = std::numeric_limits<double>::infinity();
  double t_s{0};            ///< time of the frame
  double front_m{kClear};   ///< closest obstacle within +-kFrontHalfDeg
  double ahead_m{kClear};   ///< min of clearance / cos(bearing) over |bearing| < 90 deg
  double left_m{kClear};    ///< closest obstacle with bearing in (0, 90] deg
  double right_m{kClear};   ///< closest obstacle with bearing in [-90, 0) deg
  double v_mps{0};          ///< measured translational velocity
  double omega_radps{0};    ///< measured rotational velocity
  bool stalled{false};      ///< the device reports a wheel pushing against something
  DriveCommand previous{};  ///< what the controller commanded last cycle
  static constexpr double kFrontHalfDeg = 30.0;
};

/// Clearances of `points` from a body circle of `body_radius_m`.
Perception perceive(double t_s, const std::vector<ObstaclePoint>& points, double body_radius_m);

/// Obstacle points from a laser scan (beams with an echo short of range_max,
/// from a laser mounted laser_mount_x_m ahead of the centre) and the latest
/// range of each sonar transducer (centre ray, short of sonar.range_max_m).
std::vector<ObstaclePoint> obstacle_points(const std::optional<LaserScan>& scan,
                                           double laser_mount_x_m,
                                           const std::vector<std::optional<double>>& sonar_m,
                                           const config::SonarSpec& sonar);

/// Recovery tuning (not in the YAML spec yet): stuck = commanding forward at
/// least half the cruise speed while moving slower than 10% of it, for stuck_s.
struct RecoveryTuning {
  double stuck_s{1.0};          ///< how long before recovering
  double turn_s{1.5};           ///< how long to turn in place
  double moving_fraction{0.1};  ///< measured speed below this x cruise counts as still
};

/// Stored in stream.bin as its number: append new ids last (route is the last).
/// route: patrol.route coverage's layer in wander's place (coverage.hpp).
enum class BehaviourId { none, teleop, recovery, stop, avoid, wander, bumpers, route };
inline constexpr BehaviourId kLastBehaviour = BehaviourId::route;
std::string_view behaviour_name(BehaviourId id);

/// Turn direction shared by stop and avoid, latched until clear to avoid
/// dithering between left and right in a corner.
struct TurnLatch {
  int direction{0};  ///< +1 left (CCW), -1 right, 0 not latched
  int choose(const Perception& p);
};

class Teleop {
 public:
  void set(const DriveCommand& command, double until_s);
  std::optional<DriveCommand> propose(const Perception& p) const;

 private:
  DriveCommand command_{};
  double until_s_{-std::numeric_limits<double>::infinity()};
};

class Recovery {
 public:
  Recovery(const config::ControllerSpec& spec, const RecoveryTuning& tuning, TurnLatch& latch);
  std::optional<DriveCommand> propose(const Perception& p);

 private:
  config::ControllerSpec spec_;
  RecoveryTuning tuning_;
  TurnLatch& latch_;
  std::optional<double> stuck_since_s_;
  double turn_until_s_{-std::numeric_limits<double>::infinity()};
  double turn_rad_s_{0};
};

class Stop {
 public:
  Stop(const config::ControllerSpec& spec, TurnLatch& latch) : spec_(spec), latch_(latch) {}
  std::optional<DriveCommand> propose(const Perception& p);

 private:
  config::ControllerSpec spec_;
  TurnLatch& latch_;
};

class Avoid {
 public:
  Avoid(const config::ControllerSpec& spec, TurnLatch& latch) : spec_(spec), latch_(latch) {}
  std::optional<DriveCommand> propose(const Perception& p);

 private:
  config::ControllerSpec spec_;
  TurnLatch& latch_;
};

class Wander {
 public:
  Wander(const config::ControllerSpec& spec, std::uint64_t seed);
  std::optional<DriveCommand> propose(const Perception& p);

 private:
  config::ControllerSpec spec_;
  Rng rng_;
  std::optional<double> next_change_s_;
  double turn_radps_{0};
};

struct Decision {
  DriveCommand command{};
  BehaviourId winner{BehaviourId::none};
};

/// The arbiter. Output is clipped to |v| <= cruise_speed_mps, |omega| <= omega_max_dps.
class Behaviours {
 public:
  Behaviours(const config::ControllerSpec& spec, std::uint64_t seed,
             const RecoveryTuning& tuning = {});
  Behaviours(const Behaviours&) = delete;  // the behaviours hold references to latch_
  Behaviours& operator=(const Behaviours&) = delete;

  /// Tele-operation (only when ControllerSpec.teleop): `command` until until_s.
  void set_teleop(const DriveCommand& command, double until_s) { teleop_.set(command, until_s); }
  Decision decide(const Perception& p) { return decide(p, std::nullopt); }
  /// With `route` (patrol.route coverage's command of this cycle) in wander's
  /// place: the same layers above it, and it wins as BehaviourId::route.
  Decision decide(const Perception& p, const std::optional<DriveCommand>& route);

 private:
  config::ControllerSpec spec_;
  TurnLatch latch_;
  Teleop teleop_;
  Recovery recovery_;
  Stop stop_;
  Avoid avoid_;
  Wander wander_;
};

}  // namespace dcabot::robot
