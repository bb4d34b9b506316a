#pragma once
// Shared pieces of the top-down figures: sector and obstacle polygons as
// gnuplot data blocks, and the arena's axes.
#include <string>

#include "dcabot/config/spec.hpp"

namespace dcabot::analysis::plotdata {

/// One closed pie sector (centre, arc, centre) as a data block; `extra` is
/// appended to every row (e.g. ",0.5"), a blank line ends the block.
std::string sector_block(double cx_m, double cy_m, double radius_m, double from_deg, double to_deg,
                         const std::string& extra);

/// Centre of square (sx, sy) of an antigen grid.
double square_centre_m(int index, const config::AntigenSpec& antigen);

/// Walls, boxes and cylinders as closed polygons, `x,y,rgb` rows (rgb as
/// 0xRRGGBB integer), blank-line separated.
std::string obstacles_dat(const config::ScenarioSpec& scenario);

/// gnuplot commands: equal axes over the arena with a margin, tics on the
/// grid, and a label beside every named cylinder and box.
std::string arena_commands(const config::ScenarioSpec& scenario,
                           const config::AntigenSpec& antigen);

}  // namespace dcabot::analysis::plotdata
