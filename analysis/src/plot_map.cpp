#include <cstdio>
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
  const std::string trajectory = gnuplot_file_name(input.trajectory_csv.generic_string());
  std::string gp = "# gnuplot " + name + ".gp (data: " + name + "_sectors.dat, " + name +
                   "_obstacles.dat, " + input.trajectory_csv.generic_string() + ")\n";
  gp +=
      "set datafile separator ','\nset terminal pngcairo size 900,900 font 'Sans,10'\nset output "
      "'" +
      name + ".png'\n";
  gp += "set title " +
        gnuplot_label("M" + std::to_string(input.median) + ", " +
                      input.trajectory_csv.parent_path().filename().string() +
                      ": final class per segment (MCAV of the robot's antigen > " +
                      format_double(input.mcav_threshold) + ") against the theoretical class") +
        "\n";
  gp += plotdata::arena_commands(*input.scenario, input.antigen);
  gp += "set key outside right top\nset style fill solid 1.0 border lc rgb '#999999'\n";
  gp += "plot '" + name +
        "_sectors.dat' using 1:2:3 with filledcurves closed fc rgb variable notitle, \\\n";
  gp += "     '" + name +
        "_obstacles.dat' using 1:2:3 with filledcurves closed fc rgb variable notitle, \\\n";
  gp += "     " + trajectory + " skip 1 using 2:3 with lines lc rgb '#000000' lw 1 title " +
        gnuplot_label("true path") + ", \\\n";
  gp += "     " + trajectory + " skip 1 using 5:6 with lines lc rgb '#7b3294' lw 1 dt 2 title " +
        gnuplot_label("dead-reckoned path") + ", \\\n";
  gp += "     " + key_entry(kTp, "TP") + ", " + key_entry(kFp, "FP") + ", \\\n     " +
        key_entry(kTn, "TN") + ", " + key_entry(kFn, "FN") + ", " +
        key_entry(kUnseen, "not presented") + "\n";
  draw_figure(sweep_dir, name, gp, gnuplot);
}

}  // namespace dcabot::analysis
