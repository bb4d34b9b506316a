// `dcabot dca`: the DCA alone on a recorded stream of signals and antigen, as
// the paper did to verify its implementation. Parses, loads, calls dca::replay.
#include <fmt/format.h>

#include <filesystem>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "command.hpp"
#include "dcabot/common/error.hpp"
#include "dcabot/common/files.hpp"
#include "dcabot/common/rng.hpp"
#include "dcabot/config/load.hpp"
#include "dcabot/dca/replay.hpp"
#include "dcabot/dca/stream.hpp"
#include "options.hpp"

namespace dcabot::cli {
namespace {
namespace fs = std::filesystem;

struct DcaOptions {
  std::string config_file;  // "" = every default
  std::string signals_file;
  std::string out_dir;
  std::vector<std::string> overrides;
};

config::Config load(const DcaOptions& options) {
  if (!options.config_file.empty())
    return config::load_config(options.config_file, options.overrides);
  // The defaults, resolved like a file's (scenario path made absolute), so the
  // saved config.yaml loads again.
  return config::parse_config("", "(defaults)", fs::current_path(), options.overrides);
}

void print_summary(const dca::ReplayResult& result, double threshold, const fs::path& out) {
  const std::uint64_t presented = result.presentations.size();
  fmt::print(
      "dcabot dca: {} cycles, {} antigen copies in, {} presentations ({} copies never presented)\n",
      result.cycles, result.copies, presented,
      result.copies >= presented ? result.copies - presented : 0);
  fmt::print("{} antigen types presented, {} anomalous (MCAV > {})\n", result.mcav.entries().size(),
             dca::count_anomalous(result.mcav, threshold), format_double(threshold));
  fmt::print("wrote {}, {} and {}\n", (out / "presentations.csv").string(),
             (out / "mcav.csv").string(), (out / "config.yaml").string());
}

void run_dca(const DcaOptions& options) {
  const config::Config config = load(options);
  const std::vector<dca::StreamRow> rows = dca::read_stream(options.signals_file);
  const std::uint64_t seed = derive_seed(config.experiment.seed, "dca", {});
  dca::ReplayResult result;
  try {
    result = dca::replay(config.dca, seed, rows);
  } catch (const std::invalid_argument& e) {
    // The loader checks ranges; this catches what only the DCA knows to refuse.
    const std::string name = options.config_file.empty() ? "(defaults)" : options.config_file;
    throw InputError(located(name, 0, 0, "", e.what()));
  }
  const fs::path out(options.out_dir);
  write_file_atomic(out / "presentations.csv", dca::presentations_csv(result.presentations));
  write_file_atomic(out / "mcav.csv", dca::mcav_csv(result.mcav));
  write_file_atomic(out / "config.yaml", config::to_yaml(config));
  print_summary(result, config.analysis.mcav_threshold, out);
}

const Registrar reg{
    60, [](CLI::App& app) {
      auto options = std::make_shared<DcaOptions>();
      auto* sub = app.add_subcommand(
          "dca",
          "Run the DCA alone on a recorded stream of signals and antigen; write\n"
          "DIR/presentations.csv (t_s,cell,antigen,context), DIR/mcav.csv\n"
          "(antigen,presentations,mature,mcav) and DIR/config.yaml.\n"
          "Random draws (thresholds, random assignment) are seeded with\n"
          "derive_seed(experiment.seed, \"dca\") from the config (default seed 2007).");
      sub->add_option("--config", options->config_file,
                      "YAML file; its dca: section sets the DCA, experiment.seed the seed and\n"
                      "analysis.mcav_threshold the summary's cut (default: all defaults)")
          ->check(CLI::ExistingFile);
      sub->add_option("--signals", options->signals_file,
                      "CSV stream: header t_s,pamp,danger,safe,antigen,copies, one row per\n"
                      "cycle; an empty antigen means no antigen that cycle")
          ->required();
      sub->add_option("--out", options->out_dir, "output folder (created if missing)")
          ->required()
          ->check(kOutFolder);
      sub->add_option("--set", options->overrides, "key.path=value override, e.g. dca.cells=50");
      sub->callback([options] { run_dca(*options); });
    }};

}  // namespace
}  // namespace dcabot::cli
