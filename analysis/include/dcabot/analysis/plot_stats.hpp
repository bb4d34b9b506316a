#pragma once
// Figures of studies, in the style of Figure 4 (pngcairo, one panel per rate
// side by side, FP left and FN right by default):
//  - plot_bands: a line per series over x (time) with a shaded band (a 95%
//    interval) between its lower and upper bounds;
//  - plot_main_effect: a rate per level of one factor, a point with error bars
//    per level and a line through the points, one line per series.
// Each writes dir/name.gp and dir/name.dat beside dir/name.png; the script
// reads the data by its relative name, so it can be edited and rerun by hand.
// Every title and label is drawn as written (gnuplot_label).
#include <filesystem>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "dcabot/analysis/aggregate.hpp"
#include "dcabot/analysis/plot.hpp"
#include "dcabot/analysis/stats.hpp"

namespace dcabot::analysis {

/// One x of a band series.
struct BandPoint {
  double x{0};                   ///< e.g. report time, s
  std::optional<double> mean;    ///< the line; a gap where undefined
  std::optional<Interval> band;  ///< the shaded band; a gap where undefined
};

struct BandSeries {
  std::string title;  ///< key entry ("M30", "cells=100")
  /// One point list per panel, in the figure's panel order, x increasing.
  std::vector<std::vector<BandPoint>> panels;
};

/// A vertical dashed line across every panel (an event's time), labelled at its top.
struct VerticalMark {
  double x{0};
  std::string label;
};

struct BandFigure {
  std::string name{"figure4_bands"};  ///< file stem: letters, digits, . _ - + only
  std::string title;                  ///< above the panels
  std::string x_label{"time (s)"};
  /// One per panel, left to right.
  std::vector<std::string> y_labels{"false-positive rate", "false-negative rate"};
  double y_min{0};
  /// Default: 1.1 x the largest mean or upper bound, at least 0.05 (as Figure 4),
  /// but upper bounds raise it to 1.05 at most: rates' intervals beyond are clipped.
  std::optional<double> y_max;
  std::vector<VerticalMark> marks;  ///< none: the script is the one without marks
  std::optional<double> x_tic;      ///< tic (and grid) spacing on x; none: gnuplot's choice
};

/// A band sampled at the ends of segments of `segment_s` (a segment's value
/// holds over the whole segment) as steps: each point becomes two, at its
/// segment's start (x - segment_s) and end, so plot_bands draws flat lines and
/// flat bands per segment with a vertical jump at each boundary.
std::vector<BandPoint> segment_steps(std::span<const BandPoint> ends, double segment_s);

/// std::invalid_argument when the name is not a plain file stem or a series
/// has not one point list per panel; std::runtime_error when gnuplot fails.
void plot_bands(const std::filesystem::path& dir, const BandFigure& figure,
                std::span<const BandSeries> series, const Gnuplot& gnuplot = {});

/// At each report time of the runs (times matched to the millisecond, as
/// fpfn_by_median.csv), the mean and t interval at `level` over the runs whose
/// rate is defined there: `rate` is &FpfnRow::fp_rate or &FpfnRow::fn_rate.
/// The band is undefined where fewer than two runs define the rate.
std::vector<BandPoint> band_over_runs(std::span<const RunSeries> runs,
                                      std::optional<double> FpfnRow::*rate, double level = 0.95);

/// Figure 4 with bands: per median a series titled "M30" whose panels are the
/// FP and the FN rate band_over_runs, for plot_bands' default two panels.
std::vector<BandSeries> median_band_series(std::span<const MedianSeries> medians,
                                           double level = 0.95);

/// One level of a main-effect series.
struct EffectPoint {
  std::optional<double> mean;  ///< the point; left out where undefined
  std::optional<Interval> ci;  ///< its error bar; left out where undefined
};

struct EffectSeries {
  std::string title;  ///< key entry
  /// One list per panel, each with one point per level of the figure.
  std::vector<std::vector<EffectPoint>> panels;
};

struct EffectFigure {
  std::string name;                 ///< file stem: letters, digits, . _ - + only
  std::string title;                ///< above the panels
  std::string factor;               ///< x axis label, e.g. "dca.migration.median"
  std::vector<std::string> levels;  ///< x tick labels, left to right
  std::vector<std::string> y_labels{"final false-positive rate", "final false-negative rate"};
  double y_min{0};
  std::optional<double> y_max;  ///< default as BandFigure
};

/// Series are drawn side by side at each level (dodged by a fraction of the
/// level spacing) so their error bars do not overlap. std::invalid_argument
/// when the name is not a plain file stem, there is no level, or a series has
/// not one list per panel and one point per level.
void plot_main_effect(const std::filesystem::path& dir, const EffectFigure& figure,
                      std::span<const EffectSeries> series, const Gnuplot& gnuplot = {});

}  // namespace dcabot::analysis
