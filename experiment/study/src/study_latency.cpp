// A study's detection latency: latency.csv, its report section and figures,
// and Figure 4 by segments (study_latency.hpp).
#include "study_latency.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <map>

#include "dcabot/analysis/plot_stats.hpp"
#include "dcabot/common/files.hpp"
#include "dcabot/config/load.hpp"
#include "study_compare.hpp"

namespace dcabot::experiment {
namespace fs = std::filesystem;

namespace {

std::string action_name(config::EventAction action) {
  const std::string_view name = schema::choice_name(config::kEventActions, action);
  return name.empty() ? "?" : std::string(name);
}

std::string seconds(const std::optional<double>& v) { return v ? format_fixed(*v, 3) : ""; }

/// "0 appear I at 300 s".
std::string event_text(const EventLatencySummary& e) {
  return fmt::format("{} {} {} at {} s", e.event, e.action, e.object, format_double(e.t_s));
}

/// The factor latency.png puts on x: the median when it varies, else the first that varies.
std::size_t x_factor(const Design& design) {
  for (std::size_t f = 0; f < design.factors.size(); ++f)
    if (design.factors[f].key == config::kMedianKey && design.factors[f].levels.size() > 1)
      return f;
  for (std::size_t f = 0; f < design.factors.size(); ++f)
    if (design.factors[f].levels.size() > 1) return f;
  return 0;
}

/// The levels of the factors other than `skip` that vary: "analysis.window=segment".
std::string others_title(const Design& design, const Cell& cell, std::size_t skip) {
  std::string title;
  for (std::size_t k = 0; k < design.factors.size(); ++k)
    if (k != skip && design.factors[k].levels.size() > 1)
      title += (title.empty() ? "" : " ") + design.factors[k].key + "=" + cell.levels[k];
  return title.empty() ? "all runs" : title;
}

void plot_latency(const fs::path& dir, const Design& design, const StudyResults& results,
                  const std::vector<std::size_t>& panels) {
  std::vector<std::vector<EventLatencySummary>> by_cell;
  for (std::size_t c = 0; c < design.cells.size(); ++c)
    by_cell.push_back(cell_latency(design.cells[c], results.cells[c]));
  const std::size_t fx = x_factor(design);
  analysis::EffectFigure figure;
  figure.name = "latency";
  figure.title = "detection latency by " + design.factors[fx].key +
                 " (mean over the runs that detected the event, 95% interval)";
  figure.factor = design.factors[fx].key;
  figure.levels = design.factors[fx].levels;
  figure.y_labels.clear();
  for (const std::size_t e : panels) {
    for (const auto& cell : by_cell)  // the label of the first cell that has the event
      if (e < cell.size()) {
        figure.y_labels.push_back("latency (s) of event " + event_text(cell[e]));
        break;
      }
  }
  double top = 1;
  std::vector<analysis::EffectSeries> series;
  for (const Cell& cell : design.cells) {
    if (cell.index[fx] != 0) continue;  // one series per combination of the other factors
    analysis::EffectSeries s;
    s.title = others_title(design, cell, fx);
    for (const std::size_t e : panels) {
      std::vector<analysis::EffectPoint> points;
      for (std::size_t level = 0; level < figure.levels.size(); ++level) {
        std::vector<std::size_t> index = cell.index;
        index[fx] = level;
        const auto& events = by_cell[cell_of(design, index)];
        if (e >= events.size()) {
          points.push_back({});
          continue;
        }
        const analysis::Summary& l = events[e].latency;
        top = std::max({top, l.mean.value_or(0), l.ci ? l.ci->upper : 0.0});
        points.push_back({l.mean, l.ci});
      }
      s.panels.push_back(std::move(points));
    }
    series.push_back(std::move(s));
  }
  figure.y_max = 1.3 * top;  // seconds, room for the key: the rates' default would clip
  analysis::plot_main_effect(dir, figure, series);
}

/// Figure 4 of the segment cells: each segment's FP and FN (mean, 95% band over the runs)
/// held over the segment, the segment boundaries as the x grid, the event times as lines.
void plot_segment_figure4(const fs::path& dir, const Design& design, const StudyResults& results) {
  analysis::BandFigure figure;
  figure.name = "figure4_segments";
  std::vector<analysis::BandSeries> series;
  std::map<double, std::string> marks;  // event time -> "appear I, follow I"
  for (std::size_t c = 0; c < design.cells.size(); ++c) {
    const config::Config& config = design.cells[c].config;
    if (config.analysis.window != config::Window::segment) continue;
    const double segment_s = config.analysis.segment_s;
    if (!figure.x_tic) figure.x_tic = segment_s;
    const auto& runs = results.cells[c].runs[0];
    series.push_back(
        {design.cells[c].label,
         {analysis::segment_steps(analysis::band_over_runs(runs, &analysis::FpfnRow::fp_rate),
                                  segment_s),
          analysis::segment_steps(analysis::band_over_runs(runs, &analysis::FpfnRow::fn_rate),
                                  segment_s)}});
    for (const config::EventSpec& e : config.scenario.events) {
      std::string& label = marks[e.t_s];
      const std::string what = action_name(e.action) + " " + e.object;
      if (label.find(what) == std::string::npos) label += (label.empty() ? "" : ", ") + what;
    }
  }
  for (const auto& [t_s, label] : marks) figure.marks.push_back({t_s, label});
  figure.title = fmt::format(
      "FP and FN rate per segment of {} s, mean and 95% interval over {} runs; dashed: events",
      format_double(*figure.x_tic), design.runs);
  analysis::plot_bands(dir, figure, series);
}

}  // namespace

bool has_segments(const Design& design) {
  return std::any_of(design.cells.begin(), design.cells.end(), [](const Cell& c) {
    return c.config.analysis.window == config::Window::segment;
  });
}

std::vector<EventLatencySummary> cell_latency(const Cell& cell, const CellResults& results) {
  std::vector<EventLatencySummary> out;
  const auto& events = cell.config.scenario.events;
  for (std::size_t i = 0; i < events.size(); ++i) {
    EventLatencySummary s;
    s.event = i, s.t_s = events[i].t_s;
    s.action = action_name(events[i].action), s.object = events[i].object;
    std::vector<std::optional<double>> latency;
    double detected_types = 0;
    for (std::size_t r = 0; r < results.events.size(); ++r) {
      if (!results.complete[r] || !results.events[r] || i >= results.events[r]->size()) continue;
      const analysis::EventRow& row = (*results.events[r])[i];
      ++s.runs;
      s.types_affected = std::max(s.types_affected, row.types_affected);
      latency.push_back(row.latency_s);
      if (row.latency_s) detected_types += static_cast<double>(row.types_detected);
    }
    s.latency = analysis::summarise(latency);
    if (s.latency.n > 0) s.types_detected_mean = detected_types / static_cast<double>(s.latency.n);
    out.push_back(std::move(s));
  }
  return out;
}

std::string latency_table(const Design& design, const StudyResults& results) {
  std::string out;
  for (const auto& f : design.factors) out += csv_field(f.key) + ",";
  out +=
      "event,t_s,action,object,types_affected,runs,detected,latency_mean_s,latency_sd_s,"
      "latency_ci_low_s,latency_ci_high_s,types_detected_mean\n";
  for (std::size_t c = 0; c < design.cells.size(); ++c) {
    std::string levels;
    for (const auto& level : design.cells[c].levels) levels += csv_field(level) + ",";
    for (const EventLatencySummary& e : cell_latency(design.cells[c], results.cells[c])) {
      const analysis::Summary& l = e.latency;
      out += levels + fmt::format("{},{},{},{},{},{},{},{},{},{},{},{}\n", e.event,
                                  format_fixed(e.t_s, 3), e.action, csv_field(e.object),
                                  e.types_affected, e.runs, l.n, seconds(l.mean), seconds(l.sd),
                                  seconds(l.ci ? std::optional(l.ci->lower) : std::nullopt),
                                  seconds(l.ci ? std::optional(l.ci->upper) : std::nullopt),
                                  seconds(e.types_detected_mean));
    }
  }
  return out;
}

std::string latency_section(const Design& design, const StudyResults& results) {
  if (!has_events(design)) return "";
  std::string out =
      "## Detection latency\n\nPer scenario event, the time from the event to the first report "
      "at which some type it changed was classified as its new class (each run's `events.csv`; "
      "`latency.csv`): mean over the runs that detected it and Student-t 95% interval; the runs "
      "that never detected it are counted, not averaged. Latencies are quantised by the report "
      "period (1 s cumulative, `analysis.segment_s` by segments).\n\n"
      "| cell | event | types affected | detected in | latency (s) | types detected |\n"
      "|---|---|---|---|---|---|\n";
  for (std::size_t c = 0; c < design.cells.size(); ++c)
    for (const EventLatencySummary& e : cell_latency(design.cells[c], results.cells[c])) {
      const analysis::Summary& l = e.latency;
      std::string latency = l.mean ? format_fixed(*l.mean, 1) : "-";
      if (l.ci)
        latency +=
            fmt::format(" [{}, {}]", format_fixed(l.ci->lower, 1), format_fixed(l.ci->upper, 1));
      out += fmt::format("| {} | {} | {} | {} of {} runs | {} | {} |\n", design.cells[c].label,
                         event_text(e), e.types_affected, l.n, e.runs, latency,
                         e.types_detected_mean ? format_fixed(*e.types_detected_mean, 1) : "-");
    }
  return out + "\n";
}

std::vector<std::size_t> latency_panels(const Design& design, const StudyResults& results) {
  std::vector<std::size_t> out;
  for (std::size_t c = 0; c < design.cells.size(); ++c)
    for (const EventLatencySummary& e : cell_latency(design.cells[c], results.cells[c]))
      if (e.types_affected > 0 && std::find(out.begin(), out.end(), e.event) == out.end())
        out.push_back(e.event);
  std::sort(out.begin(), out.end());
  return out;
}

void plot_latency_figures(const fs::path& dir, const Design& design, const StudyResults& results) {
  if (has_events(design))
    if (const auto panels = latency_panels(design, results); !panels.empty())
      plot_latency(dir, design, results, panels);
  if (has_segments(design)) plot_segment_figure4(dir, design, results);
}

std::string latency_figures_section(const Design& design, const StudyResults& results) {
  std::string out;
  if (has_events(design) && !latency_panels(design, results).empty())
    out += fmt::format(
        "Detection latency by `{}`, one panel per event that changes the truth (mean over the "
        "runs that detected it, 95% interval):\n\n![detection latency](latency.png)\n\n",
        design.factors[x_factor(design)].key);
  if (has_segments(design))
    out +=
        "Figure 4 by segments: each segment's FP and FN rates held over the segment, the "
        "segment boundaries on the grid, the event times dashed:\n\n"
        "![Figure 4 by segments](figure4_segments.png)\n\n";
  return out;
}

}  // namespace dcabot::experiment
