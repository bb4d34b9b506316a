// dcabot serve: simulated robots behind the P3-DX protocol on 127.0.0.1.
#include <fmt/format.h>

#include <fstream>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include "command.hpp"
#include "dcabot/common/error.hpp"
#include "dcabot/common/files.hpp"
#include "dcabot/common/stop.hpp"
#include "dcabot/config/load.hpp"
#include "dcabot/p3dx/robot_model.hpp"
#include "dcabot/serve/serve.hpp"
#include "options.hpp"

namespace dcabot::cli {
namespace {

struct ServeArgs {
  std::string scenario;
  std::string config;
  std::string log;
  std::string model{p3dx::kDefaultServedModel};
  serve::ServeOptions ports;  ///< --port, --camera-port, --robots: the schema's defaults and ranges
  bool no_laser{false};
  bool log_commands{false};
};

constexpr const char* kLogHeader =
    "t_s,x_m,y_m,heading_deg,cmd_v_mps,cmd_omega_radps,v_mps,omega_radps,client,sessions,"
    "refused,watchdog_stops,sips_sent,bad_packets\n";

/// With several robots the log's lines begin with the robot's index (header: `robot,`).
std::string log_line(const serve::ServeStatus& s, bool several) {
  const p3dx::DecodeStats& d = s.stats.decode;
  return fmt::format(
      "{}{:.1f},{:.4f},{:.4f},{:.2f},{:.3f},{:.4f},{:.3f},{:.4f},{:d},{},{},{},{},{}\n",
      several ? fmt::format("{},", s.robot) : std::string(), s.t_s, s.true_pose.x_m,
      s.true_pose.y_m, s.true_pose.heading_deg, s.command.v_mps, s.command.omega_radps, s.v_mps,
      s.omega_radps, s.client ? 1 : 0, s.stats.sessions, s.stats.refused, s.stats.watchdog_stops,
      s.stats.sips_sent, d.bad_checksum + d.bad_length + d.unknown_id);
}

void print_ready(int arcos_port, int camera_port) {
  std::cout << "arcos: tcp://127.0.0.1:" << arcos_port << "\n";
  if (camera_port >= 0) std::cout << "camera: http://127.0.0.1:" << camera_port << "/\n";
  std::cout.flush();
}

/// With several robots, one line each before robot 0's usual two.
void print_robot_ready(std::size_t robot, int arcos_port, int camera_port,
                       const config::Pose2& start) {
  std::cout << fmt::format(
      "robot {}: arcos tcp://127.0.0.1:{}, camera {}, start ({}, {}, {} deg)\n", robot, arcos_port,
      camera_port >= 0 ? fmt::format("http://127.0.0.1:{}/", camera_port) : std::string("none"),
      format_double(start.x_m), format_double(start.y_m), format_double(start.heading_deg));
}

/// "CLOSE 1 CONFIG 1 ENABLE0 1 ..." (name, count; names never hold spaces).
std::string counts_text(const p3dx::CommandCounts& counts) {
  std::string out;
  for (const auto& [name, n] : counts)
    out += fmt::format("{}{} {}", out.empty() ? "" : " ", name, n);
  return out;
}

const p3dx::RobotModel& served_model(const std::string& name) {
  const p3dx::RobotModel* model = p3dx::find_robot_model(name);
  if (model == nullptr)
    throw InputError(fmt::format("--model: unknown robot model '{}' (known: {})", name,
                                 p3dx::robot_model_names()));
  return *model;
}

void run_serve(const ServeArgs& a) {
  // Not a ?: of two Configs: GCC 12 -O2 then warns maybe-uninitialized on its strings.
  config::Config config;
  if (!a.config.empty()) config = config::load_config(a.config);
  config.scenario = config::load_scenario(a.scenario, config.robot.body.radius_m);
  config.scenario_file = config.scenario.source_file;
  apply_process_settings(config);
  serve::ServeOptions options;
  options.robots = a.ports.robots;
  options.arcos_port = a.ports.arcos_port;
  options.camera_port = a.ports.camera_port;
  options.seed = config.experiment.seed;
  options.model = served_model(a.model);
  options.ignore_laser_requests = a.no_laser;
  serve::check_ports(options);  // before the log file is made
  const bool several = options.robots > 1;
  const auto who = [several](std::size_t robot) {
    return several ? fmt::format("robot {} ", robot) : std::string();
  };
  std::ofstream log;
  if (!a.log.empty()) {
    log.open(a.log, std::ios::trunc);
    if (!log) throw InputError("cannot write the serve log " + a.log);
    log << (several ? "robot," : "") << kLogHeader << std::flush;
  }
  serve::ServeCallbacks callbacks;
  callbacks.on_ready = print_ready;
  if (several) callbacks.on_robot_ready = print_robot_ready;
  callbacks.on_session_end = [who](std::size_t robot, const p3dx::SessionReport& r) {
    std::cout << fmt::format("{}session {}: {:.1f} s, ended: {}; {} SIPs sent; processed {}\n",
                             who(robot), r.session, r.duration_s, r.ended, r.sips_sent,
                             counts_text(r.commands))
              << std::flush;
  };
  if (a.log_commands)
    callbacks.on_command = [who](std::size_t robot, std::uint64_t session, const std::string& name,
                                 int argument) {
      std::cerr << fmt::format("{}session {}: {} {}\n", who(robot), session, name, argument);
    };
  if (log.is_open())
    callbacks.on_status = [&log, several](const serve::ServeStatus& s) {
      log << log_line(s, several) << std::flush;
    };
  const StopScope stop;  // SIGINT or SIGTERM ends the serving cleanly
  const std::vector<p3dx::ServerStats> all = serve::serve(config, options, stop_flag(), callbacks);
  for (std::size_t robot = 0; robot < all.size(); ++robot) {
    const p3dx::ServerStats& stats = all[robot];
    const p3dx::DecodeStats& d = stats.decode;
    std::cout << fmt::format(
        "served{}: sessions {} refused {} sync_timeouts {} idle_timeouts {} watchdog_stops {} "
        "sips {} packets {} bad_checksum {} bad_length {} unknown_id {} commands {}\n",
        several ? fmt::format(" robot {}", robot) : std::string(), stats.sessions, stats.refused,
        stats.sync_timeouts, stats.idle_timeouts, stats.watchdog_stops, stats.sips_sent, d.packets,
        d.bad_checksum, d.bad_length, d.unknown_id, counts_text(stats.commands));
  }
}

Registrar reg{
    70, [](CLI::App& app) {
      auto args = std::make_shared<ServeArgs>();
      auto* sub =
          app.add_subcommand("serve", "serve the simulated robot over the P3-DX (ARCOS) protocol");
      sub->footer(
          "Serve the simulated robot over the P3-DX (ARCOS) protocol.\n"
          "--robots N serves N robots in one world: robot i on ARCOS port --port + i\n"
          "and camera port --camera-port + i; robot 0 at the scenario's start, the\n"
          "others beside it (each line printed at the start).");
      sub->add_option("--scenario", args->scenario, "scenario file (YAML)")->required();
      add_experiment_file(sub, args->config, "experiment file (YAML; defaults if absent)");
      add_key_option<serve::ServeOptions>(sub, "--port", args->ports.arcos_port, "port");
      add_key_option<serve::ServeOptions>(sub, "--camera-port", args->ports.camera_port,
                                          "camera_port");
      add_key_option<serve::ServeOptions>(sub, "--robots", args->ports.robots, "robots");
      sub->add_option("--log", args->log,
                      "CSV of the true pose and served command, once a simulated second");
      sub->add_option("--model", args->model,
                      "Pioneer model to emulate: its SYNC2 subclass and SIP units "
                      "(p3dx, p3at, ... as in the README)")
          ->capture_default_str();
      sub->add_flag("--no-laser", args->no_laser,
                    "ignore laser requests (commands 35-38, 230-233): no laser packets");
      sub->add_flag("--log-commands", args->log_commands,
                    "print every ARCOS command processed on stderr");
      sub->callback([args] { run_serve(*args); });
    }};

}  // namespace
}  // namespace dcabot::cli
