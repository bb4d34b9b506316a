#pragma once
// Each cli/cmd_*.cpp registers its subcommand with a static Registrar, so
// commands are added without touching main.cpp. Handlers throw InputError for
// bad input (exit 2) and anything else for failures (exit 1); a command that
// finished but partly failed calls set_exit_status(1).
#include <CLI/CLI.hpp>
#include <functional>

namespace dcabot::cli {

using AddCommand = std::function<void(CLI::App& app)>;

struct Registrar {
  /// `order` sorts subcommands in --help.
  Registrar(int order, AddCommand add);
};

void set_exit_status(int status);
int exit_status();

}  // namespace dcabot::cli
