#include "dcabot/robot/cycle_record.hpp"

#include <algorithm>

#include "dcabot/common/units.hpp"
#include "dcabot/robot/schedule.hpp"
#include "dcabot/robot_io/antigen.hpp"

namespace dcabot::robot {

double pamp_from_area(double area_px, double pamp_scale) {
  return std::clamp(area_px * pamp_scale, 0.0, 100.0);
}

double pamp_from_error(double error, double error_scale) {
  return std::clamp(error * error_scale, 0.0, 100.0);
}

CycleRecord cycle_record(const config::RobotSpec& robot, const Sensed& s) {
  CycleRecord r;
  r.cycle = s.cycle;
  r.t_s = s.t_s;
  r.area_px = s.area_px;
  const bool model = robot.pamp.source == config::PampSource::normal_model;
  const bool recorded = model && s.recorded_pamp.has_value();
  r.pamp = recorded ? *s.recorded_pamp
           : model  ? pamp_from_error(s.normal_error, robot.pamp.error_scale)
                    : pamp_from_area(s.area_px, robot.vision.pamp_scale);
  r.danger = s.danger;
  r.safe = s.safe;
  r.v_mps = s.v_mps;
  r.omega_radps = s.omega_radps;
  r.x_m = s.dead_reckoned.x_m;
  r.y_m = s.dead_reckoned.y_m;
  r.heading_deg = s.dead_reckoned.heading_deg;
  r.est_x_m = s.believed.x_m;
  r.est_y_m = s.believed.y_m;
  r.est_heading_deg = s.believed.heading_deg;
  r.antigen = antigen_id(robot.antigen, r.est_x_m, r.est_y_m, r.est_heading_deg);
  if (!robot.signals.schedule.empty()) {  // sensitivity by place and time, at the believed pose
    const SignalScales k = schedule_scales(robot.signals.schedule, r.est_x_m, r.est_y_m, r.t_s);
    r.safe = std::clamp(r.safe * k.safe, 0.0, 100.0);
    r.danger = std::clamp(r.danger * k.danger, 0.0, 100.0);
    if (!recorded) r.pamp = std::clamp(r.pamp * k.pamp, 0.0, 100.0);
  }
  const config::ControllerSpec& c = robot.controller;
  r.copies = antigen_copies(r.v_mps, rad_to_deg(r.omega_radps), c.v_max_mps, c.omega_max_dps);
  return r;
}

}  // namespace dcabot::robot
