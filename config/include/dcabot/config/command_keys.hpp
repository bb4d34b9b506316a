#pragma once
// Which configuration keys each command reads, so that a setting a command
// would accept and then ignore is refused instead (exit 2). One rule for
// command-line options that stand for a key (--duration is
// experiment.duration_s, run's --median is dca.migration.median, compare's
// --runs is study.runs): the option is that key's --set under another name,
// so giving both, or giving either for a key a study factor varies, is exit 2
// naming both, whatever the values.
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "dcabot/config/spec.hpp"

namespace dcabot::config {

/// A setting made on the command line: `how` it was given ("--set dca.cells=5",
/// "--duration 5") and the configuration key it sets.
struct GivenSetting {
  std::string how;
  std::string key;
};

/// Why `dcabot COMMAND` does not use `key` (a key path, or study.*), or
/// nothing when it does. Commands without a table use every key.
std::optional<std::string> unused_by(std::string_view command, std::string_view key);

/// The settings of --set texts (`key=value`; a text without '=' is left to the loader).
std::vector<GivenSetting> settings_of(const std::vector<std::string>& overrides);

/// Throws InputError naming the setting and the command for the first
/// setting the command does not use, and naming both for two settings of one
/// key (an option and a --set of it, or two options).
void check_settings(std::string_view command, const std::vector<GivenSetting>& given);

/// Throws InputError when a setting sets a key that a factor of the loaded
/// configuration's study varies (the factor's levels would win).
void check_not_varied(const Config& config, const std::vector<GivenSetting>& given);

}  // namespace dcabot::config
