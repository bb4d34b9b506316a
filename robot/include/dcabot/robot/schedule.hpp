#pragma once
// robot.signals.schedule applied (config/schedule_spec.hpp): the factors on
// the safe, danger and PAMP signals at a believed position and a time.
#include <vector>

#include "dcabot/config/schedule_spec.hpp"

namespace dcabot::robot {

struct SignalScales {
  double safe{1}, danger{1}, pamp{1};
};

/// True when (x_m, y_m) is inside the polygon or on its edge.
bool in_zone(const std::vector<config::ZonePoint>& zone, double x_m, double y_m);
/// True when t_s (mod period_s when it is > 0) is in [from_s, to_s).
bool in_window(const config::ScheduleRule& rule, double t_s);
/// The product of the scales of every rule that holds at (x_m, y_m, t_s).
SignalScales schedule_scales(const std::vector<config::ScheduleRule>& schedule, double x_m,
                             double y_m, double t_s);

}  // namespace dcabot::robot
