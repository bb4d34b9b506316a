#include <algorithm>

#include "dcabot/analysis/plot.hpp"
#include "dcabot/common/files.hpp"
#include "dcabot/config/timeline.hpp"
#include "dcabot/robot_io/antigen.hpp"
#include "plot_data.hpp"

namespace dcabot::analysis {
namespace {

/// Two data sets: every sector with its MCAV, then the anomalous ones (to be
/// outlined), separated by the blank line that makes a second gnuplot index.
std::string sectors_dat(const config::AntigenSpec& antigen, const TheoreticalModel& theory) {
  const double segment_deg = 360.0 / robot::segment_count(antigen);
  const double radius_m = 0.46 * antigen.square_mm / 1000.0;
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
  return all + "\n" + anomalous;
}

/// The colour scale, fill style and plot line of one map: sectors from
/// index `first` (all) and first + 1 (anomalous) of `sectors`, obstacles
/// from `obstacles` (its index `obstacle_index`; -1: the whole file).
std::string map_plot(const std::string& sectors, int first, const std::string& obstacles,
                     int obstacle_index) {
  const std::string obst =
      "'" + obstacles + "'" +
      (obstacle_index < 0 ? std::string() : " index " + std::to_string(obstacle_index));
  std::string gp = "set palette defined (0 '#f4f4f4', 0.6 '#f0a040', 1 '#c00000')\n";
  gp += "set cbrange [0:1]\n";
  gp += "set cblabel " + gnuplot_label("theoretical MCAV") +
        "\nset style fill solid 1.0 border lc rgb '#999999'\n";
  gp += "plot '" + sectors + "' index " + std::to_string(first) +
        " using 1:2:3 with filledcurves closed fc palette notitle, \\\n";
  gp += "     " + obst + " using 1:2:3 with filledcurves closed fc rgb variable notitle, \\\n";
  gp += "     " + obst + " using 1:2 with lines lc rgb '#333333' lw 1 notitle, \\\n";
  gp += "     '" + sectors + "' index " + std::to_string(first + 1) +
        " using 1:2 with lines lc rgb '#000000' lw 1.5 notitle\n";
  return gp;
}

/// Appends `data` to `out` as gnuplot's next index (two blank lines between).
void append_dataset(std::string& out, const std::string& data) {
  if (!out.empty()) {
    while (!out.empty() && out.back() == '\n') out.pop_back();
    out += "\n\n\n";
  }
  out += data;
}

/// At most `most` epochs, evenly spread by index, the first and last included.
std::vector<std::size_t> shown_epochs(std::size_t count, std::size_t most) {
  std::vector<std::size_t> out;
  if (count <= most) {
    for (std::size_t i = 0; i < count; ++i) out.push_back(i);
    return out;
  }
  for (std::size_t k = 0; k < most; ++k) out.push_back(k * (count - 1) / (most - 1));
  return out;
}

}  // namespace

void plot_truth(const std::filesystem::path& dir, const config::ScenarioSpec& scenario,
                const config::AntigenSpec& antigen, const TheoreticalModel& theory,
                const Gnuplot& gnuplot) {
  write_file_atomic(dir / "truth_sectors.dat", sectors_dat(antigen, theory));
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
  gp += map_plot("truth_sectors.dat", 0, "truth_obstacles.dat", -1);
  draw_figure(dir, "truth", gp, gnuplot);
}

void plot_truth_epochs(const std::filesystem::path& dir, const config::ScenarioSpec& scenario,
                       const config::AntigenSpec& antigen, const TruthEpochs& epochs,
                       double duration_s, const Gnuplot& gnuplot) {
  const std::vector<std::size_t> shown = shown_epochs(epochs.models.size(), kTruthEpochPanels);
  std::string sectors, obstacles;
  std::string panels;
  for (std::size_t k = 0; k < shown.size(); ++k) {
    const std::size_t e = shown[k];
    const double at_s = config::epoch_sample_s(epochs.start_s, e, duration_s);
    const config::ScenarioSpec then = config::scenario_at(scenario, at_s);
    append_dataset(sectors, sectors_dat(antigen, epochs.models[e]));  // indices 2k, 2k + 1
    append_dataset(obstacles, plotdata::obstacles_dat(then));         // index k
    const double end_s = e + 1 < epochs.start_s.size() ? epochs.start_s[e + 1] : duration_s;
    panels +=
        "unset label\nset title " +
        gnuplot_label("epoch " + std::to_string(e) + ": " + format_fixed(epochs.start_s[e], 1) +
                      "-" + format_fixed(end_s, 1) + " s (as at " + format_fixed(at_s, 1) + " s)") +
        "\n";
    panels += plotdata::arena_commands(then, antigen);
    panels += map_plot("truth_epochs_sectors.dat", static_cast<int>(2 * k),
                       "truth_epochs_obstacles.dat", static_cast<int>(k));
  }
  write_file_atomic(dir / "truth_epochs_sectors.dat", sectors);
  write_file_atomic(dir / "truth_epochs_obstacles.dat", obstacles);
  const std::size_t cols = std::min<std::size_t>(3, std::max<std::size_t>(1, shown.size()));
  const std::size_t rows = (shown.size() + cols - 1) / cols;
  std::string gp =
      "# Theoretical model per truth epoch: gnuplot truth_epochs.gp (data: "
      "truth_epochs_sectors.dat, truth_epochs_obstacles.dat)\n";
  gp += "set datafile separator ','\nset terminal pngcairo size " + std::to_string(560 * cols) +
        "," + std::to_string(560 * rows + 40) + " font 'Sans,9'\nset output 'truth_epochs.png'\n";
  gp += "set multiplot layout " + std::to_string(rows) + "," + std::to_string(cols) + " title " +
        gnuplot_label("Theoretical MCAV through time (" +
                      (scenario.name.empty() ? std::string("scenario") : scenario.name) + ", " +
                      std::to_string(shown.size()) + " of " + std::to_string(epochs.models.size()) +
                      " epochs); outlined: class anomalous") +
        "\n";
  gp += panels + "unset multiplot\n";
  draw_figure(dir, "truth_epochs", gp, gnuplot);
}

}  // namespace dcabot::analysis
