#include "dcabot/analysis/plot.hpp"
#include "dcabot/common/files.hpp"
#include "dcabot/robot_io/antigen.hpp"
#include "plot_data.hpp"

namespace dcabot::analysis {

void plot_truth(const std::filesystem::path& dir, const config::ScenarioSpec& scenario,
                const config::AntigenSpec& antigen, const TheoreticalModel& theory,
                const Gnuplot& gnuplot) {
  const double segment_deg = 360.0 / robot::segment_count(antigen);
  const double radius_m = 0.46 * antigen.square_mm / 1000.0;
  // index 0: every sector with its MCAV; index 1: the anomalous ones, outlined.
  std::string all = "# x_m,y_m,mcav: one closed sector per antigen type\n";
  std::string anomalous = "# x_m,y_m: sectors of theoretical class 1\n";
  for (const auto& e : theory.entries) {
    const double cx = plotdata::square_centre_m(e.square_x, antigen);
    const double cy = plotdata::square_centre_m(e.square_y, antigen);
    const double a0 = e.segment * segment_deg;
    all += plotdata::sector_block(cx, cy, radius_m, a0, a0 + segment_deg,
                                  ',' + format_fixed(e.mcav, 6));
    if (e.anomalous == 1)
      anomalous += plotdata::sector_block(cx, cy, radius_m, a0, a0 + segment_deg, "");
  }
  if (anomalous.find('\n') == anomalous.size() - 1)
    anomalous += "NaN,NaN\n";  // keep index 1 present
  write_file_atomic(dir / "truth_sectors.dat", all + "\n" + anomalous);
  write_file_atomic(dir / "truth_obstacles.dat", plotdata::obstacles_dat(scenario));
  std::string gp =
      "# Theoretical model: gnuplot truth.gp (data: truth_sectors.dat, truth_obstacles.dat)\n";
  gp +=
      "set datafile separator ','\nset terminal pngcairo size 900,900 font 'Sans,10'\nset output "
      "'truth.png'\n";
  gp += "set title " +
        gnuplot_label("Theoretical MCAV per square and heading segment (" +
                      (scenario.name.empty() ? std::string("scenario") : scenario.name) +
                      "); outlined: class anomalous") +
        "\n";
  gp += plotdata::arena_commands(scenario, antigen);
  gp += "set palette defined (0 '#f4f4f4', 0.6 '#f0a040', 1 '#c00000')\nset cbrange [0:1]\n";
  gp += "set cblabel " + gnuplot_label("theoretical MCAV") +
        "\nset style fill solid 1.0 border lc rgb '#999999'\n";
  gp +=
      "plot 'truth_sectors.dat' index 0 using 1:2:3 with filledcurves closed fc palette notitle, "
      "\\\n"
      "     'truth_obstacles.dat' using 1:2:3 with filledcurves closed fc rgb variable notitle, "
      "\\\n"
      "     'truth_obstacles.dat' using 1:2 with lines lc rgb '#333333' lw 1 notitle, \\\n"
      "     'truth_sectors.dat' index 1 using 1:2 with lines lc rgb '#000000' lw 1.5 notitle\n";
  draw_figure(dir, "truth", gp, gnuplot);
}

}  // namespace dcabot::analysis
