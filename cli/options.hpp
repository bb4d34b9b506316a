#pragma once
// Options shared by the commands that load an experiment file.
#include <CLI/CLI.hpp>
#include <string>
#include <vector>

#include "dcabot/common/files.hpp"
#include "dcabot/config/load.hpp"

namespace dcabot::cli {

struct ExperimentOptions {
  std::string file{"experiments.yaml"};
  std::vector<std::string> overrides;  ///< --set key=value
  double duration_s{0};                ///< --duration; 0: the file's
};

/// Adds FILE, --set and --duration to a subcommand.
inline void add_experiment_options(CLI::App* sub, ExperimentOptions& o) {
  sub->add_option("config", o.file, "experiment file (YAML)")->required();
  sub->add_option("--set", o.overrides,
                  "override a configuration key, e.g. --set dca.cells=200 (repeatable); "
                  "recorded in the saved config.yaml")
      ->type_name("KEY=VALUE")
      ->allow_extra_args(false);
  sub->add_option("--duration", o.duration_s, "seconds per run (overrides experiment.duration_s)")
      ->check(CLI::PositiveNumber);
}

inline config::Config load(const ExperimentOptions& o) {
  std::vector<std::string> overrides = o.overrides;
  if (o.duration_s > 0) overrides.push_back("experiment.duration_s=" + format_double(o.duration_s));
  return config::load_config(o.file, overrides);
}

}  // namespace dcabot::cli
