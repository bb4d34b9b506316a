// The keys each command reads (command_keys.hpp): a table per command of the
// keys it does not use, with the reason, or of the only keys it uses.
#include "dcabot/config/command_keys.hpp"

#include <fmt/format.h>

#include <algorithm>

#include "dcabot/common/error.hpp"

namespace dcabot::config {
namespace {

struct Unused {
  const char* key;  ///< a key path or a section (every key under it)
  const char* reason;
};

struct CommandKeys {
  const char* command;
  std::vector<Unused> unused;
  std::vector<const char*> only;  ///< if not empty: the only keys the command uses
  const char* only_reason{""};
};

constexpr const char* kStudy = "a study is run by `dcabot sweep`";
constexpr const char* kOneRun = "one run: its median is dca.migration.median (run --median)";
constexpr const char* kRunIndex = "one run: its index is --run";
constexpr const char* kSweepLayout = "how a sweep's runs share worlds";

const std::vector<CommandKeys>& tables() {
  static const std::vector<CommandKeys> t = {
      {"run",
       {{"experiment.medians", kOneRun},
        {"experiment.runs_per_median", kRunIndex},
        {"sweep", kSweepLayout},
        {"study", kStudy}},
       {},
       ""},
      {"replay",
       {{"experiment.medians", "a replay replays one run: set dca.migration.median"},
        {"experiment.runs_per_median", "a replay replays one run"},
        {"experiment.output", "a replay writes to --out"},
        {"sweep", kSweepLayout},
        {"study", kStudy}},
       {},
       ""},
      {"sweep",
       {{"dca.migration.median",
         "a sweep's medians are experiment.medians (or study.factors.dca.migration.median)"}},
       {},
       ""},
      {"compare",
       {{"experiment.medians", "compare runs at dca.migration.median"},
        {"classifier.kind", "compare varies it (--kinds)"},
        {"sweep.pairing", "compare always shares worlds (auto)"},
        {"study.factors", "compare's one factor is classifier.kind (--kinds)"}},
       {},
       ""},
      {"train",
       {{"experiment.medians", "training runs are at dca.migration.median"},
        {"experiment.runs_per_median", "training runs are --runs"},
        {"sweep", kSweepLayout},
        {"study", kStudy}},
       {},
       ""},
      {"calibrate",
       {{"experiment.duration_s", "the walk's length is --walk"},
        {"experiment.medians", "nothing is classified"},
        {"experiment.runs_per_median", "calibrate makes one walk"},
        {"experiment.output", "calibrate writes no results folder"},
        {"sweep", kSweepLayout},
        {"study", kStudy},
        {"dca", "calibrate measures the camera; nothing is classified"},
        {"classifier", "calibrate measures the camera; nothing is classified"},
        {"analysis", "calibrate measures the camera; nothing is scored"}},
       {},
       ""},
      {"dca",
       {},
       {"dca", "experiment.seed", "analysis.mcav_threshold"},
       "it runs the DCA alone on a recorded stream and reads only dca.*, experiment.seed and "
       "analysis.mcav_threshold"},
  };
  return t;
}

/// `key` is `section` or inside it.
bool within(std::string_view key, std::string_view section) {
  return key == section || (key.size() > section.size() &&
                            key.substr(0, section.size()) == section && key[section.size()] == '.');
}

}  // namespace

std::optional<std::string> unused_by(std::string_view command, std::string_view key) {
  for (const CommandKeys& t : tables()) {
    if (command != t.command) continue;
    for (const Unused& u : t.unused)
      if (within(key, u.key)) return std::string(u.reason);
    if (!t.only.empty() &&
        std::none_of(t.only.begin(), t.only.end(), [&](const char* k) { return within(key, k); }))
      return std::string(t.only_reason);
  }
  return std::nullopt;
}

std::vector<GivenSetting> settings_of(const std::vector<std::string>& overrides) {
  std::vector<GivenSetting> out;
  for (const std::string& text : overrides)
    if (const auto eq = text.find('='); eq != std::string::npos && eq > 0)
      out.push_back({"--set " + text, text.substr(0, eq)});
  return out;
}

void check_settings(std::string_view command, const std::vector<GivenSetting>& given) {
  for (const GivenSetting& g : given)
    if (const auto reason = unused_by(command, g.key))
      throw InputError(
          fmt::format("{}: `dcabot {}` does not use {} ({})", g.how, command, g.key, *reason));
  for (std::size_t i = 0; i < given.size(); ++i)
    for (std::size_t j = 0; j < i; ++j) {
      const GivenSetting &a = given[j], &b = given[i];
      const bool both_set = a.how.rfind("--set ", 0) == 0 && b.how.rfind("--set ", 0) == 0;
      if (!both_set && (within(a.key, b.key) || within(b.key, a.key)))
        throw InputError(fmt::format("{} and {} both set {}: give one", a.how, b.how,
                                     a.key.size() >= b.key.size() ? a.key : b.key));
    }
}

void check_not_varied(const Config& config, const std::vector<GivenSetting>& given) {
  if (!config.study) return;
  for (const Factor& f : config.study->factors)
    for (const GivenSetting& g : given)
      if (within(f.key, g.key) || within(g.key, f.key))
        throw InputError(
            fmt::format("{}: study.factors.{} varies {}, so its levels would win: drop one", g.how,
                        f.key, f.key));
}

}  // namespace dcabot::config
