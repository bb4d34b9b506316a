// dcabot sense: place the robot in a scenario and write what its sensors see
// (laser.csv, sonar.csv, camera.png) and a top-down map.png.
#include <charconv>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "command.hpp"
#include "dcabot/common/error.hpp"
#include "dcabot/config/load.hpp"
#include "dcabot/draw/snapshot_png.hpp"
#include "dcabot/sim/snapshot.hpp"
#include "options.hpp"

namespace dcabot::cli {
namespace {

struct SenseOptions {
  std::string scenario;
  std::string pose;
  std::string noise{"on"};
  CLI::Option* noise_option{nullptr};
  std::string config;
  std::string out;
};

double parse_number(const std::string& text, const std::string& whole) {
  double value = 0;
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (ec != std::errc{} || end != text.data() + text.size() || text.empty()) {
    throw InputError("--pose: expected X,Y,HEADING_DEG (three numbers), got '" + whole + "'");
  }
  return value;
}

config::Pose2 parse_pose(const std::string& text) {
  std::vector<std::string> parts{""};
  for (char c : text) {
    if (c == ',') {
      parts.emplace_back();
    } else {
      parts.back() += c;
    }
  }
  if (parts.size() != 3) {
    throw InputError("--pose: expected X,Y,HEADING_DEG (three numbers), got '" + text + "'");
  }
  // The bounds of a scenario's start pose; NaN and infinities are no pose.
  return {checked(parse_number(parts[0], text), "--pose x", "scenario.start.x_m"),
          checked(parse_number(parts[1], text), "--pose y", "scenario.start.y_m"),
          checked(parse_number(parts[2], text), "--pose heading", "scenario.start.heading_deg")};
}

void run_sense(const SenseOptions& o) {
  const config::Pose2 pose = parse_pose(o.pose);
  config::Config config;  // (not ?: of two Configs: GCC 12 then warns of uninitialised strings)
  if (!o.config.empty()) config = config::load_config(o.config);
  config.scenario = config::load_scenario(o.scenario, config.robot.body.radius_m);
  config.scenario_file = config.scenario.source_file;
  // --noise stands for sensors.noise: given, it wins over --config's value.
  if (o.noise_option->count() > 0) config.sensors.noise = o.noise == "on";
  apply_process_settings(config);
  const sim::Snapshot snap = sim::take_snapshot(config, pose, config.experiment.seed);
  draw::write_snapshot(o.out, config, snap);
  std::printf("wrote laser.csv, sonar.csv, camera.png, map.png to %s\n", o.out.c_str());
}

Registrar reg{40, [](CLI::App& app) {
                auto* sub = app.add_subcommand(
                    "sense", "place the robot and write its sensors, camera and map");
                sub->footer(
                    "Place the simulated robot at a pose and write its sensor readings, camera\n"
                    "image and a top-down map.");
                auto o = std::make_shared<SenseOptions>();
                sub->add_option("--scenario", o->scenario, "scenario file (YAML)")
                    ->required()
                    ->check(CLI::ExistingFile);
                sub->add_option("--pose", o->pose, "robot pose in the pen frame")
                    ->required()
                    ->type_name("X,Y,HEADING_DEG");
                o->noise_option =
                    sub->add_option("--noise", o->noise,
                                    "sensor noise: sensors.noise (default: the file's, on)")
                        ->check(CLI::IsMember({"on", "off"}));
                add_experiment_file(sub, o->config,
                                    "experiment file for the sensor specs (defaults if absent)")
                    ->check(CLI::ExistingFile);
                sub->add_option("--out", o->out, "output folder")->required()->check(kOutFolder);
                sub->callback([o] { run_sense(*o); });
              }};

}  // namespace
}  // namespace dcabot::cli
