#pragma once
// Options shared by the commands that load an experiment file, and the
// checks every command applies to its numeric and path options: a number
// that stands for a configuration key must lie in that key's range from the
// schema (spec.hpp), NaN and infinities never do.
#include <CLI/CLI.hpp>
#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "dcabot/common/error.hpp"
#include "dcabot/common/files.hpp"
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

struct ExperimentOptions {
  std::string file;
  std::vector<std::string> overrides;  ///< --set key=value
  double duration_s{0};                ///< --duration, if given
  CLI::Option* duration{nullptr};
};

/// Adds FILE (required), --set and --duration to a subcommand.
inline void add_experiment_options(CLI::App* sub, ExperimentOptions& o) {
  add_experiment_file(sub, o.file, "experiment file (YAML)");
  sub->add_option("--set", o.overrides,
                  "override a configuration key, e.g. --set dca.cells=200 (repeatable); "
                  "recorded in the saved config.yaml")
      ->type_name("KEY=VALUE")
      ->allow_extra_args(false);
  o.duration = sub->add_option("--duration", o.duration_s,
                               "seconds per run (overrides experiment.duration_s)");
}

inline config::Config load(const ExperimentOptions& o) {
  if (o.file.empty()) throw CLI::RequiredError("config");  // neither FILE nor --config FILE
  std::vector<std::string> overrides = o.overrides;
  if (o.duration && o.duration->count() > 0)
    overrides.push_back("experiment.duration_s=" + format_double(checked(o.duration_s, "--duration",
                                                                         "experiment.duration_s")));
  config::Config config = config::load_config(o.file, overrides);
  apply_process_settings(config);
  return config;
}

}  // namespace dcabot::cli
