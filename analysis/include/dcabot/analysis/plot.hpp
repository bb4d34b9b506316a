#pragma once
// Figures drawn by gnuplot (pngcairo). Each figure's .gp script is kept beside
// its PNG, and reads data files in the same folder by relative names, so a user
// can restyle it and run `gnuplot name.gp` there again.
#include <cstddef>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "dcabot/analysis/aggregate.hpp"
#include "dcabot/analysis/epochs.hpp"
#include "dcabot/analysis/run_files.hpp"
#include "dcabot/analysis/theory.hpp"
#include "dcabot/config/spec.hpp"

namespace dcabot::analysis {

/// The gnuplot executable to use (tests point it at a missing one).
struct Gnuplot {
  std::string program{"gnuplot"};
};

/// What a gnuplot string literal holds: a text drawn in enhanced text mode (a
/// title, axis label, key entry or label), a tic label of an explicit list
/// (also a printf format), or a file name (read as written).
enum class GnuplotText { label, tic_label, file_name };

/// The one way a text reaches a gnuplot script: `text` as a double-quoted
/// string literal that gnuplot reads as data, never as script. The backquote
/// (which gnuplot runs as a shell command inside "...") is written as its octal
/// code \140, " and \ are escaped, a newline is \n, other control bytes their
/// octal codes. Labels also escape enhanced text's _ ^ @ & ~ { } (so "P_tall"
/// is not drawn as P with a subscript t) and tic labels double %. A file name
/// must not hold a NUL byte (std::invalid_argument).
std::string gnuplot_string(std::string_view text, GnuplotText kind);

/// gnuplot_string(text, GnuplotText::label): every title, axis label, key entry
/// and label uses it.
std::string gnuplot_label(std::string_view text);

/// gnuplot_string(path, GnuplotText::file_name), with ./ before a relative path
/// that does not start with a letter, digit, '.', '/' or '_' (gnuplot reads
/// "<cmd" as a pipe, "-" as the terminal, "+" as a pseudo-file).
std::string gnuplot_file_name(std::string_view path);

/// Whether `program` can be started (found on PATH and executable).
bool gnuplot_available(const Gnuplot& gnuplot = {});

/// Writes dir/NAME.gp (`script`, which must hold the line `set output
/// 'NAME.png'` once) and runs gnuplot on it in `dir`. gnuplot draws
/// NAME.png.tmp, renamed to NAME.png when it succeeds: an interrupted or
/// failed figure leaves the previous NAME.png (or none), never an empty one.
/// Throws std::runtime_error with a clear message when gnuplot is missing or
/// the script fails.
void draw_figure(const std::filesystem::path& dir, const std::string& name,
                 const std::string& script, const Gnuplot& gnuplot = {});

/// dir/truth.png (+ truth.gp, truth_sectors.dat, truth_obstacles.dat): the
/// arena top-down, each square a rosette of its segments coloured by the
/// theoretical MCAV, anomalous (class 1) sectors outlined, obstacles drawn
/// and named.
void plot_truth(const std::filesystem::path& dir, const config::ScenarioSpec& scenario,
                const config::AntigenSpec& antigen, const TheoreticalModel& theory,
                const Gnuplot& gnuplot = {});

/// Panels of truth_epochs.png: at most this many epochs are drawn.
inline constexpr std::size_t kTruthEpochPanels = 6;

/// dir/truth_epochs.png (+ .gp, truth_epochs_sectors.dat,
/// truth_epochs_obstacles.dat): the theoretical model of a changing scenario
/// at several truth epochs (all of them up to kTruthEpochPanels, else that
/// many evenly spread, the first and last included), one panel each, with
/// the objects where they stand in the middle of the epoch.
void plot_truth_epochs(const std::filesystem::path& dir, const config::ScenarioSpec& scenario,
                       const config::AntigenSpec& antigen, const TruthEpochs& epochs,
                       double duration_s, const Gnuplot& gnuplot = {});

/// One median's map: the arena, a run's true and dead-reckoned paths, and each
/// segment coloured by the run's final class (MCAV over all its presentations
/// of the robot's antigen > threshold) against the theoretical class: TP, FP,
/// TN, FN, or light grey when never presented.
struct MapInput {
  int median{0};
  const config::ScenarioSpec* scenario{nullptr};
  config::AntigenSpec antigen{};
  const TheoreticalModel* theory{nullptr};
  double mcav_threshold{0.6};
  std::filesystem::path trajectory_csv;  ///< relative to the sweep folder
  std::vector<PresentationRecord> presentations;
  /// A fleet run: each robot's trajectory.csv (relative to the sweep folder),
  /// drawn in its own colour, instead of trajectory_csv; `presentations` are
  /// then every robot's.
  std::vector<std::filesystem::path> fleet_trajectories;
};

/// sweep_dir/map_MXXX.png (+ .gp, map_MXXX_sectors.dat, map_MXXX_obstacles.dat).
void plot_map(const std::filesystem::path& sweep_dir, const MapInput& input,
              const Gnuplot& gnuplot = {});

/// The maps of a sweep over the given run folders (merge passes the sweep's
/// own complete runs, so a folder the design does not name is never drawn):
/// recomputes the aggregate CSVs if missing, writes the sweep's truth.csv if
/// missing (from the first run's config.yaml), then draws truth.png and one
/// map per median. Figure 4, with its bands, is the study's (experiment).
/// Throws InputError when `runs` is empty.
void plot_sweep_maps(const std::filesystem::path& sweep_dir, const std::vector<RunFolder>& runs,
                     const Gnuplot& gnuplot = {});

}  // namespace dcabot::analysis
