// dcabot run: one run of the experiment (one median, one run index).
#include <fmt/format.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <optional>

#include "command.hpp"
#include "dcabot/analysis/fpfn.hpp"
#include "dcabot/common/stop.hpp"
#include "dcabot/config/load.hpp"
#include "dcabot/config/locations.hpp"
#include "dcabot/record/own_files.hpp"
#include "dcabot/run/model.hpp"
#include "dcabot/run/run.hpp"
#include "options.hpp"

namespace dcabot::cli {
namespace {

struct RunCli {
  ExperimentOptions experiment;
  int median{static_cast<int>(default_of<double, config::Config>("dca.migration.median"))};
  CLI::Option* median_option{nullptr};
  int run{0};
  std::string out;
  bool record_sensors{false};
  bool record_camera{false};
  bool force{false};
};

void run_command(const RunCli& o) {
  std::vector<KeyOption> keys;  // --median is --set dca.migration.median
  if (o.median_option->count() > 0)
    keys.push_back({"--median", config::kMedianKey,
                    format_double(checked(o.median, "--median", "experiment.medians"))});
  const double runs = config::find_config_key("experiment.runs_per_median")->field.range.max;
  checked(o.run, "--run", {0, runs - 1}, "a run index");
  config::Config loaded = load(o.experiment, keys);
  loaded.study.reset();  // a file's study is the sweep's: one run neither uses nor records it
  const experiment::RunModel model(std::move(loaded));  // before the run folder exists
  const config::Config& config = model.config();
  const double median = config.dca.migration_median;
  if (median != std::round(median) || median < 1 || median > 99999)
    throw config::located_error(config, config::kMedianKey,
                                format_double(median) +
                                    " is not a whole number in 1..99999: runs are keyed by "
                                    "integer medians (folders M###)");
  const experiment::RunKey key{static_cast<int>(median), o.run};
  const std::filesystem::path dir =
      o.out.empty() ? std::filesystem::path(config.experiment.output) / experiment::run_folder(key)
                    : std::filesystem::path(o.out);
  experiment::check_out_folder(dir, config::to_yaml(experiment::run_config(config, key.median)),
                               o.force, std::cerr, "run");
  std::filesystem::create_directories(dir);
  const experiment::FolderLock lock(dir, "run");
  const bool tty = isatty(STDERR_FILENO);
  const auto start = std::chrono::steady_clock::now();
  experiment::RunOptions options;
  options.record_sensors = o.record_sensors;
  options.record_camera = o.record_camera;
  experiment::RunHooks hooks;
  // While a simulated run's loop goes, SIGINT and SIGTERM stop it at the next
  // cycle and its recording is kept; once the loop has ended a signal ends
  // dcabot as usual. (A p3dx device holds a scope of its own, and stops the robot first.)
  std::optional<StopScope> stop;
  if (config.device == config::DeviceKind::sim) {
    stop.emplace();
    hooks.stop_requested = [] { return stop_signal() != 0; };
    hooks.on_loop_end = [&stop] { stop->close(); };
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
      auto* sub = app.add_subcommand("run", "one run of the experiment: one median, one run index");
      sub->footer(
          "One run of the experiment: the robot wanders, the DCA classifies, files are\n"
          "written to OUT (default <experiment.output>/M<median>/run<index>) as the run goes:\n"
          "config.yaml, signals.csv, trajectory.csv, presentations.csv, mcav.csv,\n"
          "stream.bin, then fpfn.csv, fpfn_truepose.csv and run.done. SIGINT or SIGTERM\n"
          "stops the run and keeps what it recorded (error.txt, no run.done; see `dcabot\n"
          "replay --partial`). With a robots: list (several robots in one world), robot0/,\n"
          "robot1/ ... hold each robot's files and the run folder the fleet's\n"
          "(fleet_fpfn.csv, radio.csv; README \"Several robots\").");
      add_experiment_options(sub, opts->experiment);
      opts->median_option =
          sub->add_option("--median", opts->median,
                          "migration threshold median: --set dca.migration.median under another "
                          "name (when absent: the file's, else the schema's default shown)")
              ->capture_default_str();
      sub->add_option("--run", opts->run, "run index; with the median it fixes the run's seeds")
          ->capture_default_str();
      sub->add_option("--out", opts->out, "run folder")->check(kOutFolder);
      sub->add_flag(
          "--record-sensors", opts->record_sensors,
          "also keep the raw sensors (sensors.bin, camera.avi) so `dcabot replay` can re-run "
          "vision and signals");
      sub->add_flag("--record-camera", opts->record_camera,
                    "also keep every camera image as a JPEG, in one file with an index "
                    "(camera.mjpeg, camera_frames.csv), for `dcabot video` and `dcabot export "
                    "--rosbag`; a simulated or a real robot, with or without --record-sensors");
      sub->add_flag("--force", opts->force,
                    "replace a complete run of another configuration in OUT and remove what is "
                    "not a run's file there (each removal is named)");
      sub->callback([opts] { run_command(*opts); });
    }};

}  // namespace
}  // namespace dcabot::cli
