// dcabot serve: the simulated robot behind the P3-DX protocol on 127.0.0.1.
#include <atomic>
#include <csignal>
#include <iostream>
#include <memory>
#include <string>

#include "command.hpp"
#include "dcabot/config/load.hpp"
#include "dcabot/serve/serve.hpp"

namespace dcabot::cli {
namespace {

std::atomic<bool> g_serve_stop{false};  // reached from the signal handler only
extern "C" void on_serve_signal(int /*signal*/) { g_serve_stop = true; }

struct ServeArgs {
  std::string scenario;
  std::string config;
  int port{8101};
  int camera_port{8102};
};

void run_serve(const ServeArgs& a) {
  config::Config config = a.config.empty() ? config::Config{} : config::load_config(a.config);
  config.scenario = config::load_scenario(a.scenario);
  config.scenario_file = config.scenario.source_file;
  serve::ServeOptions options;
  options.arcos_port = a.port;
  options.camera_port = a.camera_port;
  options.seed = config.experiment.seed;
  std::signal(SIGINT, on_serve_signal);
  std::signal(SIGTERM, on_serve_signal);
  serve::serve(config, options, g_serve_stop, [](int arcos_port, int camera_port) {
    std::cout << "arcos: tcp://127.0.0.1:" << arcos_port << "\n";
    if (camera_port >= 0) std::cout << "camera: http://127.0.0.1:" << camera_port << "/\n";
    std::cout.flush();
  });
}

Registrar reg{70, [](CLI::App& app) {
                auto args = std::make_shared<ServeArgs>();
                auto* sub = app.add_subcommand(
                    "serve", "serve the simulated robot over the P3-DX (ARCOS) protocol");
                sub->add_option("--scenario", args->scenario, "scenario file (YAML)")->required();
                sub->add_option("--config", args->config, "experiment file (YAML)");
                sub->add_option("--port", args->port, "ARCOS TCP port on 127.0.0.1 (0: any free)");
                sub->add_option("--camera-port", args->camera_port, "MJPEG camera port (-1: none)");
                sub->callback([args] { run_serve(*args); });
              }};

}  // namespace
}  // namespace dcabot::cli
