#pragma once
// robot.signals.schedule: sensitivity by place and time. Each rule scales
// the safe and danger signals (and PAMP) while the robot believes it is in
// its zone (a polygon in the pen frame; none: everywhere) and the time is in
// its window [from_s, to_s) (with period_s > 0, of t mod period_s: a day).
// The scales of every rule that holds multiply.
#include <vector>

#include "dcabot/common/schema.hpp"

namespace dcabot::config {

struct ZonePoint {
  double x_m{0};
  double y_m{0};
};

struct ScheduleRule {
  std::vector<ZonePoint> zone;  ///< a polygon, 3 or more points; empty: the whole pen
  double from_s{0};
  double to_s{86400};
  double period_s{0};  ///< 0: run time itself; else the window repeats
  double safe{1};
  double danger{1};
  double pamp{1};
};

template <class Archive>
void visit(Archive& a, ZonePoint& p) {
  a(p.x_m, "x_m", {.unit = "m", .range = {-100, 100}, .required = true, .help = "pen frame"});
  a(p.y_m, "y_m", {.unit = "m", .range = {-100, 100}, .required = true, .help = "pen frame"});
}

template <class Archive>
void visit(Archive& a, ScheduleRule& r) {
  a(r.zone, "zone",
    {.size = {0, 100},
     .flow = true,
     .tuple = true,
     .help = "a polygon of [x_m, y_m] (its edges inside); empty: everywhere"});
  a(r.from_s, "from_s", {.unit = "s", .range = {0, 86400}, .help = "the window's start"});
  a(r.to_s, "to_s", {.unit = "s", .range = {0, 86400}, .help = "the window's end (excluded)"});
  a(r.period_s, "period_s",
    {.unit = "s", .range = {0, 86400}, .help = "0: run time; else the window of t mod period_s"});
  a(r.safe, "safe", {.range = {0, 100}, .help = "scales the safe signal"});
  a(r.danger, "danger", {.range = {0, 100}, .help = "scales the danger signal"});
  a(r.pamp, "pamp", {.range = {0, 100}, .help = "scales PAMP"});
  a.check(r.zone.empty() || r.zone.size() >= 3, "zone", "a zone needs 3 or more points");
  a.check(r.from_s < r.to_s, "to_s", "the window must end after it starts");
}

}  // namespace dcabot::config
