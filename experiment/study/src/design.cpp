// Expanding a study into cells, folders, seeds and shared models.
#include "dcabot/study/design.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <map>

#include "dcabot/analysis/aggregate.hpp"
#include "dcabot/common/error.hpp"
#include "dcabot/common/hash.hpp"
#include "dcabot/common/rng.hpp"
#include "dcabot/config/fleet.hpp"
#include "dcabot/config/load.hpp"
#include "dcabot/config/locations.hpp"
#include "dcabot/run/fleet_run.hpp"

namespace dcabot::experiment {
namespace fs = std::filesystem;

namespace {

/// The factors: the study's, with experiment.medians first unless it names the median.
std::vector<config::Factor> design_factors(const config::Config& base) {
  std::vector<config::Factor> factors;
  if (base.study) factors = base.study->factors;
  const bool named = std::any_of(factors.begin(), factors.end(),
                                 [](const auto& f) { return f.key == config::kMedianKey; });
  if (!named) {
    std::vector<int> medians = base.experiment.medians;
    std::sort(medians.begin(), medians.end());
    config::Factor median{config::kMedianKey, {}};
    for (int m : medians) median.levels.push_back(std::to_string(m));
    factors.insert(factors.begin(), median);
  }
  return factors;
}

int median_of(const std::string& level) {
  double v = 0;
  try {
    std::size_t used = 0;
    v = std::stod(level, &used);
    if (used != level.size()) v = NAN;
  } catch (const std::exception&) {
    v = NAN;
  }
  if (!(v == std::round(v)) || v < 1 || v > 99999)
    throw InputError(fmt::format("study.factors.{}: {}: expected a whole number (folders M###)",
                                 config::kMedianKey, level));
  return static_cast<int>(v);
}

/// The key of what a RunModel is built from (vision, scene, the localisation
/// map, the p3dx check, the scenario and antigen grid of the theory); cells
/// that differ only in the analysis or classifier keys share one model,
/// which holds a theory per analysis setting and the files per classifier.
std::string model_text(const config::Config& c) {
  config::Config k;
  k.scenario_file = c.scenario_file;
  k.scenario = c.scenario;
  k.robot.antigen = c.robot.antigen;
  k.robot.vision = c.robot.vision;
  k.robot.localisation = c.robot.localisation;
  k.sensors.laser = c.sensors.laser;  // the localisation map is cut at the laser's height
  k.device = c.device;
  k.p3dx = c.p3dx;
  return config::to_yaml(k);
}

/// What a stream replay cannot vary (the cells of one such text replay one
/// simulation): the configuration, stream keys reset, and the robots; with a
/// coverage route also the sharing, which steered the robots.
std::string stream_text(const config::Config& c) {
  std::string text = config::replay_text(c, schema::Replay::stream) + config::robots_yaml(c);
  if (c.patrol.route == config::Route::coverage)
    text += fmt::format("sharing: {} {} {} {} {}\n", static_cast<int>(c.patrol.sharing),
                        c.patrol.mcav_period_s, c.patrol.radio.range_m, c.patrol.radio.loss,
                        c.patrol.radio.latency_s);
  return text;
}

/// The text a cell's simulated world depends on: what no replay may vary.
/// Cells that differ only in keys a replay of the raw sensors may vary (the
/// localisation, the vision, the signals: nothing that steers) drive the same
/// paths with the same seeds.
std::string physical_text(const config::Config& c) {
  return config::replay_text(c, schema::Replay::sensors) + config::robots_yaml(c);
}

/// Each factor's levels must give distinct folder names that fit a file
/// name (kMaxFolderNameBytes), checked before anything is built or run:
/// `a/b` and `a_b` would share one folder.
void check_folders(const config::Config& base, const std::vector<config::Factor>& factors) {
  for (const config::Factor& factor : factors) {
    std::map<std::string, std::size_t> seen;
    for (std::size_t i = 0; i < factor.levels.size(); ++i) {
      const std::string& level = factor.levels[i];
      const std::string name = factor.key == config::kMedianKey
                                   ? analysis::median_folder(median_of(level))
                                   : factor.key + "=" + file_text(level);
      const std::string item = fmt::format("study.factors.{}[{}]", factor.key, i);
      if (name.size() > kMaxFolderNameBytes)
        throw config::located_error(
            base, item,
            fmt::format("the level's folder name would be {} bytes (at most {}); use a "
                        "shorter level",
                        name.size(), kMaxFolderNameBytes));
      // The level's own Figure 4 is longer than its folder: the longest file
      // the figure writes is its gnuplot script's run copy of the true-pose one.
      const std::size_t figure_bytes = factor.key == config::kMedianKey
                                           ? 0
                                           : std::string("figure4_" + file_text(factor.key) + "_" +
                                                         file_text(level) + "_truepose.gp.run.tmp")
                                                 .size();
      if (figure_bytes > kMaxFolderNameBytes)
        throw config::located_error(
            base, item,
            fmt::format("the level's figure files would be named with {} bytes (at most {}); "
                        "use a shorter level",
                        figure_bytes, kMaxFolderNameBytes));
      const auto [it, added] = seen.emplace(name, i);
      if (!added)
        throw config::located_error(
            base, item,
            fmt::format("levels {} and {} would share the folder {} (characters other than "
                        "letters, digits and . - + become _): make them differ in those",
                        factor.levels[it->second], level, name));
    }
  }
}

Cell make_cell(const config::LevelApplier& apply, const std::vector<config::Factor>& factors,
               const std::vector<std::size_t>& index) {
  Cell cell;
  cell.index = index;
  std::vector<std::pair<std::string, std::string>> others;
  fs::path folder;
  for (std::size_t f = 0; f < factors.size(); ++f) {
    const std::string& level = factors[f].levels[index[f]];
    cell.levels.push_back(level);
    if (factors[f].key == config::kMedianKey) {
      cell.median = median_of(level);
      folder /= analysis::median_folder(cell.median);
      cell.label += (cell.label.empty() ? "M" : " M") + std::to_string(cell.median);
    } else {
      others.emplace_back(factors[f].key, level);
      folder /= factors[f].key + "=" + file_text(level);
      cell.label += (cell.label.empty() ? "" : " ") + factors[f].key + "=" + level;
    }
  }
  cell.folder = folder;
  cell.config = run_config(apply(others), cell.median);
  return cell;
}

/// Which factors a text may depend on: `keep(level)` of each factor's key.
template <class Keep>
std::vector<bool> factors_where(const std::vector<config::Factor>& factors, Keep keep) {
  std::vector<bool> out;
  for (const config::Factor& f : factors) {
    const schema::KeyInfo* info = config::find_config_key(f.key);
    out.push_back(!info || keep(*info));
  }
  return out;
}

/// A text of each cell's configuration that depends only on the factors
/// `depends(cell)` marks, computed once per combination of their levels (a
/// design of many cells emitted the same world text for every one).
template <class Depends, class Text>
std::vector<std::string> cell_texts_by(const std::vector<Cell>& cells, Depends depends, Text text) {
  std::map<std::string, std::string> memo;
  std::vector<std::string> out;
  out.reserve(cells.size());
  for (const Cell& cell : cells) {
    const std::vector<bool>& marked = depends(cell);
    std::string levels;
    for (std::size_t f = 0; f < marked.size(); ++f)  // the mask itself too: one memo for two
      levels += marked[f] ? cell.levels[f] + '\x1f' : std::string("\x1e");
    auto it = memo.find(levels);
    if (it == memo.end()) it = memo.emplace(levels, text(cell.config)).first;
    out.push_back(it->second);
  }
  return out;
}

/// The same with one set of factors for every cell.
template <class Text>
std::vector<std::string> cell_texts(const std::vector<Cell>& cells,
                                    const std::vector<bool>& depends, Text text) {
  return cell_texts_by(
      cells, [&](const Cell&) -> const std::vector<bool>& { return depends; }, text);
}

/// Seeds (see design.hpp): experiment.seed per world (shared) or per cell (independent).
void assign_seeds(const config::Config& base, const std::vector<config::Factor>& factors,
                  std::vector<Cell>& cells) {
  const std::uint64_t seed = base.experiment.seed;
  if (base.sweep.pairing == config::Pairing::independent) {
    const bool medians_only = factors.size() == 1 && factors[0].key == config::kMedianKey;
    for (Cell& cell : cells) {
      if (medians_only) break;
      std::string others;
      for (std::size_t f = 0; f < factors.size(); ++f)
        if (factors[f].key != config::kMedianKey)
          others += factors[f].key + "=" + cell.levels[f] + "\n";
      cell.config.experiment.seed = derive_seed(seed, "cell", {fnv1a64(others)});
    }
  } else {
    const std::vector<std::string> worlds = cell_texts(
        cells,
        factors_where(factors, [](const auto& k) { return k.level == schema::Replay::world; }),
        physical_text);
    if (!std::all_of(worlds.begin(), worlds.end(), [&](const auto& w) { return w == worlds[0]; }))
      for (std::size_t c = 0; c < cells.size(); ++c)
        cells[c].config.experiment.seed = derive_seed(seed, "world", {fnv1a64(worlds[c])});
  }
  // What a stream replay cannot vary: the factors of other levels, and under
  // independent pairing every factor (each cell has a seed of its own); and
  // where a coverage route steers by what was shared, the sharing's factors.
  const bool independent = base.sweep.pairing == config::Pairing::independent;
  const std::vector<bool> depends = factors_where(
      factors, [&](const auto& k) { return independent || k.level != schema::Replay::stream; });
  std::vector<bool> steering =
      factors_where(factors, [](const auto& k) { return k.path.rfind("patrol.", 0) == 0; });
  for (std::size_t f = 0; f < steering.size(); ++f) steering[f] = steering[f] || depends[f];
  std::vector<std::string> texts = cell_texts_by(
      cells,
      [&](const Cell& cell) -> const std::vector<bool>& {
        return cell.config.patrol.route == config::Route::coverage ? steering : depends;
      },
      stream_text);
  for (std::size_t c = 0; c < cells.size(); ++c) cells[c].world = std::move(texts[c]);
}

}  // namespace

std::string file_text(const std::string& level) {
  std::string out;
  for (char ch : level)
    out += (std::isalnum(static_cast<unsigned char>(ch)) || ch == '.' || ch == '-' || ch == '+')
               ? ch
               : '_';
  return out;
}

fs::path job_folder(const Design& design, const Job& job) {
  return design.cells[job.cell].folder / fmt::format("run{}", job.run);
}

RunKey job_key(const Design& design, const Job& job) {
  return {design.cells[job.cell].median, job.run};
}

Design make_design(const config::Config& base, bool vision) {
  Design d;
  d.seed = base.experiment.seed;
  d.config_hash = fnv1a64(config::to_yaml(base));
  d.factors = design_factors(base);
  check_folders(base, d.factors);
  d.runs = base.study && base.study->runs > 0 ? base.study->runs : base.experiment.runs_per_median;
  const config::LevelApplier apply(base);
  std::vector<std::size_t> index(d.factors.size(), 0);
  for (;;) {
    d.cells.push_back(make_cell(apply, d.factors, index));
    std::size_t f = d.factors.size();
    while (f > 0 && ++index[f - 1] == d.factors[f - 1].levels.size()) index[--f] = 0;
    if (f == 0) break;
  }
  assign_seeds(base, d.factors, d.cells);
  std::map<std::string, std::size_t> models;
  std::vector<std::vector<const config::Config*>> variants;  // per model: its cells' configs
  // The model's text depends on no dca.*, analysis.* or classifier.* factor.
  const std::vector<std::string> model_texts = cell_texts(
      d.cells,
      factors_where(d.factors,
                    [](const auto& k) {
                      return k.path.rfind("dca.", 0) != 0 && k.path.rfind("analysis.", 0) != 0 &&
                             k.path.rfind("classifier.", 0) != 0;
                    }),
      model_text);
  for (Cell& cell : d.cells) {
    const auto [it, added] = models.emplace(model_texts[&cell - d.cells.data()], variants.size());
    if (added) variants.emplace_back();
    variants[it->second].push_back(&cell.config);
    cell.model = it->second;
  }
  for (const auto& configs : variants)
    d.models.push_back(std::make_unique<RunModel>(*configs[0], ModelOptions{vision}, configs));
  return d;
}

std::vector<Job> job_list(const Design& design) {
  std::vector<Job> jobs;
  for (std::size_t c = 0; c < design.cells.size(); ++c)
    for (int r = 0; r < design.runs; ++r) jobs.push_back({c, r});
  return jobs;
}

SourceNames source_names(const Design& design, int source) {
  const bool fleet = !design.cells.empty() && is_fleet(design.cells.front().config);
  if (fleet)
    return source == 0 ? SourceNames{"merged_fpfn.csv", "", ""}
                       : SourceNames{"fleet_fpfn.csv", "_fleet", "fleet"};
  return source == 0 ? SourceNames{"fpfn.csv", "", ""}
                     : SourceNames{"fpfn_truepose.csv", "_truepose", "true pose"};
}

}  // namespace dcabot::experiment
