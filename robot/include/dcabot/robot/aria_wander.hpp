#pragma once
// Aria's wander example as a behaviour: the actions StallRecover (100),
// Bumpers (75), AvoidFront "near" (50), AvoidFront "far" (49) and
// ConstantVelocity (25), fired highest priority first each cycle with what the
// higher ones already want, and resolved as ArPriorityResolver resolves them:
// per channel, strengths add up to 1 and the first full-strength desire wins.
// The resolved desire becomes what ArRobot sends: VEL, and HEAD (heading now
// plus the desired change) or RVEL. The robot's firmware (motion/) turns it.
// Written from reading AriaCoda's actions; no Aria code is used.
#include <cstdint>
#include <optional>
#include <vector>

#include "dcabot/config/spec.hpp"
#include "dcabot/robot/behaviours.hpp"

namespace dcabot::robot {

/// What Aria's actions read from ArRobot each cycle (mm, deg, ms as Aria's).
struct AriaInputs {
  double t_s{0};
  std::vector<ObstaclePoint> points;  ///< range readings, robot frame (metres)
  double heading_deg{0};              ///< odometry heading
  double vel_mmps{0};                 ///< measured translational velocity
  bool left_stalled{false}, right_stalled{false};
  unsigned front_bumpers{0};  ///< bit i: front bumper i hit
  unsigned rear_bumpers{0};   ///< bit i: rear bumper i hit
};

/// One desire channel of ArActionDesired: a value and its strength (0..1).
struct AriaChannel {
  double value{0};
  double strength{0};
  void set(double v) { value = v, strength = 1.0; }
};

/// An action's desire: velocity, and heading (absolute, converted into a
/// change by the resolver), heading change, or rotational velocity.
struct AriaDesire {
  AriaChannel vel;            ///< mm/s
  AriaChannel delta_heading;  ///< deg
  AriaChannel rot_vel;        ///< deg/s
  std::optional<double> heading_deg;
  bool any() const;
};

/// The closest reading from the centre whose bearing lies strictly between
/// start_deg and end_deg, sweeping counter-clockwise (ArRobot's
/// checkRangeDevicesCurrentPolar): distance (mm) and bearing (deg); 32000 mm if none.
struct PolarReading {
  double dist_mm{32000};
  double angle_deg{0};
};
PolarReading closest_polar(const std::vector<ObstaclePoint>& points, double start_deg,
                           double end_deg);

class AriaStallRecover {
 public:
  AriaStallRecover(const config::StallRecoverSpec& spec, double radius_mm)
      : spec_(spec), radius_mm_(radius_mm) {}
  std::optional<AriaDesire> fire(const AriaInputs& in, const AriaDesire& current);

 private:
  enum Doing : int { kBack = 1, kForward = 2, kTurn = 4, kTurnLeft = 8, kTurnRight = 16 };
  void doit(const AriaInputs& in, AriaDesire& out);
  config::StallRecoverSpec spec_;
  double radius_mm_;
  bool going_{false};
  int count_{-1};
  int doing_{0};
  int sequence_pos_{0};
  std::int64_t last_fired_s_{-1000};
  double desired_heading_deg_{0};
};

class AriaBumpers {
 public:
  explicit AriaBumpers(const config::BumpersSpec& spec) : spec_(spec) {}
  std::optional<AriaDesire> fire(const AriaInputs& in);

 private:
  config::BumpersSpec spec_;
  bool firing_{false};
  double start_back_s_{0};
  double speed_mmps_{0};
  double heading_deg_{0};
};

class AriaAvoidFront {
 public:
  explicit AriaAvoidFront(const config::AvoidFrontSpec& spec, double radius_mm)
      : spec_(spec), radius_mm_(radius_mm) {}
  std::optional<AriaDesire> fire(const AriaInputs& in, const AriaDesire& current);

 private:
  config::AvoidFrontSpec spec_;
  double radius_mm_;
  int turning_{0};  ///< +1 left, -1 right, 0 not turning
  double turn_amount_deg_{0};
  unsigned sectors_{0};  ///< 45-degree heading sectors visited while turning (ArSectors<8>)
};

/// What the resolver's desire makes ArRobot send this cycle.
struct AriaCommand {
  int vel_mmps{0};
  std::optional<double> delta_heading_deg;  ///< HEAD to heading now + this; else RVEL
  int rot_vel_dps{0};
};

class AriaWander {
 public:
  AriaWander(const config::ControllerSpec& spec, double radius_m);
  /// `route` (patrol.route coverage's command): in ConstantVelocity's place,
  /// as a velocity and a rotational velocity desire; it wins as BehaviourId::route.
  Decision decide(const AriaInputs& in, const std::optional<DriveCommand>& route = std::nullopt);
  /// The last cycle's resolved desire and its command (tests).
  const AriaDesire& resolved() const { return resolved_; }

 private:
  config::AriaWanderSpec spec_;
  AriaStallRecover recover_;
  AriaBumpers bumpers_;
  AriaAvoidFront near_, far_;
  AriaDesire resolved_{};
};

/// Merges a lower priority's desire into `into` as ArActionDesired::merge does.
void merge_desire(AriaDesire& into, const AriaDesire& lower);
/// ArRobot's translation of a resolved desire into VEL and HEAD / RVEL.
AriaCommand aria_command(const AriaDesire& resolved, double trans_vel_max_mmps);

}  // namespace dcabot::robot
