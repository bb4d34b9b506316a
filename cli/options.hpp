#pragma once
// Options shared by the commands that load an experiment file, and the
// checks every command applies to its numeric and path options: a number
// that stands for a configuration key must lie in that key's range from the
// schema (spec.hpp), NaN and infinities never do.
#include <CLI/CLI.hpp>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "dcabot/common/error.hpp"
#include "dcabot/common/files.hpp"
#include "dcabot/config/command_keys.hpp"
#include "dcabot/config/load.hpp"
#include "process.hpp"
#include "schema_options.hpp"

namespace dcabot::cli {

/// Throws InputError("OPTION: expected ..., got VALUE") unless `value` lies in `range`.
inline double checked(double value, std::string_view option, const schema::Range& range,
                      std::string_view what = "a number", std::string_view unit = {}) {
  if (!range.contains(value))
    throw InputError(std::string(option) + ": expected " + std::string(what) + " in " +
                     schema::range_text(range, unit) + ", got " + schema::number_text(value));
  return value;
}

/// The same with the range, unit and kind of the configuration key `key`
/// stands for (for a list key, of its items): `--duration` and
/// experiment.duration_s share one bound.
inline double checked(double value, std::string_view option, std::string_view key) {
  const schema::KeyInfo* info = config::find_config_key(key);
  if (!info) throw std::logic_error("no configuration key " + std::string(key));
  const bool integer = info->kind == schema::Kind::integer || info->kind == schema::Kind::integers;
  if (integer && value != std::floor(value))
    throw InputError(std::string(option) + ": expected an integer, got " +
                     schema::number_text(value));
  return checked(value, option, info->field.range, integer ? "an integer" : "a number",
                 info->field.unit);
}

/// A seed option's text as a 64-bit seed: decimal digits only, 0..2^64-1; a
/// sign, an exponent or a value beyond is InputError, never wrapped.
inline std::uint64_t parse_seed(const std::string& text, std::string_view option) {
  std::uint64_t seed = 0;
  const char* end = text.data() + text.size();
  const auto [ptr, ec] = std::from_chars(text.data(), end, seed);
  const bool digits = !text.empty() && text.find_first_not_of("0123456789") == std::string::npos;
  if (!digits || ec != std::errc() || ptr != end)
    throw InputError(std::string(option) +
                     ": expected an integer in 0..18446744073709551615, got " +
                     (text.empty() ? std::string("nothing") : text));
  return seed;
}

/// A CLI11 check for path options: `--out ''` is an error, not the working directory.
inline const CLI::Validator kNonEmpty(
    [](std::string& value) { return value.empty() ? std::string("must not be empty") : ""; },
    "PATH", "non-empty");

/// -j/--jobs of every command that runs in parallel: its default and range.
struct JobsSpec {
  int jobs{0};
};

template <class Archive>
void visit(Archive& a, JobsSpec& s) {
  a(s.jobs, "jobs", {.range = {0, 1024}, .help = "runs at a time (0: the number of cores)"});
}

/// Adds -j/--jobs bound to `jobs` (set here to the default).
inline CLI::Option* add_jobs_option(CLI::App* sub, int& jobs, std::string help = {}) {
  jobs = default_of<int, JobsSpec>("jobs");
  return add_key_option<JobsSpec>(sub, "-j,--jobs", jobs, "jobs", std::move(help));
}

/// "dcabot: warning: OLD is deprecated ...; NEW" on stderr. A renamed option
/// keeps its old spelling for one release (README, "Renamed options").
inline void warn_deprecated(std::string_view old_spelling, std::string_view instead) {
  std::fprintf(stderr, "dcabot: warning: %.*s is deprecated and will be removed: %.*s\n",
               int(old_spelling.size()), old_spelling.data(), int(instead.size()), instead.data());
}

/// The experiment file, the first positional argument of every command that
/// takes one; `--config FILE` is its deprecated spelling. Returns the positional.
inline CLI::Option* add_experiment_file(CLI::App* sub, std::string& file, const std::string& help) {
  CLI::Option* positional = sub->add_option("config", file, help)->check(kNonEmpty);
  sub->add_option("--config", file, "deprecated: give the experiment file as the first argument")
      ->check(kNonEmpty)
      ->excludes(positional)
      ->group("Deprecated")
      ->each([](const std::string&) {
        warn_deprecated("--config FILE", "give the experiment file as the first argument");
      });
  return positional;
}
/// An output folder option: not empty, and not a file that exists (exit 2, not
/// mkdir's "File exists" at the first write).
inline const CLI::Validator kOutFolder(
    [](std::string& value) {
      if (value.empty()) return std::string("must not be empty");
      std::error_code ec;
      const auto st = std::filesystem::status(value, ec);
      if (std::filesystem::exists(st) && !std::filesystem::is_directory(st))
        return value + " names a file, not a folder";
      return std::string();
    },
    "DIR", "a folder");

struct ExperimentOptions {
  std::string command;  ///< the subcommand's name: which keys it uses (command_keys.hpp)
  std::string file;
  std::vector<std::string> overrides;  ///< --set key=value
  double duration_s{0};                ///< --duration, if given
  CLI::Option* duration{nullptr};
};

/// Adds FILE (required), --set and --duration to a subcommand.
inline void add_experiment_options(CLI::App* sub, ExperimentOptions& o) {
  o.command = sub->get_name();
  add_experiment_file(sub, o.file, "experiment file (YAML)");
  sub->add_option("--set", o.overrides,
                  "override a configuration key, e.g. --set dca.cells=200 (repeatable); "
                  "recorded in the saved config.yaml")
      ->type_name("KEY=VALUE")
      ->allow_extra_args(false);
  o.duration = sub->add_option("--duration", o.duration_s,
                               "seconds per run (overrides experiment.duration_s)");
}

/// A command-line option that stands for a configuration key, when it was given.
struct KeyOption {
  std::string option;  ///< "--median"
  std::string key;     ///< "dca.migration.median"
  std::string value;   ///< as YAML
};

/// Loads the experiment file with --set and the options that stand for keys
/// (--duration and `options`). The one rule (command_keys.hpp): such an option
/// is its key's --set, so an option and a --set of one key, a setting of a key
/// the command does not use, or of a key a study factor varies, is exit 2.
inline config::Config load(const ExperimentOptions& o, std::vector<KeyOption> options = {}) {
  if (o.file.empty()) throw CLI::RequiredError("config");  // neither FILE nor --config FILE
  if (o.duration && o.duration->count() > 0)
    options.insert(options.begin(),
                   {"--duration", "experiment.duration_s",
                    format_double(checked(o.duration_s, "--duration", "experiment.duration_s"))});
  std::vector<config::GivenSetting> given;
  std::vector<std::string> overrides = o.overrides;
  for (const KeyOption& k : options) {
    given.push_back({k.option + " " + k.value, k.key});
    overrides.push_back(k.key + "=" + k.value);
  }
  for (config::GivenSetting& g : config::settings_of(o.overrides)) given.push_back(std::move(g));
  config::check_settings(o.command, given);
  config::Config c = config::load_config(o.file, overrides);
  if (!config::unused_by(o.command, "study.factors")) config::check_not_varied(c, given);
  apply_process_settings(c);
  return c;
}

}  // namespace dcabot::cli
