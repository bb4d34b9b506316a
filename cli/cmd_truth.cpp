// dcabot truth: the theoretical model of a scenario (truth.csv, truth.png).
#include <fmt/format.h>

#include <iostream>
#include <memory>

#include "command.hpp"
#include "dcabot/analysis/epochs.hpp"
#include "dcabot/analysis/plot.hpp"
#include "dcabot/analysis/theory.hpp"
#include "dcabot/common/error.hpp"
#include "dcabot/common/files.hpp"
#include "dcabot/config/load.hpp"
#include "options.hpp"

namespace dcabot::cli {
namespace {

struct TruthCli {
  std::string scenario;
  std::string config;
  std::string out;
};

/// A changing scenario: its truth per epoch over experiment.duration_s.
void write_epochs(const std::filesystem::path& dir, const config::Config& cfg) {
  const double duration_s = cfg.experiment.duration_s;
  const analysis::TruthEpochs epochs =
      analysis::compute_truth_epochs(cfg.scenario, cfg.robot.antigen, cfg.analysis, duration_s);
  write_file_atomic(dir / "truth_epochs.csv", analysis::truth_epochs_csv(epochs, duration_s));
  analysis::plot_truth_epochs(dir, cfg.scenario, cfg.robot.antigen, epochs, duration_s);
  std::cout << fmt::format("truth: {} epochs over {} s; {}, {}\n", epochs.models.size(),
                           format_fixed(duration_s, 0), (dir / "truth_epochs.csv").string(),
                           (dir / "truth_epochs.png").string());
}

void truth_command(const TruthCli& o) {
  if (o.scenario.empty() && o.config.empty()) {
    throw InputError("dcabot truth: give --scenario FILE (and/or the experiment file EXP.yaml)");
  }
  config::Config cfg;  // defaults: 300 mm x 30 deg antigen, +-22 deg, 1200 mm, 0.6
  if (!o.config.empty()) cfg = config::load_config(o.config);
  if (!o.scenario.empty())
    cfg.scenario = config::load_scenario(o.scenario, cfg.robot.body.radius_m);
  analysis::TheoreticalModel theory;
  try {
    theory = analysis::compute_theory(cfg.scenario, cfg.robot.antigen, cfg.analysis);
  } catch (const InputError& e) {  // the model's bound: name the file it came from
    throw InputError((o.scenario.empty() ? o.config : o.scenario) + ": " + e.what());
  }
  const std::filesystem::path dir(o.out);
  write_file_atomic(dir / "truth.csv", analysis::theory_csv(theory));
  std::size_t anomalous = 0;
  for (const auto& e : theory.entries) anomalous += static_cast<std::size_t>(e.anomalous);
  std::cout << fmt::format("truth: {} antigen types, {} anomalous (MCAV > {}); {}\n",
                           theory.entries.size(), anomalous, cfg.analysis.mcav_threshold,
                           (dir / "truth.csv").string());
  analysis::plot_truth(dir, cfg.scenario, cfg.robot.antigen, theory);
  std::cout << fmt::format("truth: {} (script {})\n", (dir / "truth.png").string(),
                           (dir / "truth.gp").string());
  if (!cfg.scenario.events.empty()) write_epochs(dir, cfg);
}

const Registrar truth_reg{
    40, [](CLI::App& app) {
      auto o = std::make_shared<TruthCli>();
      auto* sub =
          app.add_subcommand("truth", "a scenario's theoretical model: truth.csv, truth.png");
      sub->footer(
          "The theoretical model: for every antigen type (grid square x heading segment)\n"
          "of the scenario, the fraction of poses from which an anomalous object is the\n"
          "nearest thing in the field ahead within range (2D, sensor at the robot\n"
          "centre). Writes DIR/truth.csv and DIR/truth.png (gnuplot; the .gp script is\n"
          "kept beside it). A scenario with events gets its truth per epoch over the\n"
          "experiment's duration too: DIR/truth_epochs.csv and DIR/truth_epochs.png (at\n"
          "most six epochs, evenly spread).");
      sub->add_option("--scenario", o->scenario, "scenario file (YAML)");
      add_experiment_file(
          sub, o->config,
          "experiment file: its antigen grid and analysis settings (and its scenario "
          "unless --scenario is given)");
      sub->add_option("--out", o->out, "output folder")->required()->check(kOutFolder);
      sub->callback([o] { truth_command(*o); });
    }};

}  // namespace
}  // namespace dcabot::cli
