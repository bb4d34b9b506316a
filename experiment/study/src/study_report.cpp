// A study's figures (bands, main effects) and report.md (study_results.hpp).
#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "dcabot/analysis/plot_stats.hpp"
#include "dcabot/analysis/stats.hpp"
#include "dcabot/common/files.hpp"
#include "dcabot/common/hash.hpp"
#include "dcabot/config/load.hpp"
#include "study_claims.hpp"
#include "study_compare.hpp"
#include "study_latency.hpp"
#include "study_results.hpp"

#ifndef DCABOT_VERSION
#error "DCABOT_VERSION must be defined (the project's version)"
#endif

namespace dcabot::experiment {
namespace fs = std::filesystem;

namespace {

using Rate = std::optional<double>;

/// "effect_dca.migration.median": a plain file stem for a factor's key.
std::string effect_name(const std::string& key) { return "effect_" + file_text(key); }

/// "figure4_classifier.kind_fuzzy": Figure 4 of the cells at one level of factor f.
std::string level_figure_name(const Design& design, std::size_t f, std::size_t level) {
  return "figure4_" + file_text(design.factors[f].key) + "_" +
         file_text(design.factors[f].levels[level]);
}

/// The factors other than the median with two levels or more: each level gets its own Figure 4.
std::vector<std::size_t> level_figure_factors(const Design& design) {
  std::vector<std::size_t> out;
  if (design.factors.size() < 2) return out;
  for (std::size_t f = 0; f < design.factors.size(); ++f)
    if (design.factors[f].key != config::kMedianKey && design.factors[f].levels.size() > 1)
      out.push_back(f);
  return out;
}

/// A line's title: the levels of the factors other than `skip` that have more
/// than one level, each key by its last name ("M30 kind=fuzzy": the report's
/// tables give the whole keys); the cell's label when none has.
std::string line_title(const Design& design, const Cell& cell, std::size_t skip) {
  std::string title;
  for (std::size_t k = 0; k < design.factors.size(); ++k) {
    if (k == skip || design.factors[k].levels.size() < 2) continue;
    const std::string& key = design.factors[k].key;
    const std::string name = key.substr(key.rfind('.') + 1);  // npos + 1 = 0: the whole key
    title += (title.empty() ? "" : " ") +
             (key == config::kMedianKey ? "M" + cell.levels[k] : name + "=" + cell.levels[k]);
  }
  return title.empty() ? cell.label : title;
}

constexpr std::size_t kEveryCell = static_cast<std::size_t>(-1);

/// Per cell its panels' bands (FP, FN), as Design::cells.
using CellBands = std::vector<std::vector<std::vector<analysis::BandPoint>>>;

/// Each cell's FP and FN bands over its runs against one antigen source
/// (0 the robot's, 1 the true pose's), computed once for every figure.
CellBands cell_bands(const StudyResults& results, int source) {
  CellBands out;
  for (const CellResults& cell : results.cells)
    out.push_back({analysis::band_over_runs(cell.runs[source], &analysis::FpfnRow::fp_rate),
                   analysis::band_over_runs(cell.runs[source], &analysis::FpfnRow::fn_rate)});
  return out;
}

/// Figure 4 with the bands of the cells at `level` of factor `f` (every cell: kEveryCell).
void plot_bands_of(const fs::path& dir, const Design& design, const CellBands& bands, int source,
                   std::size_t f = kEveryCell, std::size_t level = 0) {
  std::vector<analysis::BandSeries> series;
  for (std::size_t c = 0; c < design.cells.size(); ++c) {
    const Cell& cell = design.cells[c];
    if (f != kEveryCell && cell.index[f] != level) continue;
    series.push_back({line_title(design, cell, f), bands[c]});
  }
  const bool one_level = f != kEveryCell;
  analysis::BandFigure figure;
  const SourceNames names = source_names(design, source);
  figure.name =
      (one_level ? level_figure_name(design, f, level) : std::string("figure4")) + names.suffix;
  figure.title = fmt::format(
      "FP and FN rate, mean and 95% interval over {} runs{}{}", design.runs,
      one_level ? ", " + design.factors[f].key + "=" + design.factors[f].levels[level] : "",
      source == 0 ? "" : fmt::format(" ({})", names.words));
  analysis::plot_bands(dir, figure, series);
}

analysis::EffectPoint effect_point(const CellResults& cell, Metric m) {
  std::vector<Rate> present;
  for (std::size_t r = 0; r < cell.complete.size(); ++r)
    if (cell.complete[r]) present.push_back(cell.values[0][m][r]);
  const analysis::Summary s = analysis::summarise(present);
  return {s.mean, s.ci};
}

void plot_effect(const fs::path& dir, const Design& design, const StudyResults& results,
                 std::size_t f) {
  analysis::EffectFigure figure;
  figure.name = effect_name(design.factors[f].key);
  figure.title = "final rates by " + design.factors[f].key + " (mean, 95% interval)";
  figure.factor = design.factors[f].key;
  figure.levels = design.factors[f].levels;
  std::vector<analysis::EffectSeries> series;
  for (const Cell& cell : design.cells) {
    if (cell.index[f] != 0) continue;  // one series per combination of the other factors
    analysis::EffectSeries s;
    for (std::size_t k = 0; k < design.factors.size(); ++k)
      if (k != f)
        s.title += (s.title.empty() ? "" : " ") + design.factors[k].key + "=" + cell.levels[k];
    if (s.title.empty()) s.title = "all runs";
    s.panels.resize(2);
    for (std::size_t level = 0; level < figure.levels.size(); ++level) {
      std::vector<std::size_t> index = cell.index;
      index[f] = level;
      const CellResults& r = results.cells[cell_of(design, index)];
      s.panels[0].push_back(effect_point(r, final_fp));
      s.panels[1].push_back(effect_point(r, final_fn));
    }
    series.push_back(std::move(s));
  }
  analysis::plot_main_effect(dir, figure, series);
}

std::string estimate(const CellResults& cell, int source, Metric m) {
  std::vector<Rate> present;
  for (std::size_t r = 0; r < cell.complete.size(); ++r)
    if (cell.complete[r]) present.push_back(cell.values[source][m][r]);
  const analysis::Summary s = analysis::summarise(present);
  if (!s.mean) return "undefined";
  std::string text = format_fixed(*s.mean, 3);
  if (s.ci)
    text += fmt::format(" [{}, {}]", format_fixed(s.ci->lower, 3), format_fixed(s.ci->upper, 3));
  if (s.undefined) text += fmt::format(" ({} undef.)", s.undefined);
  return text;
}

std::string design_section(const Design& design) {
  const config::Config& c = design.cells.front().config;
  const char* pairing = c.sweep.pairing == config::Pairing::independent ? "independent"
                        : c.sweep.pairing == config::Pairing::paired    ? "paired"
                                                                        : "auto";
  std::string out = "## Design\n\n| factor | levels |\n|---|---|\n";
  for (const auto& f : design.factors) {
    std::string levels;
    for (const auto& l : f.levels) levels += (levels.empty() ? "" : ", ") + l;
    out += fmt::format("| `{}` | {} |\n", f.key, levels);
  }
  const char* seeds =
      c.sweep.pairing == config::Pairing::independent
          ? "each cell and run its own world"
          : "common random numbers: run r of every cell that drives the same world uses its "
            "seeds (cells that differ in sensor-level keys, such as the localisation, drive "
            "the same paths), and cells that differ in stream-level keys only share one "
            "simulation, replayed for the others";
  out += fmt::format(
      "\n- {} cells x {} runs = {} runs of {} s each\n- pairing: `{}` ({}); base seed "
      "`experiment.seed` = {}\n- dcabot {}; configuration hash (FNV-1a 64 of config.yaml): "
      "`{:016x}`\n\n",
      design.cells.size(), design.runs, design.cells.size() * static_cast<std::size_t>(design.runs),
      format_double(c.experiment.duration_s), pairing, seeds, design.seed, DCABOT_VERSION,
      design.config_hash);
  return out;
}

std::string summary_section(const Design& design, const StudyResults& results) {
  const SourceNames other = source_names(design, 1);
  std::string out = fmt::format(
      "## Summary\n\nMean over the runs and Student-t 95% confidence interval "
      "(`summary.csv`; `summary{0}.csv` {1}).\n\n| cell | runs | final FP | final FN | "
      "time-avg FP | time-avg FN | final FP, {2} | final FN, {2} |\n"
      "|---|---|---|---|---|---|---|---|\n",
      other.suffix,
      std::string(other.suffix) == "_fleet" ? "for the fleet" : "against the true pose",
      other.words);
  for (std::size_t c = 0; c < design.cells.size(); ++c) {
    const CellResults& r = results.cells[c];
    out += fmt::format("| {} | {} | {} | {} | {} | {} | {} | {} |\n", design.cells[c].label,
                       std::count(r.complete.begin(), r.complete.end(), true),
                       estimate(r, 0, final_fp), estimate(r, 0, final_fn), estimate(r, 0, avg_fp),
                       estimate(r, 0, avg_fn), estimate(r, 1, final_fp), estimate(r, 1, final_fn));
  }
  return out + "\n";
}

std::string coverage_section(const Design& design, const StudyResults& results) {
  std::string out =
      "## Coverage\n\nWhat the runs saw, so that the rates can be read (`coverage.csv` per run): "
      "the share of the free floor the robot's body passed over, the antigen types presented "
      "of the theoretical model's, and the theoretically anomalous types presented (the FN "
      "rate's denominator). Mean [95% interval], and the lowest run.\n\n"
      "| cell | area visited | types presented | anomalous types presented | fewest anomalous "
      "in a run |\n|---|---|---|---|---|\n";
  for (std::size_t c = 0; c < design.cells.size(); ++c) {
    const CellResults& r = results.cells[c];
    std::vector<double> counts;
    std::size_t total = 0;
    for (const auto& run : r.run_coverage)
      if (run)
        counts.push_back(static_cast<double>(run->presented_anomalous)),
            total = run->anomalous_types;
    const analysis::Summary anomalous = analysis::summarise(counts);
    auto fraction = [&](CoverageMetric m) {
      const analysis::Summary s = analysis::summarise(r.coverage[m]);
      if (!s.mean) return std::string("-");
      return format_fixed(*s.mean, 3) +
             (s.ci ? fmt::format(" [{}, {}]", format_fixed(s.ci->lower, 3),
                                 format_fixed(s.ci->upper, 3))
                   : "");
    };
    out += fmt::format(
        "| {} | {} | {} | {} | {} |\n", design.cells[c].label, fraction(area_visited),
        fraction(types_presented),
        anomalous.mean ? fmt::format("{:.1f} of {}", *anomalous.mean, total) : "-",
        counts.empty() ? "-"
                       : fmt::format("{:.0f}", *std::min_element(counts.begin(), counts.end())));
  }
  return out + "\n";
}

std::string comparisons_section(const std::vector<ComparisonRow>& rows) {
  std::vector<const ComparisonRow*> ranked;
  for (const auto& row : rows)
    if (row.comparison.result.p_value && row.comparison.difference.mean) ranked.push_back(&row);
  std::stable_sort(ranked.begin(), ranked.end(), [](const auto* a, const auto* b) {
    return *a->comparison.result.p_value < *b->comparison.result.p_value;
  });
  std::string out =
      "## Strongest comparisons\n\nPaired by run index (common random numbers): mean of a - b, "
      "Student-t 95% interval, two-sided sign-flip p-value. The ten smallest p-values of "
      "`comparisons.csv`; with many comparisons some small p-values are expected by chance.\n\n";
  if (ranked.empty())
    return out + "No comparison has a p-value (one level per factor, or too few runs).\n\n";
  out +=
      "| factor | a | b | at | rate | pairs | a - b | 95% CI | p "
      "|\n|---|---|---|---|---|---|---|---|---|\n";
  for (std::size_t i = 0; i < std::min<std::size_t>(10, ranked.size()); ++i) {
    const ComparisonRow& r = *ranked[i];
    const auto& d = r.comparison.difference;
    out += fmt::format(
        "| `{}` | {} | {} | {} | {} | {} | {} | {} | {} |\n", r.factor, r.level_a, r.level_b,
        r.at.empty() ? "-" : r.at, kMetricNames[r.metric], r.comparison.pairs,
        format_fixed(*d.mean, 3),
        d.ci ? fmt::format("[{}, {}]", format_fixed(d.ci->lower, 3), format_fixed(d.ci->upper, 3))
             : "-",
        fmt::format("{:.3g}", *r.comparison.result.p_value));
  }
  return out + "\n";
}

std::string figures_section(const Design& design, const StudyResults& results) {
  const SourceNames other = source_names(design, 1);
  const bool fleet = std::string(other.suffix) == "_fleet";
  std::string out = fmt::format(
      "## Figures\n\nFP rate (left) and FN rate (right) over time, mean and shaded 95% interval "
      "per cell{0}:\n\n![Figure 4 with 95% bands](figure4.png)\n\n{1}:\n\n"
      "![Figure 4, {2}](figure4{3}.png)\n\n",
      fleet ? " (the robots' merged views, pooled)" : "",
      fleet ? "The fleet (every robot's presentations)" : "Against the true pose", other.words,
      other.suffix);
  for (const std::size_t f : level_figure_factors(design)) {
    const config::Factor& factor = design.factors[f];
    out += fmt::format("One Figure 4 per level of `{}` (and {}):\n\n", factor.key,
                       fleet ? "the fleet's" : "against the true pose");
    for (std::size_t level = 0; level < factor.levels.size(); ++level) {
      const std::string name = level_figure_name(design, f, level);
      out += fmt::format("![Figure 4, {0}={1}]({2}.png) ![Figure 4, {0}={1}, {3}]({2}{4}.png)\n\n",
                         factor.key, factor.levels[level], name, other.words, other.suffix);
    }
  }
  for (const auto& f : design.factors)
    if (f.levels.size() > 1)
      out += fmt::format("Final rates by `{}`:\n\n![main effect of {}]({}.png)\n\n", f.key, f.key,
                         effect_name(f.key));
  return out + latency_figures_section(design, results);
}

}  // namespace

void plot_study(const fs::path& dir, const Design& design, const StudyResults& results) {
  for (int source = 0; source < 2; ++source) {
    const auto bands = cell_bands(results, source);
    plot_bands_of(dir, design, bands, source);
    for (const std::size_t f : level_figure_factors(design))
      for (std::size_t level = 0; level < design.factors[f].levels.size(); ++level)
        plot_bands_of(dir, design, bands, source, f, level);
  }
  for (std::size_t f = 0; f < design.factors.size(); ++f)
    if (design.factors[f].levels.size() > 1) plot_effect(dir, design, results, f);
  plot_latency_figures(dir, design, results);
}

void write_report(const fs::path& dir, const Design& design, const StudyResults& results,
                  bool figures) {
  std::string out = fmt::format("# Study {}\n\n", design.cells.front().config.experiment.name);
  out += design_section(design);
  out += summary_section(design, results);
  out += latency_section(design, results);
  out += coverage_section(design, results);
  out += comparisons_section(compare_levels(design, results));
  out += claims_section(study_claims(design, results), design.runs);
  if (figures) out += figures_section(design, results);
  out += "Written by `dcabot sweep`, `merge` and `plot` from the complete run folders.\n";
  write_file_atomic(dir / "report.md", out);
}

}  // namespace dcabot::experiment
