// dcabot calibrate: the PAMP scale factor from a seven-minute random walk.
#include <fmt/format.h>
#include <unistd.h>

#include <cstdio>

#include "command.hpp"
#include "dcabot/experiment/calibrate.hpp"
#include "options.hpp"

namespace dcabot::cli {
namespace {

struct CalibrateCli {
  ExperimentOptions experiment;
  double walk_s{420};
  bool write{false};
};

void calibrate_command(const CalibrateCli& o) {
  checked(o.walk_s, "--walk", "experiment.duration_s");
  const config::Config c = load(o.experiment);
  const bool tty = isatty(STDERR_FILENO);
  const auto result = experiment::calibrate(c, o.walk_s, [&](double t_s) {
    if (tty) std::fprintf(stderr, "\rcalibrate: %.0f / %.0f s ", t_s, o.walk_s);
  });
  if (tty) std::fprintf(stderr, "\n");
  fmt::print("random walk of {:.0f} s: {} camera frames, {} with pink\n", result.duration_s,
             result.frames, result.frames_with_pink);
  fmt::print(
      "largest pink region (frames with pink): median {:.0f} px, 95th percentile {:.0f} px, "
      "max {:.0f} px\n",
      result.median_area_px, result.p95_area_px, result.max_area_px);
  fmt::print(
      "pamp_scale = 100 / 95th percentile = {:.6g}  (PAMP = area_px x scale, clipped to "
      "0..100; the current value is {:.6g})\n",
      result.pamp_scale, c.robot.vision.pamp_scale);
  if (o.write) {
    experiment::write_pamp_scale(o.experiment.file, result.pamp_scale);
    fmt::print("wrote robot.vision.pamp_scale: {:.6g} into {}\n", result.pamp_scale,
               o.experiment.file);
  }
}

const Registrar reg{
    40, [](CLI::App& app) {
      auto o = std::make_shared<CalibrateCli>();
      auto* sub =
          app.add_subcommand("calibrate", "derive robot.vision.pamp_scale from a random walk");
      sub->footer(
          "Wander for seven minutes (as the paper did) and derive the PAMP scale factor\n"
          "from the largest pink region of each camera frame: the 95th percentile of the\n"
          "non-zero areas maps to PAMP 100.");
      add_experiment_options(sub, o->experiment);
      sub->add_option("--walk", o->walk_s, "length of the random walk in s")->capture_default_str();
      sub->add_flag("--write", o->write,
                    "write the factor into the experiment file (robot.vision.pamp_scale)");
      sub->callback([o] { calibrate_command(*o); });
    }};

}  // namespace
}  // namespace dcabot::cli
