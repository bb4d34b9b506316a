// dcabot run: one run of the experiment (one median, one run index).
#include <fmt/format.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <filesystem>

#include "command.hpp"
#include "dcabot/analysis/truth.hpp"
#include "dcabot/experiment/run.hpp"
#include "options.hpp"

namespace dcabot::cli {
namespace {

struct RunOptions {
  ExperimentOptions experiment;
  int median{30};
  int run{0};
  std::string out;
  bool record_sensors{false};
};

void run_command(const RunOptions& o) {
  const config::Config config = load(o.experiment);
  const experiment::RunKey key{o.median, o.run};
  const std::filesystem::path dir =
      o.out.empty() ? std::filesystem::path(config.experiment.output) / experiment::run_folder(key)
                    : std::filesystem::path(o.out);
  const bool tty = isatty(STDERR_FILENO);
  const auto truth =
      analysis::compute_truth(config.scenario, config.robot.antigen, config.analysis);
  const auto start = std::chrono::steady_clock::now();
  experiment::RunHooks hooks;
  hooks.record_sensors = o.record_sensors;
  const double duration_s = config.experiment.duration_s;
  if (tty) {
    hooks.on_second = [&](double t_s) {
      const double wall_s =
          std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      std::fprintf(stderr, "\r%s: %.0f / %.0f s simulated  (%.0fx real time) ",
                   experiment::run_folder(key).c_str(), t_s, duration_s, t_s / wall_s);
    };
  }
  const auto s = experiment::run_one(config, key, dir, truth, hooks);
  if (tty) std::fprintf(stderr, "\n");
  auto rate = [](double r) { return r < 0 ? std::string("undefined") : fmt::format("{:.3f}", r); };
  fmt::print(
      "{}: {} cycles, {} presentations of {} antigen types, {} collisions; final FP rate {}, "
      "FN rate {}\n",
      dir.string(), s.cycles, s.presentations, s.antigen_types, s.collisions, rate(s.final_fp_rate),
      rate(s.final_fn_rate));
}

const Registrar reg{
    20, [](CLI::App& app) {
      auto opts = std::make_shared<RunOptions>();
      auto* sub = app.add_subcommand(
          "run",
          "One run of the experiment: the robot wanders, the DCA classifies, files are written "
          "to OUT (default <experiment.output>/M030/run0): config.yaml, signals.csv, "
          "trajectory.csv, presentations.csv, mcav.csv, fpfn.csv, fpfn_truepose.csv, run.done");
      add_experiment_options(sub, opts->experiment);
      sub->add_option("--median", opts->median, "migration threshold median (default 30)")
          ->check(CLI::Range(1, 99999));
      sub->add_option("--run", opts->run,
                      "run index; with the median it fixes the run's seeds (default 0)")
          ->check(CLI::NonNegativeNumber);
      sub->add_option("--out", opts->out, "run folder");
      sub->add_flag(
          "--record-sensors", opts->record_sensors,
          "also keep the raw sensors (sensors.bin, camera.avi) so `dcabot replay` can re-run "
          "vision and signals");
      sub->callback([opts] { run_command(*opts); });
    }};

}  // namespace
}  // namespace dcabot::cli
