// dcabot serve: the simulated robot behind the P3-DX protocol on 127.0.0.1.
#include <fmt/format.h>

#include <fstream>
#include <iostream>
#include <memory>
#include <string>

#include "command.hpp"
#include "dcabot/common/error.hpp"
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
  serve::ServeOptions ports;  ///< --port and --camera-port: the schema's defaults and ranges
  bool no_laser{false};
  bool log_commands{false};
};

constexpr const char* kLogHeader =
    "t_s,x_m,y_m,heading_deg,cmd_v_mps,cmd_omega_radps,v_mps,omega_radps,client,sessions,"
    "refused,watchdog_stops,sips_sent,bad_packets\n";

std::string log_line(const serve::ServeStatus& s) {
  const p3dx::DecodeStats& d = s.stats.decode;
  return fmt::format(
      "{:.1f},{:.4f},{:.4f},{:.2f},{:.3f},{:.4f},{:.3f},{:.4f},{:d},{},{},{},{},{}\n", s.t_s,
      s.true_pose.x_m, s.true_pose.y_m, s.true_pose.heading_deg, s.command.v_mps,
      s.command.omega_radps, s.v_mps, s.omega_radps, s.client ? 1 : 0, s.stats.sessions,
      s.stats.refused, s.stats.watchdog_stops, s.stats.sips_sent,
      d.bad_checksum + d.bad_length + d.unknown_id);
}

void print_ready(int arcos_port, int camera_port) {
  std::cout << "arcos: tcp://127.0.0.1:" << arcos_port << "\n";
  if (camera_port >= 0) std::cout << "camera: http://127.0.0.1:" << camera_port << "/\n";
  std::cout.flush();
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
  options.arcos_port = a.ports.arcos_port;
  options.camera_port = a.ports.camera_port;
  options.seed = config.experiment.seed;
  options.model = served_model(a.model);
  options.ignore_laser_requests = a.no_laser;
  std::ofstream log;
  if (!a.log.empty()) {
    log.open(a.log, std::ios::trunc);
    if (!log) throw InputError("cannot write the serve log " + a.log);
    log << kLogHeader << std::flush;
  }
  serve::ServeCallbacks callbacks;
  callbacks.on_ready = print_ready;
  callbacks.on_session_end = [](const p3dx::SessionReport& r) {
    std::cout << fmt::format("session {}: {:.1f} s, ended: {}; {} SIPs sent; processed {}\n",
                             r.session, r.duration_s, r.ended, r.sips_sent, counts_text(r.commands))
              << std::flush;
  };
  if (a.log_commands)
    callbacks.on_command = [](std::uint64_t session, const std::string& name, int argument) {
      std::cerr << fmt::format("session {}: {} {}\n", session, name, argument);
    };
  if (log.is_open())
    callbacks.on_status = [&log](const serve::ServeStatus& s) { log << log_line(s) << std::flush; };
  const StopScope stop;  // SIGINT or SIGTERM ends the serving cleanly
  const p3dx::ServerStats stats = serve::serve(config, options, stop_flag(), callbacks);
  const p3dx::DecodeStats& d = stats.decode;
  std::cout << fmt::format(
      "served: sessions {} refused {} sync_timeouts {} idle_timeouts {} watchdog_stops {} sips {} "
      "packets {} bad_checksum {} bad_length {} unknown_id {} commands {}\n",
      stats.sessions, stats.refused, stats.sync_timeouts, stats.idle_timeouts, stats.watchdog_stops,
      stats.sips_sent, d.packets, d.bad_checksum, d.bad_length, d.unknown_id,
      counts_text(stats.commands));
}

Registrar reg{
    70, [](CLI::App& app) {
      auto args = std::make_shared<ServeArgs>();
      auto* sub =
          app.add_subcommand("serve", "serve the simulated robot over the P3-DX (ARCOS) protocol");
      sub->footer("Serve the simulated robot over the P3-DX (ARCOS) protocol.");
      sub->add_option("--scenario", args->scenario, "scenario file (YAML)")->required();
      add_experiment_file(sub, args->config, "experiment file (YAML; defaults if absent)");
      add_key_option<serve::ServeOptions>(sub, "--port", args->ports.arcos_port, "port");
      add_key_option<serve::ServeOptions>(sub, "--camera-port", args->ports.camera_port,
                                          "camera_port");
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
