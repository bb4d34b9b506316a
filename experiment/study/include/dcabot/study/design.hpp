#pragma once
// A study's design (config/study.hpp) expanded: the cells (the cartesian
// product of the factors' levels, the last factor varying fastest), each with
// its run configuration and folder, and the runs of each cell. Seeds are
// common random numbers: every cell keeps experiment.seed, so run r of every
// cell shares its world (pairing auto/paired) unless the cells' worlds differ,
// when each world gets its own experiment.seed, derived from the world; with
// pairing independent each cell gets its own seed (unless only the median
// varies, where (median, run) already separates the worlds, as before).
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "dcabot/config/spec.hpp"
#include "dcabot/run/model.hpp"
#include "dcabot/run/run.hpp"

namespace dcabot::experiment {

struct Cell {
  std::vector<std::string> levels;  ///< one per factor of the design, as YAML text
  std::vector<std::size_t> index;   ///< each level's position in its factor's list
  int median{0};                    ///< its dca.migration.median
  std::filesystem::path folder;     ///< "M030", or "M030/dca.cells=50": one level per factor
  std::string label;                ///< "M30", or "M30 dca.cells=50"
  config::Config config;            ///< what its runs run (the study left out)
  std::string world;                ///< the text its simulation depends on (replay_text)
  std::size_t model{0};             ///< index into Design::models
};

struct Design {
  std::vector<config::Factor> factors;  ///< the median factor included
  std::vector<Cell> cells;
  int runs{0};                   ///< runs per cell
  std::uint64_t seed{0};         ///< the base experiment.seed (cells may derive their own)
  std::uint64_t config_hash{0};  ///< FNV-1a 64 of the sweep's config.yaml (report.md)
  /// One per distinct world of the cells (scenario, vision, map); cells differing only in
  /// analysis or classifier keys share one.
  std::vector<std::unique_ptr<RunModel>> models;
  /// Only the median varies: folders M030/runN, sweep-level CSVs by median.
  bool medians_only() const { return factors.size() == 1 && factors[0].key == config::kMedianKey; }
};

/// A results source (CellResults::values): 0 the robot's antigen, 1 the
/// true pose's; in a fleet study (robots:) 0 the robots' merged views pooled
/// and 1 the fleet's union of every robot's presentations (run/fleet_run.hpp).
struct SourceNames {
  const char* fpfn_file;  ///< a run folder's FP/FN file
  const char* suffix;     ///< of the sweep's files and figures: "", "_truepose", "_fleet"
  const char* words;      ///< in titles and tables: "", "true pose", "fleet"
};
SourceNames source_names(const Design& design, int source);

/// One run of the design.
struct Job {
  std::size_t cell{0};
  int run{0};
  bool operator==(const Job&) const = default;
};

/// The longest folder name of one level (`key=level`), in bytes: a file
/// name's limit on Linux file systems (NAME_MAX).
inline constexpr std::size_t kMaxFolderNameBytes = 255;

/// "M030/dca.cells=50/run2".
/// A level as a folder or file name: letters, digits and . _ - + kept, the rest '_'.
std::string file_text(const std::string& level);

std::filesystem::path job_folder(const Design& design, const Job& job);
RunKey job_key(const Design& design, const Job& job);

/// Expands the base's study (or its medians) into cells; builds the models
/// (vision only when `vision`). InputError for a median level that is not a
/// whole number (folders M###), and for levels of one factor whose folder
/// names collide or exceed kMaxFolderNameBytes, before anything is built.
Design make_design(const config::Config& base, bool vision = true);

/// Cells in order, runs ascending within each cell.
std::vector<Job> job_list(const Design& design);

}  // namespace dcabot::experiment
