// `dcabot dca`: the DCA alone on a recorded stream of signals and antigen, as
// the paper did to verify its implementation. Parses, loads, calls dca::replay.
#include <fmt/format.h>

#include <filesystem>
#include <fstream>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "command.hpp"
#include "dcabot/common/error.hpp"
#include "dcabot/common/files.hpp"
#include "dcabot/common/rng.hpp"
#include "dcabot/config/command_keys.hpp"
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
  config::check_settings("dca", config::settings_of(options.overrides));
  if (!options.config_file.empty())
    return config::load_config(options.config_file, options.overrides);
  // The defaults, resolved like a file's (scenario path made absolute), so the
  // saved config.yaml loads again.
  return config::parse_config("", "(defaults)", fs::current_path(), options.overrides);
}

void print_summary(const dca::ReplayResult& result, double threshold, const fs::path& out) {
  const std::uint64_t presented = result.presented;
  fmt::print(
      "dcabot dca: {} cycles, {} antigen copies in, {} presentations ({} copies never presented)\n",
      result.cycles, result.copies, presented,
      result.copies >= presented ? result.copies - presented : 0);
  fmt::print("{} antigen types presented, {} anomalous (MCAV > {})\n", result.mcav.entries().size(),
             dca::count_anomalous(result.mcav, threshold), format_double(threshold));
  fmt::print("wrote {}, {} and {}\n", (out / "presentations.csv").string(),
             (out / "mcav.csv").string(), (out / "config.yaml").string());
}

/// presentations.csv written as the DCA goes (to a .tmp name, renamed when
/// whole), as a run writes its own: memory does not grow with the stream.
class PresentationsFile {
 public:
  explicit PresentationsFile(const fs::path& path) : path_(path), temp_(path.string() + ".tmp") {
    fs::create_directories(path.parent_path());
    out_.open(temp_, std::ios::binary | std::ios::trunc);
    if (!out_) throw std::runtime_error("cannot write " + temp_.string());
    out_ << dca::kPresentationsHeader;
  }
  void add(const std::vector<dca::Presentation>& cycle) {
    for (const dca::Presentation& p : cycle) out_ << dca::presentation_line(p);
  }
  void commit() {
    out_.close();
    if (!out_) throw std::runtime_error("write failed: " + temp_.string());
    fs::rename(temp_, path_);
  }

 private:
  fs::path path_, temp_;
  std::ofstream out_;
};

void run_dca(const DcaOptions& options) {
  const config::Config config = load(options);
  const std::vector<dca::StreamRow> rows = dca::read_stream(options.signals_file);
  const std::uint64_t seed = derive_seed(config.experiment.seed, "dca", {});
  const fs::path out(options.out_dir);
  dca::ReplayResult result;
  try {
    dca::Dca check(config.dca, seed);  // the DCA's own refusals, before any file is made
  } catch (const std::invalid_argument& e) {
    // The loader checks ranges; this catches what only the DCA knows to refuse.
    const std::string name = options.config_file.empty() ? "(defaults)" : options.config_file;
    throw InputError(located(name, 0, 0, "", e.what()));
  }
  PresentationsFile presentations(out / "presentations.csv");
  result = dca::replay(config.dca, seed, rows, [&](const std::vector<dca::Presentation>& cycle) {
    presentations.add(cycle);
  });
  presentations.commit();
  write_file_atomic(out / "mcav.csv",
                    dca::mcav_csv(result.mcav, config.dca.variant == dca::Variant::deterministic));
  write_file_atomic(out / "config.yaml", config::to_yaml(config));
  print_summary(result, config.analysis.mcav_threshold, out);
}

const Registrar reg{
    60, [](CLI::App& app) {
      auto options = std::make_shared<DcaOptions>();
      auto* sub = app.add_subcommand("dca", "the DCA alone on a recorded stream of signals");
      sub->footer(
          "Run the DCA alone on a recorded stream of signals and antigen; write\n"
          "DIR/presentations.csv (t_s,cell,antigen,context), DIR/mcav.csv\n"
          "(antigen,presentations,mature,mcav) and DIR/config.yaml. Random draws\n"
          "(thresholds, random assignment) are seeded with derive_seed(experiment.seed,\n"
          "\"dca\") from the config (default seed " +
          std::to_string(default_of<std::uint64_t, config::Config>("experiment.seed")) + ").");
      add_experiment_file(sub, options->config_file,
                          "experiment file: its dca section sets the DCA, experiment.seed the "
                          "seed and analysis.mcav_threshold the summary's cut (default: all "
                          "defaults)")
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
