// dcabot serve: the simulated robot behind the P3-DX protocol on 127.0.0.1.
#include <fmt/format.h>

#include <atomic>
#include <csignal>
#include <fstream>
#include <iostream>
#include <memory>
#include <string>

#include "command.hpp"
#include "dcabot/common/error.hpp"
#include "dcabot/config/load.hpp"
#include "dcabot/serve/serve.hpp"

namespace dcabot::cli {
namespace {

std::atomic<bool> g_serve_stop{false};  // reached from the signal handler only
extern "C" void on_serve_signal(int /*signal*/) { g_serve_stop = true; }

struct ServeArgs {
  std::string scenario;
  std::string config;
  std::string log;
  int port{8101};
  int camera_port{8102};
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

void run_serve(const ServeArgs& a) {
  // Not a ?: of two Configs: GCC 12 -O2 then warns maybe-uninitialized on its strings.
  config::Config config;
  if (!a.config.empty()) config = config::load_config(a.config);
  config.scenario = config::load_scenario(a.scenario);
  config.scenario_file = config.scenario.source_file;
  serve::ServeOptions options;
  options.arcos_port = a.port;
  options.camera_port = a.camera_port;
  options.seed = config.experiment.seed;
  std::ofstream log;
  if (!a.log.empty()) {
    log.open(a.log, std::ios::trunc);
    if (!log) throw InputError("cannot write the serve log " + a.log);
    log << kLogHeader << std::flush;
  }
  serve::ServeCallbacks callbacks;
  callbacks.on_ready = print_ready;
  if (log.is_open())
    callbacks.on_status = [&log](const serve::ServeStatus& s) { log << log_line(s) << std::flush; };
  std::signal(SIGINT, on_serve_signal);
  std::signal(SIGTERM, on_serve_signal);
  const p3dx::ServerStats stats = serve::serve(config, options, g_serve_stop, callbacks);
  const p3dx::DecodeStats& d = stats.decode;
  std::cout << fmt::format(
      "served: sessions {} refused {} watchdog_stops {} sips {} packets {} bad_checksum {} "
      "bad_length {} unknown_id {}\n",
      stats.sessions, stats.refused, stats.watchdog_stops, stats.sips_sent, d.packets,
      d.bad_checksum, d.bad_length, d.unknown_id);
}

Registrar reg{70, [](CLI::App& app) {
                auto args = std::make_shared<ServeArgs>();
                auto* sub = app.add_subcommand(
                    "serve", "serve the simulated robot over the P3-DX (ARCOS) protocol");
                sub->add_option("--scenario", args->scenario, "scenario file (YAML)")->required();
                sub->add_option("--config", args->config, "experiment file (YAML)");
                sub->add_option("--port", args->port, "ARCOS TCP port on 127.0.0.1 (0: any free)");
                sub->add_option("--camera-port", args->camera_port, "MJPEG camera port (-1: none)");
                sub->add_option("--log", args->log,
                                "CSV of the true pose and served command, once a simulated second");
                sub->callback([args] { run_serve(*args); });
              }};

}  // namespace
}  // namespace dcabot::cli
