// dcabot config: the resolved configuration of an experiment file (with its
// --set overrides) as YAML, or the reference of every key (the README's table).
#include <iostream>
#include <memory>

#include "command.hpp"
#include "dcabot/common/error.hpp"
#include "dcabot/config/load.hpp"
#include "options.hpp"

namespace dcabot::cli {
namespace {

struct ConfigCli {
  std::string file;
  std::vector<std::string> overrides;
  bool reference{false};
};

void config_command(const ConfigCli& o) {
  if (o.reference) {
    if (!o.file.empty() || !o.overrides.empty())
      throw InputError("dcabot config --reference takes no file and no --set");
    std::cout << config::reference_markdown();
    return;
  }
  if (o.file.empty()) throw InputError("dcabot config: give an experiment FILE (or --reference)");
  std::cout << config::to_yaml(config::load_config(o.file, o.overrides));
}

const Registrar reg{
    15, [](CLI::App& app) {
      auto o = std::make_shared<ConfigCli>();
      auto* sub =
          app.add_subcommand("config", "print the resolved configuration (--reference: every key)");
      sub->footer(
          "Print an experiment file's resolved configuration (every default filled in,\n"
          "the scenario inline, paths absolute: what a run saves as config.yaml), or with\n"
          "--reference every key's type, default, range, unit and replay level\n"
          "(Markdown).");
      add_experiment_file(sub, o->file, "experiment file (YAML)");
      sub->add_option("--set", o->overrides, "override a key, e.g. --set dca.cells=200")
          ->type_name("KEY=VALUE")
          ->allow_extra_args(false);
      sub->add_flag("--reference", o->reference, "print the reference of every key");
      sub->callback([o] { config_command(*o); });
    }};

}  // namespace
}  // namespace dcabot::cli
