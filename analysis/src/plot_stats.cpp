// plot_bands, band_over_runs and plot_main_effect (plot_stats.hpp).
#include "dcabot/analysis/plot_stats.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <map>
#include <stdexcept>

#include "dcabot/common/files.hpp"

namespace dcabot::analysis {
namespace {

constexpr int kPanelWidthPx = 600;

void check_name(const std::string& name) {
  const bool plain = !name.empty() && name != "." && name != ".." &&
                     std::all_of(name.begin(), name.end(), [](char c) {
                       return std::isalnum(static_cast<unsigned char>(c)) || c == '.' || c == '_' ||
                              c == '-' || c == '+';  // as a study's file_text keeps it
                     });
  if (!plain) throw std::invalid_argument("figure name '" + name + "' is not a plain file stem");
}

// A .dat field: undefined values as NaN, which breaks lines and bands in gnuplot.
std::string field(std::optional<double> v) {
  return v && std::isfinite(*v) ? format_double(*v) : std::string("NaN");
}

// The largest finite means and upper bounds, and the x span, for the default ranges.
struct Span {
  double max_mean{0}, max_upper{0};
  double min_x{0}, max_x{0};
  bool any_x{false};
  void add_y(std::optional<double> mean, const std::optional<Interval>& bounds) {
    if (mean && std::isfinite(*mean)) max_mean = std::max(max_mean, *mean);
    if (bounds && std::isfinite(bounds->upper)) max_upper = std::max(max_upper, bounds->upper);
  }
  // 1.1 x the highest mean or bound, at least 0.05; bounds lift it to 1.05 at most, so
  // a t interval of a rate over 3 runs (early: 0.5 +- 6) does not squash the lines.
  double top() const {
    const double means = std::max(0.05, 1.1 * max_mean);
    return std::max(means, std::min(1.1 * max_upper, std::max(1.05, means)));
  }
  void add_x(double x) {
    min_x = any_x ? std::min(min_x, x) : x;
    max_x = any_x ? std::max(max_x, x) : x;
    any_x = true;
  }
};

// One `x,mean,lower,upper` row of a .dat file; the y values widen `span`.
std::string row(double x, std::optional<double> mean, const std::optional<Interval>& bounds,
                Span& span) {
  span.add_y(mean, bounds);
  const std::string lower_upper =
      bounds ? field(bounds->lower) + ',' + field(bounds->upper) : std::string("NaN,NaN");
  return format_double(x) + ',' + field(mean) + ',' + lower_upper + '\n';
}

// Terminal, output, multiplot and the y range shared by both kinds of figure.
std::string preamble(const std::string& name, const std::string& what, const std::string& title,
                     std::size_t panels, double y_min, std::optional<double> y_max,
                     const Span& span) {
  const double top = y_max ? *y_max : span.top();
  std::string gp = "# " + what + ": gnuplot " + name + ".gp (data: " + name + ".dat)\n";
  gp += "set datafile separator ','\nset terminal pngcairo size " +
        std::to_string(kPanelWidthPx * std::max<std::size_t>(1, panels)) +
        ",500 font 'Sans,10'\nset output '" + name + ".png'\n";
  gp += "set multiplot layout 1," + std::to_string(std::max<std::size_t>(1, panels)) + " title " +
        gnuplot_label(title) + "\n";
  gp += "set yrange [" + format_fixed(y_min, 3) + ":" +
        format_fixed(std::max(top, y_min + 1e-3), 3) + "]\nset grid\nset key top left\n";
  return gp;
}

std::string data_ref(const std::string& name, std::size_t index) {
  return gnuplot_file_name(name + ".dat") + " index " + std::to_string(index);
}

// The x tics and the marks' lines and labels of a band figure ("" when it has neither).
std::string marks_script(const BandFigure& figure) {
  std::string gp;
  if (figure.x_tic && *figure.x_tic > 0) gp += "set xtics " + format_double(*figure.x_tic) + "\n";
  for (const VerticalMark& m : figure.marks) {
    const std::string x = format_double(m.x);
    gp += "set arrow from " + x + ", graph 0 to " + x +
          ", graph 1 nohead dashtype 2 lw 1.5 lc rgb 'gray30' front\n";
    gp += "set label " + gnuplot_label(m.label) + " at " + x +
          ", graph 0.98 rotate by 90 right offset -0.8,0 font ',8' front\n";
  }
  return gp;
}

}  // namespace

std::vector<BandPoint> segment_steps(std::span<const BandPoint> ends, double segment_s) {
  std::vector<BandPoint> out;
  out.reserve(2 * ends.size());
  for (const BandPoint& p : ends) {
    out.push_back({p.x - segment_s, p.mean, p.band});
    out.push_back(p);
  }
  return out;
}

void plot_bands(const std::filesystem::path& dir, const BandFigure& figure,
                std::span<const BandSeries> series, const Gnuplot& gnuplot) {
  check_name(figure.name);
  const std::size_t panels = figure.y_labels.size();
  std::string dat = "# x,mean,lower,upper; index s*" + std::to_string(panels) +
                    "+p: series s, panel p; NaN: undefined\n";
  Span span;
  for (const auto& s : series) {
    if (s.panels.size() != panels) {
      throw std::invalid_argument("band series '" + s.title + "' has " +
                                  std::to_string(s.panels.size()) + " panels, the figure " +
                                  std::to_string(panels));
    }
    for (const auto& points : s.panels) {
      for (const auto& p : points) {
        dat += row(p.x, p.mean, p.band, span);
        span.add_x(p.x);
      }
      dat += "\n\n";
    }
  }
  std::string gp = preamble(figure.name, "lines with shaded bands", figure.title, panels,
                            figure.y_min, figure.y_max, span);
  const double x_lo = std::min(0.0, span.min_x);
  gp += "set xlabel " + gnuplot_label(figure.x_label) + "\nset xrange [" + format_fixed(x_lo, 3) +
        ":" + format_fixed(std::max(span.max_x, x_lo + 1.0), 3) + "]\n";
  gp += "set style fill transparent solid 0.2 noborder\n";
  gp += marks_script(figure);
  for (std::size_t p = 0; p < panels; ++p) {
    gp += "set ylabel " + gnuplot_label(figure.y_labels[p]) + "\nplot ";
    std::string bands, lines;
    for (std::size_t s = 0; s < series.size(); ++s) {
      const std::string ref = data_ref(figure.name, s * panels + p);
      const std::string colour = " lc " + std::to_string(s + 1);
      bands += ref + " using 1:3:4 with filledcurves" + colour + " notitle, \\\n     ";
      lines += (s ? ", \\\n     " : "") + ref + " using 1:2 with lines lw 2" + colour + " title " +
               gnuplot_label(series[s].title);
    }
    gp += series.empty() ? "NaN notitle\n" : bands + lines + "\n";
  }
  gp += "unset multiplot\n";
  write_file_atomic(dir / (figure.name + ".dat"), dat);
  draw_figure(dir, figure.name, gp, gnuplot);
}

std::vector<BandPoint> band_over_runs(std::span<const RunSeries> runs,
                                      std::optional<double> FpfnRow::*rate, double level) {
  std::map<long long, std::vector<std::optional<double>>> by_time;  // ms -> each run's rate
  for (const auto& run : runs) {
    for (const auto& row : run.rows) by_time[std::llround(row.t_s * 1000.0)].push_back(row.*rate);
  }
  std::vector<BandPoint> out;
  for (const auto& [key_ms, values] : by_time) {
    const Summary s = summarise(values, level);
    out.push_back({static_cast<double>(key_ms) / 1000.0, s.mean, s.ci});
  }
  return out;
}

std::vector<BandSeries> median_band_series(std::span<const MedianSeries> medians, double level) {
  std::vector<BandSeries> out;
  for (const auto& m : medians) {
    out.push_back({"M" + std::to_string(m.median),
                   {band_over_runs(m.runs, &FpfnRow::fp_rate, level),
                    band_over_runs(m.runs, &FpfnRow::fn_rate, level)}});
  }
  return out;
}

void plot_main_effect(const std::filesystem::path& dir, const EffectFigure& figure,
                      std::span<const EffectSeries> series, const Gnuplot& gnuplot) {
  check_name(figure.name);
  if (figure.levels.empty()) throw std::invalid_argument("main effect plot without levels");
  const std::size_t panels = figure.y_labels.size();
  const std::size_t levels = figure.levels.size();
  // Series s sits at level + (s - (S - 1) / 2) * step, within +-0.2 of the level.
  const double step =
      series.size() > 1 ? std::min(0.1, 0.4 / static_cast<double>(series.size() - 1)) : 0;
  std::string dat = "# x,mean,lower,upper (x: level index + dodge); index s*" +
                    std::to_string(panels) + "+p: series s, panel p; NaN: undefined\n";
  Span span;
  for (std::size_t s = 0; s < series.size(); ++s) {
    if (series[s].panels.size() != panels) {
      throw std::invalid_argument("effect series '" + series[s].title + "' has " +
                                  std::to_string(series[s].panels.size()) + " panels, the figure " +
                                  std::to_string(panels));
    }
    const double dodge =
        (static_cast<double>(s) - 0.5 * static_cast<double>(series.size() - 1)) * step;
    for (const auto& points : series[s].panels) {
      if (points.size() != levels) {
        throw std::invalid_argument("effect series '" + series[s].title + "' has " +
                                    std::to_string(points.size()) + " points for " +
                                    std::to_string(levels) + " levels");
      }
      for (std::size_t l = 0; l < levels; ++l) {
        const auto& p = points[l];
        dat += row(static_cast<double>(l) + dodge, p.mean, p.ci, span);
      }
      dat += "\n\n";
    }
  }
  std::string gp =
      preamble(figure.name, "main effect", figure.title, panels, figure.y_min, figure.y_max, span);
  gp += "set xlabel " + gnuplot_label(figure.factor) +
        "\nset xrange [-0.5:" + format_double(static_cast<double>(levels) - 0.5) + "]\nset xtics (";
  for (std::size_t l = 0; l < levels; ++l) {
    gp += (l ? ", " : "") + gnuplot_string(figure.levels[l], GnuplotText::tic_label) + " " +
          std::to_string(l);
  }
  gp += ")\nset bars small\n";
  for (std::size_t p = 0; p < panels; ++p) {
    gp += "set ylabel " + gnuplot_label(figure.y_labels[p]) + "\nplot ";
    for (std::size_t s = 0; s < series.size(); ++s) {
      const std::string ref = data_ref(figure.name, s * panels + p);
      const std::string colour = " lc " + std::to_string(s + 1);
      gp += (s ? ", \\\n     " : "") + ref + " using 1:2:3:4 with yerrorbars" + colour +
            " pt 7 notitle, \\\n     " + ref + " using 1:2 with linespoints lw 2 pt 7" + colour +
            " title " + gnuplot_label(series[s].title);
    }
    gp += series.empty() ? "NaN notitle\n" : "\n";
  }
  gp += "unset multiplot\n";
  write_file_atomic(dir / (figure.name + ".dat"), dat);
  draw_figure(dir, figure.name, gp, gnuplot);
}

}  // namespace dcabot::analysis
