// dcabot replay: the DCA and the analysis again on a run's recorded stream
// (or vision, signals and the DCA on its raw sensors), with another configuration.
#include <fmt/format.h>

#include <filesystem>
#include <optional>

#include "command.hpp"
#include "dcabot/analysis/fpfn.hpp"
#include "dcabot/common/error.hpp"
#include "dcabot/config/command_keys.hpp"
#include "dcabot/experiment/replay.hpp"
#include "options.hpp"

namespace dcabot::cli {
namespace {

struct ReplayCliOptions {
  std::string run_dir;
  std::string out;
  std::vector<std::string> overrides;
  std::string dca_seed;  ///< parse_seed: CLI11 would wrap -5 and 2^64
  std::string source{"auto"};
  bool partial{false};
  bool force{false};
};

experiment::ReplaySource parse_source(const std::string& s) {
  if (s == "auto") return experiment::ReplaySource::automatic;
  if (s == "stream") return experiment::ReplaySource::stream;
  if (s == "sensors") return experiment::ReplaySource::sensors;
  throw InputError("--from " + s + ": expected auto, stream or sensors");
}

void replay_command(const ReplayCliOptions& o) {
  namespace fs = std::filesystem;
  const fs::path run_dir = o.run_dir;
  fs::path out = o.out;
  if (out.empty()) {
    // Beside the run, never inside or over it.
    std::string name = run_dir.filename().empty() ? run_dir.parent_path().filename().string()
                                                  : run_dir.filename().string();
    out = fs::absolute(run_dir).lexically_normal().parent_path() / (name + "-replay");
  }
  config::check_settings("replay", config::settings_of(o.overrides));
  experiment::ReplayOptions options;
  options.overrides = o.overrides;
  if (!o.dca_seed.empty()) options.dca_seed = parse_seed(o.dca_seed, "--dca-seed");
  options.source = parse_source(o.source);
  options.partial = o.partial;
  options.force = o.force;
  const auto s = experiment::replay_run(run_dir, out, options);
  fmt::print(
      "{}: replayed {} cycles{}: {} presentations of {} antigen types; final FP rate {}, "
      "FN rate {}\n",
      out.string(), s.cycles, o.partial ? " (partial: see run.partial)" : "", s.presentations,
      s.antigen_types, analysis::rate_text(s.final_fp_rate, 3),
      analysis::rate_text(s.final_fn_rate, 3));
}

const Registrar reg{
    25, [](CLI::App& app) {
      auto opts = std::make_shared<ReplayCliOptions>();
      auto* sub =
          app.add_subcommand("replay", "classify a recorded run again (its stream or raw sensors)");
      sub->footer(
          "Re-run the DCA and the analysis on a run folder's recorded stream\n"
          "(stream.bin), or, if the run kept its raw sensors (run --record-sensors),\n"
          "vision, signals and the DCA; writes the same files as a run into OUT. The DCA\n"
          "seed is the one a run of the replay's median and the recorded run index has,\n"
          "so --set dca.migration.median=60 gives a paired run at 60.");
      sub->add_option("run_dir", opts->run_dir,
                      "a complete run folder (or, with --partial, an "
                      "interrupted one)")
          ->required();
      sub->add_option("--set", opts->overrides,
                      "override a key of RUN_DIR/config.yaml (repeatable): " +
                          config::keys_at_level(schema::Replay::stream) +
                          "; with raw sensors also " +
                          config::keys_at_level(schema::Replay::sensors))
          ->type_name("KEY=VALUE")
          ->allow_extra_args(false);
      sub->add_option("--out", opts->out, "output folder (default: RUN_DIR-replay beside it)")
          ->check(kOutFolder);
      sub->add_option("--dca-seed", opts->dca_seed,
                      "the DCA's seed instead of the derived one (0..2^64-1)")
          ->check(kNonEmpty);
      sub->add_option("--from", opts->source, "auto (sensors if kept), stream or sensors");
      sub->add_flag("--partial", opts->partial,
                    "RUN_DIR is an interrupted run (error.txt, no run.done): replay the cycles "
                    "its stream holds, up to its last whole block, and mark OUT run.partial "
                    "(partial: true) instead of run.done");
      sub->add_flag("--force", opts->force,
                    "replace a complete run of another configuration in OUT and remove what is "
                    "not a run's file there (each removal is named)");
      sub->callback([opts] { replay_command(*opts); });
    }};

}  // namespace
}  // namespace dcabot::cli
