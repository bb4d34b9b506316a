#pragma once
// Several robots in one world (the paper's future work): the `robots:` list
// of an experiment file and the `patrol:` section saying how the robots share
// what they learn over a radio and how they choose where to go.
//
//   robots:
//     - {name: scout, start: {x_m: 0.6, y_m: 0.6, heading_deg: 45}}
//     - name: guard
//       start: {x_m: 2.4, y_m: 2.4, heading_deg: 225}
//       robot: {localisation: {method: mcl}}     # any robot.*, sensors.*,
//       p3dx: {port: tcp://127.0.0.1:8102}       # p3dx.* or device key
//
// An entry's robot, sensors, p3dx and device keys override the file's for that
// robot alone. Without `robots:` the run is today's one robot.
#include <cstdint>
#include <string>

#include "dcabot/common/schema.hpp"

namespace dcabot::config {

/// none: each robot on its own; presentations: every mature and semi-mature
/// presentation is sent to the others; mcav: each robot's MCAV table (counts
/// per antigen type) is sent every mcav_period_s.
enum class Sharing { none, presentations, mcav };

inline constexpr schema::Choice<Sharing> kSharings[] = {
    {"none", Sharing::none}, {"presentations", Sharing::presentations}, {"mcav", Sharing::mcav}};

/// wander: the configured behaviour per robot; coverage: goals in the antigen
/// squares the robot's merged view has seen least, driven to by a planner.
enum class Route { wander, coverage };

inline constexpr schema::Choice<Route> kRoutes[] = {{"wander", Route::wander},
                                                    {"coverage", Route::coverage}};

struct RadioSpec {
  double range_m{1000.0};  ///< farther apart than this (true positions): nothing arrives
  double loss{0.0};        ///< per message and recipient, drawn from the radio's own generator
  double latency_s{0.0};   ///< a message arrives at the first cycle this long after sending
  bool operator==(const RadioSpec&) const = default;
};

template <class Archive>
void visit(Archive& a, RadioSpec& r) {
  a(r.range_m, "range_m",
    {.unit = "m", .range = {0, 1e6}, .help = "farther apart than this, nothing arrives"});
  a(r.loss, "loss", {.range = {0, 1}, .help = "probability a message is lost, per recipient"});
  a(r.latency_s, "latency_s",
    {.unit = "s", .range = {0, 3600}, .help = "from sending to the first cycle it is known"});
}

struct PatrolSpec {
  int robots{0};  ///< the first N entries of `robots:` take part; 0: all of them
  Sharing sharing{Sharing::none};
  double mcav_period_s{1.0};  ///< sharing mcav: a summary this often
  RadioSpec radio{};
  Route route{Route::wander};
  double replan_s{10.0};  ///< route coverage: a new goal at most this often (or on arrival)
  bool operator==(const PatrolSpec&) const = default;
};

template <class Archive>
void visit(Archive& a, PatrolSpec& p) {
  a(p.robots, "robots",
    {.range = {0, 64}, .help = "how many of the `robots:` list take part (the first N; 0: all)"});
  a.choice(p.sharing, "sharing", kSharings,
           {.replay = schema::Replay::stream,
            .help = "none, presentations (each one sent), or mcav (tables every mcav_period_s)"});
  a(p.mcav_period_s, "mcav_period_s",
    {.unit = "s",
     .range = {0.05, 3600},
     .replay = schema::Replay::stream,
     .help = "sharing mcav: how often a table is sent"});
  a(p.radio, "radio",
    {.replay = schema::Replay::stream, .flow = true, .help = "the radio between the robots"});
  a.choice(p.route, "route", kRoutes,
           {.help = "wander (the configured behaviour) or coverage (goals where least is known)"});
  a(p.replan_s, "replan_s",
    {.unit = "s",
     .range = {0.5, 3600},
     .help = "route coverage: a new goal at most this often, or on arrival"});
}

}  // namespace dcabot::config
