// dcabot run: one run of the experiment (one median, one run index).
#include <fmt/format.h>
#include <unistd.h>

#include <chrono>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <optional>

#include "command.hpp"
#include "dcabot/analysis/fpfn.hpp"
#include "dcabot/run/model.hpp"
#include "dcabot/run/run.hpp"
#include "options.hpp"

namespace dcabot::cli {
namespace {

// A signal handler can reach nothing else: the run polls this once a cycle.
volatile std::sig_atomic_t g_run_stop = 0;
extern "C" void on_run_signal(int /*signal*/) { g_run_stop = 1; }

/// While a simulated run's loop goes, SIGINT and SIGTERM stop it at the next
/// cycle and its recording is kept; once the loop has ended the previous
/// handlers are back, so a signal during the analysis ends dcabot as usual.
/// (A p3dx device installs its own, which stop the robot first.)
class RunSignals {
 public:
  RunSignals() {
    struct sigaction action {};
    action.sa_handler = on_run_signal;
    sigemptyset(&action.sa_mask);
    sigaction(SIGINT, &action, &previous_int_);
    sigaction(SIGTERM, &action, &previous_term_);
  }
  void restore() {
    if (restored_) return;
    restored_ = true;
    sigaction(SIGINT, &previous_int_, nullptr);
    sigaction(SIGTERM, &previous_term_, nullptr);
  }
  ~RunSignals() { restore(); }
  RunSignals(const RunSignals&) = delete;
  RunSignals& operator=(const RunSignals&) = delete;

 private:
  struct sigaction previous_int_ {};
  struct sigaction previous_term_ {};
  bool restored_{false};
};

struct RunCli {
  ExperimentOptions experiment;
  int median{30};
  int run{0};
  std::string out;
  bool record_sensors{false};
};

void run_command(const RunCli& o) {
  checked(o.median, "--median", "experiment.medians");
  const double runs = config::find_config_key("experiment.runs_per_median")->field.range.max;
  checked(o.run, "--run", {0, runs - 1}, "a run index");
  const experiment::RunModel model(load(o.experiment));  // before the run folder exists
  const config::Config& config = model.config();
  const experiment::RunKey key{o.median, o.run};
  const std::filesystem::path dir =
      o.out.empty() ? std::filesystem::path(config.experiment.output) / experiment::run_folder(key)
                    : std::filesystem::path(o.out);
  const bool tty = isatty(STDERR_FILENO);
  const auto start = std::chrono::steady_clock::now();
  experiment::RunOptions options;
  options.record_sensors = o.record_sensors;
  experiment::RunHooks hooks;
  std::optional<RunSignals> signals;
  if (config.device == config::DeviceKind::sim) {
    signals.emplace();
    hooks.stop_requested = [] { return g_run_stop != 0; };
    hooks.on_loop_end = [&signals] { signals->restore(); };
  }
  const double duration_s = config.experiment.duration_s;
  if (tty) {
    hooks.on_second = [&](double t_s) {
      const double wall_s =
          std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      std::fprintf(stderr, "\r%s: %.0f / %.0f s simulated  (%.0fx real time) ",
                   experiment::run_folder(key).c_str(), t_s, duration_s, t_s / wall_s);
    };
  }
  experiment::RunSummary s;
  try {
    s = experiment::run_one(model, key, dir, options, hooks);
  } catch (const std::exception&) {
    if (tty) std::fprintf(stderr, "\n");
    if (std::filesystem::exists(dir / experiment::kErrorFile))
      std::fprintf(stderr, "dcabot: the run is incomplete; see %s\n",
                   (dir / experiment::kErrorFile).c_str());
    throw;
  }
  if (tty) std::fprintf(stderr, "\n");
  fmt::print(
      "{}: {} cycles, {} presentations of {} antigen types, {} collisions; final FP rate {}, "
      "FN rate {}\n",
      dir.string(), s.cycles, s.presentations, s.antigen_types, s.collisions,
      analysis::rate_text(s.final_fp_rate, 3), analysis::rate_text(s.final_fn_rate, 3));
}

const Registrar reg{
    20, [](CLI::App& app) {
      auto opts = std::make_shared<RunCli>();
      auto* sub = app.add_subcommand(
          "run",
          "One run of the experiment: the robot wanders, the DCA classifies, files are written "
          "to OUT (default <experiment.output>/M030/run0) as the run goes: config.yaml, "
          "signals.csv, trajectory.csv, presentations.csv, mcav.csv, stream.bin, then "
          "fpfn.csv, fpfn_truepose.csv and run.done. SIGINT or SIGTERM stops the run and keeps "
          "what it recorded (error.txt, no run.done; see `dcabot replay --partial`)");
      add_experiment_options(sub, opts->experiment);
      sub->add_option("--median", opts->median, "migration threshold median (default 30)");
      sub->add_option("--run", opts->run,
                      "run index; with the median it fixes the run's seeds (default 0)");
      sub->add_option("--out", opts->out, "run folder")->check(kNonEmpty);
      sub->add_flag(
          "--record-sensors", opts->record_sensors,
          "also keep the raw sensors (sensors.bin, camera.avi) so `dcabot replay` can re-run "
          "vision and signals");
      sub->callback([opts] { run_command(*opts); });
    }};

}  // namespace
}  // namespace dcabot::cli
