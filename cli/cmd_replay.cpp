// dcabot replay: the DCA and the analysis again on a run's recorded stream
// (or vision, signals and the DCA on its raw sensors), with another configuration.
#include <fmt/format.h>

#include <filesystem>
#include <optional>

#include "command.hpp"
#include "dcabot/analysis/fpfn.hpp"
#include "dcabot/common/error.hpp"
#include "dcabot/replay/replay.hpp"
#include "options.hpp"

namespace dcabot::cli {
namespace {

struct ReplayCliOptions {
  std::string run_dir;
  std::string out;
  std::vector<std::string> overrides;
  std::optional<std::uint64_t> dca_seed;
  std::string source{"auto"};
  bool partial{false};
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
  experiment::ReplayOptions options;
  options.overrides = o.overrides;
  options.dca_seed = o.dca_seed;
  options.source = parse_source(o.source);
  options.partial = o.partial;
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
      auto* sub = app.add_subcommand(
          "replay",
          "Re-run the DCA and the analysis on a run folder's recorded stream (stream.bin), or, if "
          "the "
          "run kept its raw sensors (run --record-sensors), vision, signals and the DCA; writes "
          "the "
          "same files as a run into OUT. The DCA seed is the one a run of the replay's median and "
          "the "
          "recorded run index has, so --set dca.migration.median=60 gives a paired run at 60");
      sub->add_option("run_dir", opts->run_dir,
                      "a complete run folder (or, with --partial, an "
                      "interrupted one)")
          ->required();
      sub->add_option("--set", opts->overrides,
                      "override a key of RUN_DIR/config.yaml (repeatable): dca.*, classifier.*, "
                      "analysis.*, robot.antigen.*, robot.vision.pamp_scale; with raw sensors "
                      "also robot.vision.*, robot.signals.* and robot.localisation.*")
          ->type_name("KEY=VALUE")
          ->allow_extra_args(false);
      sub->add_option("--out", opts->out, "output folder (default: RUN_DIR-replay beside it)")
          ->check(kNonEmpty);
      sub->add_option("--dca-seed", opts->dca_seed, "the DCA's seed instead of the derived one");
      sub->add_option("--from", opts->source, "auto (sensors if kept), stream or sensors");
      sub->add_flag("--partial", opts->partial,
                    "RUN_DIR is an interrupted run (error.txt, no run.done): replay the cycles "
                    "its stream holds, up to its last whole block, and mark OUT run.partial "
                    "(partial: true) instead of run.done");
      sub->callback([opts] { replay_command(*opts); });
    }};

}  // namespace
}  // namespace dcabot::cli
