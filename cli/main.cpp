// dcabot: one executable, one subcommand per job. Exit status: 0 success,
// 2 bad input, 1 anything else.
#include <algorithm>
#include <cstdio>
#include <exception>
#include <memory>
#include <utility>
#include <vector>

#include "command.hpp"
#include "dcabot/common/error.hpp"
#include "process.hpp"

namespace dcabot::cli {
namespace {

std::vector<std::pair<int, AddCommand>>& registry() {
  static std::vector<std::pair<int, AddCommand>> commands;
  return commands;
}

int& exit_status_ref() {
  static int status = 0;
  return status;
}

}  // namespace

Registrar::Registrar(int order, AddCommand add) { registry().emplace_back(order, std::move(add)); }

void set_exit_status(int status) { exit_status_ref() = std::max(exit_status_ref(), status); }
int exit_status() { return exit_status_ref(); }

}  // namespace dcabot::cli

int main(int argc, char** argv) {
  using namespace dcabot::cli;
  set_process_defaults();
  CLI::App app{
      "dcabot: the Dendritic Cell Algorithm robotic classifier of Oates et al. (2007),\n"
      "rebuilt as a simulated (or real) Pioneer 3-DX experiment harness."};
  app.require_subcommand(1, 1);
  app.set_version_flag("--version", "dcabot 0.1.0");
  app.fallthrough(false);
  auto commands = registry();
  std::stable_sort(commands.begin(), commands.end(),
                   [](const auto& a, const auto& b) { return a.first < b.first; });
  for (const auto& [order, add] : commands) add(app);
  // The list of commands in 80 columns: a narrower name column for this page
  // only (the subcommands keep the formatter they were made with).
  auto list = std::make_shared<CLI::Formatter>();
  list->column_width(14);
  app.formatter(list);
  try {
    app.parse(argc, argv);
  } catch (const CLI::Success& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    app.exit(e);
    return 2;
  } catch (const dcabot::InputError& e) {
    std::fprintf(stderr, "dcabot: error: %s\n", e.what());
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "dcabot: failed: %s\n", e.what());
    return 1;
  }
  return exit_status();
}
