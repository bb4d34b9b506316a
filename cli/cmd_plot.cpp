// dcabot plot: redraw every figure of a sweep folder from its CSVs.
#include <iostream>
#include <memory>

#include "command.hpp"
#include "dcabot/experiment/sweep.hpp"

namespace dcabot::cli {
namespace {

const Registrar plot_reg{
    32, [](CLI::App& app) {
      auto dir = std::make_shared<std::string>();
      auto force = std::make_shared<bool>(false);
      auto* sub = app.add_subcommand("plot", "redraw a sweep folder's figures (gnuplot)");
      sub->footer(
          "Redraw a sweep folder's figures with gnuplot: figure4.png,\n"
          "figure4_truepose.png (with 95% bands), effect_<factor>.png, map_MXXX.png per\n"
          "median and truth.png, each beside its .gp script, from the complete run\n"
          "folders; rewrites the CSVs and report.md.");
      sub->add_option("dir", *dir, "sweep folder (holding M###/runN/)")->required();
      sub->add_flag("--force", *force,
                    "replace top-level files dcabot did not write (not in sweep.files)");
      sub->callback([dir, force] {
        experiment::merge(*dir, true, std::cerr, nullptr, *force);
        std::cout << "plot: figures written in " << *dir << "\n";
      });
    }};

}  // namespace
}  // namespace dcabot::cli
