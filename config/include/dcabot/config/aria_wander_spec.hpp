#pragma once
// robot.controller.behaviour and the aria_wander behaviour's parameters: the
// actions of Aria's examples/wander.cpp with the arguments it gives them (the
// actions' own defaults where it gives none). Keys carry Aria's constructor
// argument names, in snake case with their unit.
#include "dcabot/common/schema.hpp"

namespace dcabot::config {

enum class Behaviour { dcabot, aria_wander };

inline constexpr schema::Choice<Behaviour> kBehaviours[] = {
    {"dcabot", Behaviour::dcabot}, {"aria_wander", Behaviour::aria_wander}};

inline const char* behaviour_name(Behaviour b) {
  for (const auto& c : kBehaviours)
    if (c.value == b) return c.name;
  return "?";
}

/// ArActionStallRecover(name, obstacleDistance, cyclesToMove, speed, degreesToTurn).
struct StallRecoverSpec {
  double obstacle_distance_mm{225};
  int cycles_to_move{50};
  double speed_mmps{150};
  double degrees_to_turn{45};
};

template <class Archive>
void visit(Archive& a, StallRecoverSpec& s) {
  a(s.obstacle_distance_mm, "obstacle_distance_mm",
    {.unit = "mm", .range = {0, 1e5}, .help = "a forward or back-up move stops this near"});
  a(s.cycles_to_move, "cycles_to_move",
    {.range = {1, 100000}, .help = "control cycles a recovery move or turn lasts at most"});
  a(s.speed_mmps, "speed_mmps",
    {.unit = "mm/s", .range = {0, 2200}, .help = "speed of a recovery move (back or forward)"});
  a(s.degrees_to_turn, "degrees_to_turn",
    {.unit = "deg",
     .range = {0, 180},
     .help = "turn of a recovery (from the heading at the stall)"});
}

/// ArActionBumpers(name, backOffSpeed, backOffTime, turnTime).
struct BumpersSpec {
  double back_off_speed_mmps{100};
  double back_off_time_ms{3000};
  double turn_time_ms{3000};
};

template <class Archive>
void visit(Archive& a, BumpersSpec& s) {
  a(s.back_off_speed_mmps, "back_off_speed_mmps",
    {.unit = "mm/s", .range = {0, 2200}, .help = "speed away from a bump"});
  a(s.back_off_time_ms, "back_off_time_ms",
    {.unit = "ms", .range = {0, 1e6}, .help = "how long to back off"});
  a(s.turn_time_ms, "turn_time_ms",
    {.unit = "ms", .range = {0, 1e6}, .help = "time allowed for the turn after backing off"});
}

/// ArActionAvoidFront(name, obstacleDistance, avoidVelocity, turnAmount).
struct AvoidFrontSpec {
  double obstacle_distance_mm{450};
  double avoid_velocity_mmps{200};
  double turn_amount_deg{15};
};

template <class Archive>
void visit(Archive& a, AvoidFrontSpec& s) {
  a(s.obstacle_distance_mm, "obstacle_distance_mm",
    {.unit = "mm",
     .range = {1, 1e5},
     .help = "an obstacle within -70..70 deg this near the body makes it turn"});
  a(s.avoid_velocity_mmps, "avoid_velocity_mmps",
    {.unit = "mm/s",
     .range = {0, 2200},
     .help = "speed while avoiding (x distance / obstacle_distance_mm; 0 inside half of it)"});
  a(s.turn_amount_deg, "turn_amount_deg",
    {.unit = "deg", .range = {0, 180}, .help = "heading change asked each cycle while avoiding"});
}

/// The wander example's "Avoid Front Near": 225 mm, speed 0 (its own type, as
/// a nested section's defaults are its type's).
struct AvoidFrontNearSpec : AvoidFrontSpec {
  AvoidFrontNearSpec() : AvoidFrontSpec{225, 0, 15} {}
};

/// ArActionConstantVelocity(name, velocity).
struct ConstantVelocitySpec {
  double velocity_mmps{400};
};

template <class Archive>
void visit(Archive& a, ConstantVelocitySpec& s) {
  a(s.velocity_mmps, "velocity_mmps",
    {.unit = "mm/s", .range = {-2200, 2200}, .help = "straight ahead at this speed"});
}

/// Aria's wander example, highest priority first.
struct AriaWanderSpec {
  StallRecoverSpec stall_recover{};
  BumpersSpec bumpers{};
  AvoidFrontNearSpec avoid_front_near{};
  AvoidFrontSpec avoid_front_far{};
  ConstantVelocitySpec constant_velocity{};
};

template <class Archive>
void visit(Archive& a, AriaWanderSpec& s) {
  a(s.stall_recover, "stall_recover", {.help = "ArActionStallRecover, priority 100"});
  a(s.bumpers, "bumpers", {.help = "ArActionBumpers, priority 75"});
  a(s.avoid_front_near, "avoid_front_near",
    {.help = "ArActionAvoidFront \"Avoid Front Near\", priority 50"});
  a(s.avoid_front_far, "avoid_front_far", {.help = "ArActionAvoidFront (defaults), priority 49"});
  a(s.constant_velocity, "constant_velocity", {.help = "ArActionConstantVelocity, priority 25"});
}

}  // namespace dcabot::config
