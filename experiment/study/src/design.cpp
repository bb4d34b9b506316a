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
#include "dcabot/config/load.hpp"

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

/// The key of what a RunModel is built from (theory, vision, scene, the
/// classifier's files, the localisation map, the p3dx check).
std::string model_text(const config::Config& c) {
  config::Config k;
  k.scenario_file = c.scenario_file;
  k.scenario = c.scenario;
  k.robot.antigen = c.robot.antigen;
  k.robot.vision = c.robot.vision;
  k.robot.localisation = c.robot.localisation;
  k.sensors.laser = c.sensors.laser;  // the localisation map is cut at the laser's height
  k.classifier = c.classifier;
  k.analysis = c.analysis;
  k.device = c.device;
  k.p3dx = c.p3dx;
  return config::to_yaml(k);
}

/// The text a cell's simulated world depends on: what no replay may vary.
/// Cells that differ only in keys a replay of the raw sensors may vary (the
/// localisation, the vision, the signals: nothing that steers) drive the same
/// paths with the same seeds.
std::string physical_text(const config::Config& c) {
  return config::replay_text(c, schema::Replay::sensors);
}

Cell make_cell(const config::Config& base, const std::vector<config::Factor>& factors,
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
  cell.config = run_config(config::with_levels(base, others), cell.median);
  cell.world = config::replay_text(cell.config, schema::Replay::stream);
  return cell;
}

/// Seeds (see design.hpp): experiment.seed per world (shared) or per cell (independent).
void assign_seeds(const config::Config& base, const std::vector<config::Factor>& factors,
                  std::vector<Cell>& cells) {
  const std::uint64_t seed = base.experiment.seed;
  if (base.sweep.pairing == config::Pairing::independent) {
    if (factors.size() == 1 && factors[0].key == config::kMedianKey) return;
    for (Cell& cell : cells) {
      std::string others;
      for (std::size_t f = 0; f < factors.size(); ++f)
        if (factors[f].key != config::kMedianKey)
          others += factors[f].key + "=" + cell.levels[f] + "\n";
      cell.config.experiment.seed = derive_seed(seed, "cell", {fnv1a64(others)});
    }
  } else {
    std::vector<std::string> worlds;
    for (const Cell& cell : cells) worlds.push_back(physical_text(cell.config));
    if (std::all_of(worlds.begin(), worlds.end(), [&](const auto& w) { return w == worlds[0]; }))
      return;  // one world: the base seed
    for (std::size_t c = 0; c < cells.size(); ++c)
      cells[c].config.experiment.seed = derive_seed(seed, "world", {fnv1a64(worlds[c])});
  }
  for (Cell& cell : cells) cell.world = config::replay_text(cell.config, schema::Replay::stream);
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
  d.runs = base.study && base.study->runs > 0 ? base.study->runs : base.experiment.runs_per_median;
  std::vector<std::size_t> index(d.factors.size(), 0);
  for (;;) {
    d.cells.push_back(make_cell(base, d.factors, index));
    std::size_t f = d.factors.size();
    while (f > 0 && ++index[f - 1] == d.factors[f - 1].levels.size()) index[--f] = 0;
    if (f == 0) break;
  }
  assign_seeds(base, d.factors, d.cells);
  std::map<std::string, std::size_t> models;
  for (Cell& cell : d.cells) {
    const std::string key = model_text(cell.config);
    const auto [it, added] = models.emplace(key, d.models.size());
    if (added) d.models.push_back(std::make_unique<RunModel>(cell.config, ModelOptions{vision}));
    cell.model = it->second;
  }
  return d;
}

std::vector<Job> job_list(const Design& design) {
  std::vector<Job> jobs;
  for (std::size_t c = 0; c < design.cells.size(); ++c)
    for (int r = 0; r < design.runs; ++r) jobs.push_back({c, r});
  return jobs;
}

}  // namespace dcabot::experiment
