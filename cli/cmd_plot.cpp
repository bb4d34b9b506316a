// dcabot plot: redraw every figure of a sweep folder from its CSVs.
#include <iostream>
#include <memory>

#include "command.hpp"
#include "dcabot/analysis/plot.hpp"

namespace dcabot::cli {
namespace {

const Registrar plot_reg{
    32, [](CLI::App& app) {
      auto dir = std::make_shared<std::string>();
      auto* sub = app.add_subcommand(
          "plot",
          "Redraw a sweep folder's figures with gnuplot: figure4.png, figure4_truepose.png, "
          "map_MXXX.png per median and truth.png, each beside its .gp script. Recomputes "
          "fpfn_by_median*.csv and summary*.csv from the run folders if they are missing.");
      sub->add_option("dir", *dir, "sweep folder (holding M###/runN/)")->required();
      sub->callback([dir] {
        analysis::plot_sweep(*dir);
        std::cout << "plot: figures written in " << *dir << "\n";
      });
    }};

}  // namespace
}  // namespace dcabot::cli
