// plot_sweep: every figure of a sweep folder, from its CSVs and run folders.
#include <filesystem>

#include "dcabot/analysis/aggregate.hpp"
#include "dcabot/analysis/plot.hpp"
#include "dcabot/common/error.hpp"
#include "dcabot/common/files.hpp"
#include "dcabot/config/load.hpp"

namespace dcabot::analysis {
namespace {
namespace fs = std::filesystem;

bool aggregates_present(const fs::path& dir) {
  const std::string other = fleet_sweep(dir) ? "_fleet" : "_truepose";
  for (const std::string& file : {std::string("fpfn_by_median.csv"), std::string("summary.csv"),
                                  "fpfn_by_median" + other + ".csv", "summary" + other + ".csv"}) {
    if (!fs::is_regular_file(dir / file)) return false;
  }
  return true;
}

// The sweep's resolved config.yaml, or else the first run's (same scenario and analysis).
config::Config sweep_config(const fs::path& dir, const std::vector<RunFolder>& runs) {
  if (fs::is_regular_file(dir / "config.yaml")) return config::load_config(dir / "config.yaml");
  for (const auto& run : runs) {
    if (fs::is_regular_file(run.dir / "config.yaml"))
      return config::load_config(run.dir / "config.yaml");
  }
  throw InputError(dir.string() + ": no config.yaml in the sweep folder or its run folders");
}

/// A fleet run's robot folders robot0, robot1, ... in order (none for one robot).
std::vector<fs::path> fleet_robot_folders(const fs::path& run_dir) {
  std::vector<fs::path> out;
  for (int i = 0; fs::is_regular_file(run_dir / ("robot" + std::to_string(i)) / "trajectory.csv");
       ++i)
    out.push_back(run_dir / ("robot" + std::to_string(i)));
  return out;
}

}  // namespace

void plot_sweep_maps(const fs::path& sweep_dir, const std::vector<RunFolder>& runs,
                     const Gnuplot& gnuplot) {
  if (runs.empty()) throw InputError(sweep_dir.string() + ": no run folders (M###/runN/)");
  if (!gnuplot_available(gnuplot)) {
    throw std::runtime_error("gnuplot not found ('" + gnuplot.program +
                             "'): install gnuplot-nox (scripts/install-deps.sh)");
  }
  if (!aggregates_present(sweep_dir)) write_aggregates(sweep_dir);
  const config::Config config = sweep_config(sweep_dir, runs);
  TheoreticalModel theory;
  if (fs::is_regular_file(sweep_dir / "truth.csv")) {
    theory = read_theory_csv(sweep_dir / "truth.csv");
  } else {
    theory = compute_theory(config.scenario, config.robot.antigen, config.analysis);
    write_file_atomic(sweep_dir / "truth.csv", theory_csv(theory));
  }
  plot_truth(sweep_dir, config.scenario, config.robot.antigen, theory, gnuplot);
  int last_median = -1;
  for (const auto& run : runs) {  // the lowest-numbered complete run of each median
    const std::vector<fs::path> robots = fleet_robot_folders(run.dir);
    if (run.median == last_median ||
        (robots.empty() && (!fs::is_regular_file(run.dir / "trajectory.csv") ||
                            !fs::is_regular_file(run.dir / "presentations.csv")))) {
      continue;
    }
    last_median = run.median;
    MapInput input;
    input.median = run.median;
    input.scenario = &config.scenario;
    input.antigen = config.robot.antigen;
    input.theory = &theory;
    input.mcav_threshold = config.analysis.mcav_threshold;
    input.trajectory_csv = fs::relative(run.dir / "trajectory.csv", sweep_dir);
    if (robots.empty()) {
      input.presentations = read_presentations(run.dir / "presentations.csv");
    } else {  // the fleet's view: every robot's presentations, each robot's path
      for (const fs::path& robot : robots) {
        input.fleet_trajectories.push_back(fs::relative(robot / "trajectory.csv", sweep_dir));
        for (const PresentationRecord& p : read_presentations(robot / "presentations.csv"))
          input.presentations.push_back(p);
      }
    }
    plot_map(sweep_dir, input, gnuplot);
  }
}

}  // namespace dcabot::analysis
