#include <cstdio>
#include <iterator>
#include <stdexcept>

#include "dcabot/analysis/aggregate.hpp"
#include "dcabot/analysis/outcome_colours.hpp"
#include "dcabot/analysis/plot.hpp"
#include "dcabot/common/files.hpp"
#include "dcabot/dca/mcav.hpp"
#include "dcabot/robot_io/antigen.hpp"
#include "plot_data.hpp"

namespace dcabot::analysis {
namespace {

constexpr long kTp = kTpColour, kFp = kFpColour, kTn = kTnColour, kFn = kFnColour,
               kUnseen = kUnseenColour;

std::string key_entry(long colour, const char* title) {
  char hex[8];
  std::snprintf(hex, sizeof hex, "%06lx", colour);
  return std::string("keyentry with boxes fc rgb '#") + hex + "' title " + gnuplot_label(title);
}

/// The plot terms of the paths: the robot's true and dead-reckoned, or each
/// fleet robot's true path in its own colour (dead-reckoned dashed).
std::string path_commands(const MapInput& input) {
  std::string gp;
  if (input.fleet_trajectories.empty()) {
    const std::string trajectory = gnuplot_file_name(input.trajectory_csv.generic_string());
    gp += "     " + trajectory + " skip 1 using 2:3 with lines lc rgb '#000000' lw 1 title " +
          gnuplot_label("true path") + ", \\\n";
    gp += "     " + trajectory + " skip 1 using 5:6 with lines lc rgb '#7b3294' lw 1 dt 2 title " +
          gnuplot_label("dead-reckoned path") + ", \\\n";
    return gp;
  }
  // Colour-blind safe (Okabe and Ito), none of them the outcome colours' greens and reds.
  constexpr const char* kRobotColours[] = {"#000000", "#0072b2", "#e69f00", "#cc79a7",
                                           "#56b4e9", "#f0e442", "#009e73", "#d55e00"};
  for (std::size_t i = 0; i < input.fleet_trajectories.size(); ++i) {
    const std::string trajectory =
        gnuplot_file_name(input.fleet_trajectories[i].generic_string());
    const std::string colour = kRobotColours[i % std::size(kRobotColours)];
    const std::string robot = input.fleet_trajectories[i].parent_path().filename().string();
    gp += "     " + trajectory + " skip 1 using 2:3 with lines lc rgb '" + colour +
          "' lw 1.5 title " + gnuplot_label(robot + " true path") + ", \\\n";
    gp += "     " + trajectory + " skip 1 using 5:6 with lines lc rgb '" + colour +
          "' lw 0.5 dt 2 notitle, \\\n";
  }
  return gp;
}

}  // namespace

void plot_map(const std::filesystem::path& sweep_dir, const MapInput& input,
              const Gnuplot& gnuplot) {
  if (input.scenario == nullptr || input.theory == nullptr) {
    throw std::invalid_argument("plot_map needs a scenario and a theoretical model");
  }
  const std::string name = "map_" + median_folder(input.median);
  dca::McavTable table;
  for (const auto& p : input.presentations) table.add(p.antigen, p.context);
  const double segment_deg = 360.0 / robot::segment_count(input.antigen);
  const double radius_m = 0.46 * input.antigen.square_mm / 1000.0;
  std::string sectors = "# x_m,y_m,rgb: segment colour = final class vs theoretical class\n";
  for (const auto& e : input.theory->entries) {
    const double a0 = e.segment * segment_deg;
    sectors += plotdata::sector_block(
        plotdata::square_centre_m(e.square_x, input.antigen),
        plotdata::square_centre_m(e.square_y, input.antigen), radius_m, a0, a0 + segment_deg,
        ',' + std::to_string(outcome_colour(table, e, input.mcav_threshold)));
  }
  write_file_atomic(sweep_dir / (name + "_sectors.dat"), sectors);
  write_file_atomic(sweep_dir / (name + "_obstacles.dat"),
                    plotdata::obstacles_dat(*input.scenario));
  const std::filesystem::path shown =
      input.fleet_trajectories.empty() ? input.trajectory_csv : input.fleet_trajectories.front();
  std::string gp = "# gnuplot " + name + ".gp (data: " + name + "_sectors.dat, " + name +
                   "_obstacles.dat, " + shown.generic_string() + ")\n";
  gp +=
      "set datafile separator ','\nset terminal pngcairo size 900,900 font 'Sans,10'\nset output "
      "'" +
      name + ".png'\n";
  const std::string run = input.fleet_trajectories.empty()
                              ? input.trajectory_csv.parent_path().filename().string()
                              : shown.parent_path().parent_path().filename().string() + ", " +
                                    std::to_string(input.fleet_trajectories.size()) + " robots";
  gp += "set title " +
        gnuplot_label("M" + std::to_string(input.median) + ", " + run +
                      ": final class per segment (MCAV of the " +
                      (input.fleet_trajectories.empty() ? "robot's" : "fleet's") + " antigen > " +
                      format_double(input.mcav_threshold) + ") against the theoretical class") +
        "\n";
  gp += plotdata::arena_commands(*input.scenario, input.antigen);
  gp += "set key outside right top\nset style fill solid 1.0 border lc rgb '#999999'\n";
  gp += "plot '" + name +
        "_sectors.dat' using 1:2:3 with filledcurves closed fc rgb variable notitle, \\\n";
  gp += "     '" + name +
        "_obstacles.dat' using 1:2:3 with filledcurves closed fc rgb variable notitle, \\\n";
  gp += path_commands(input);
  gp += "     " + key_entry(kTp, "TP") + ", " + key_entry(kFp, "FP") + ", \\\n     " +
        key_entry(kTn, "TN") + ", " + key_entry(kFn, "FN") + ", " +
        key_entry(kUnseen, "not presented") + "\n";
  draw_figure(sweep_dir, name, gp, gnuplot);
}

}  // namespace dcabot::analysis
