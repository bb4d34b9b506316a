#include "dcabot/analysis/plot_stats.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <stdexcept>

#include "dcabot/common/files.hpp"
#include "temp_dir.hpp"

namespace dcabot::analysis {
namespace {
namespace fs = std::filesystem;

const Gnuplot kScriptOnly{"true"};  // writes the files, "runs" a program that draws nothing

bool is_png(const fs::path& file) {
  return fs::is_regular_file(file) && read_file(file).rfind("\x89PNG\r\n\x1a\n", 0) == 0;
}

bool contains(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

std::vector<RunSeries> three_runs() {
  auto row = [](double t_s, std::optional<double> fp) {
    FpfnRow r;
    r.t_s = t_s;
    r.fp_rate = fp;
    return r;
  };
  // t = 1: 0.1 0.2 0.3; t = 2: 0.5 0.7 and one undefined; run 2 reports
  // 1.0004 s, the same millisecond as 1 s.
  return {{0, {row(1.0, 0.1), row(2.0, 0.5)}},
          {1, {row(1.0, 0.2), row(2.0, std::nullopt)}},
          {2, {row(1.0004, 0.3), row(2.0, 0.7)}}};
}

TEST(AnalysisPlotStats, BandOverRunsIsTheTIntervalPerTime) {
  const std::vector<BandPoint> band = band_over_runs(three_runs(), &FpfnRow::fp_rate);
  ASSERT_EQ(band.size(), 2U);
  // t = 1: 0.2 +- t_{0.975,2} (4.302653) x 0.1 / sqrt(3).
  EXPECT_DOUBLE_EQ(band[0].x, 1.0);
  EXPECT_NEAR(*band[0].mean, 0.2, 1e-15);
  EXPECT_NEAR(band[0].band->upper, 0.2 + 4.302653 * 0.1 / std::sqrt(3.0), 1e-6);
  // t = 2: 0.6 +- t_{0.975,1} (12.706205) x sqrt(0.02) / sqrt(2) = 0.6 +- 1.2706205.
  EXPECT_NEAR(*band[1].mean, 0.6, 1e-15);
  EXPECT_NEAR(band[1].band->lower, 0.6 - 1.2706205, 1e-6);
  const std::vector<BandSeries> by_median =
      median_band_series(std::vector<MedianSeries>{{30, three_runs()}});
  ASSERT_EQ(by_median.size(), 1U);
  EXPECT_EQ(by_median[0].title, "M30");
  ASSERT_EQ(by_median[0].panels.size(), 2U);  // FP, FN
  EXPECT_EQ(*by_median[0].panels[0][1].mean, *band[1].mean);
  // FN rates are undefined everywhere: no line, no band.
  const std::vector<BandPoint> fn = band_over_runs(three_runs(), &FpfnRow::fn_rate);
  EXPECT_FALSE(fn[0].mean);
  EXPECT_FALSE(fn[0].band);
}

TEST(AnalysisPlotStats, BandsScriptAndData) {
  const auto dir = testing::fresh_dir("plot_bands");
  const std::vector<BandPoint> fp{{1, 0.2, Interval{0.1, 0.3}}, {2, 0.25, std::nullopt}};
  const std::vector<BandPoint> fn{{1, std::nullopt, std::nullopt}, {2, 0.5, Interval{0.4, 0.6}}};
  const std::vector<BandSeries> series{{"cells_100", {fp, fn}}, {"M30", {fn, fp}}};
  BandFigure figure;
  figure.name = "bands";
  figure.title = "FP and FN, 95% bands";
  plot_bands(dir, figure, series, kScriptOnly);
  // Blocks in order series 0 (FP, FN), series 1 (FP, FN), two blank lines after each.
  EXPECT_EQ(read_file(dir / "bands.dat"),
            "# x,mean,lower,upper; index s*2+p: series s, panel p; NaN: undefined\n"
            "1,0.2,0.1,0.3\n2,0.25,NaN,NaN\n\n\n1,NaN,NaN,NaN\n2,0.5,0.4,0.6\n\n\n"
            "1,NaN,NaN,NaN\n2,0.5,0.4,0.6\n\n\n1,0.2,0.1,0.3\n2,0.25,NaN,NaN\n\n\n");
  const std::string gp = read_file(dir / "bands.gp");
  EXPECT_TRUE(contains(gp, "set multiplot layout 1,2 title \"FP and FN, 95% bands\"\n"));
  EXPECT_TRUE(contains(gp, "set yrange [0.000:0.660]\n"));  // 1.1 x the highest upper bound, 0.6
  EXPECT_TRUE(contains(gp, "set xrange [0.000:2.000]\n"));
  EXPECT_TRUE(contains(gp, "\"bands.dat\" index 2 using 1:3:4 with filledcurves lc 2 notitle"));
  EXPECT_TRUE(contains(gp,
                       "\"bands.dat\" index 1 using 1:2 with lines lw 2 lc 1 title "
                       "\"cells\\\\_100\""));
  EXPECT_TRUE(contains(gp, "set ylabel \"false-negative rate\"\nplot "));
  if (gnuplot_available()) {
    plot_bands(dir, figure, series);
    EXPECT_TRUE(is_png(dir / "bands.png"));
  }
}

TEST(AnalysisPlotStats, SegmentStepsHoldEachSegmentsValueWithEventsMarked) {
  // Segments of 30 s ending at 30 and 60: 0.2 [0.1, 0.3] over (0, 30], undefined over (30, 60].
  const std::vector<BandPoint> ends{{30, 0.2, Interval{0.1, 0.3}},
                                    {60, std::nullopt, std::nullopt}};
  const std::vector<BandPoint> steps = segment_steps(ends, 30);
  ASSERT_EQ(steps.size(), 4U);
  EXPECT_EQ(steps[0].x, 0.0);
  EXPECT_EQ(steps[1].x, 30.0);
  EXPECT_EQ(steps[2].x, 30.0);
  EXPECT_EQ(steps[3].x, 60.0);
  EXPECT_EQ(*steps[0].mean, 0.2);
  EXPECT_EQ(steps[0].band->upper, 0.3);
  EXPECT_FALSE(steps[2].mean);
  const auto dir = testing::fresh_dir("plot_steps");
  BandFigure figure;
  figure.name = "steps";
  figure.x_tic = 30;
  figure.marks = {{45, "appear P_1"}};
  const std::vector<BandSeries> series{{"segment", {steps, steps}}};
  plot_bands(dir, figure, series, kScriptOnly);
  EXPECT_EQ(read_file(dir / "steps.dat"),
            "# x,mean,lower,upper; index s*2+p: series s, panel p; NaN: undefined\n"
            "0,0.2,0.1,0.3\n30,0.2,0.1,0.3\n30,NaN,NaN,NaN\n60,NaN,NaN,NaN\n\n\n"
            "0,0.2,0.1,0.3\n30,0.2,0.1,0.3\n30,NaN,NaN,NaN\n60,NaN,NaN,NaN\n\n\n");
  const std::string gp = read_file(dir / "steps.gp");
  EXPECT_TRUE(contains(gp, "set xtics 30\n"));
  EXPECT_TRUE(contains(gp, "set arrow from 45, graph 0 to 45, graph 1 nohead"));
  EXPECT_TRUE(contains(gp, "set label \"appear P\\\\_1\" at 45, graph 0.98"));  // escaped _
  // Without marks or tics the script has neither (a figure of before keeps its bytes).
  figure.marks.clear();
  figure.x_tic.reset();
  plot_bands(dir, figure, series, kScriptOnly);
  EXPECT_FALSE(contains(read_file(dir / "steps.gp"), "arrow"));
  EXPECT_FALSE(contains(read_file(dir / "steps.gp"), "xtics"));
  if (gnuplot_available()) {
    figure.marks = {{45, "appear I"}};
    plot_bands(dir, figure, series);
    EXPECT_TRUE(is_png(dir / "steps.png"));
  }
}

TEST(AnalysisPlotStats, WideIntervalsDoNotSquashTheLines) {
  // Means up to 0.5 (top 0.55 from them); an interval to 6 lifts the top to 1.05 only.
  const auto dir = testing::fresh_dir("plot_range");
  const std::vector<BandPoint> wide{{1, 0.5, Interval{-5.0, 6.0}}, {2, 0.4, Interval{0.3, 0.5}}};
  const std::vector<BandSeries> series{{"M15", {wide, wide}}};
  BandFigure figure;
  figure.name = "wide";
  plot_bands(dir, figure, series, kScriptOnly);
  EXPECT_TRUE(contains(read_file(dir / "wide.gp"), "set yrange [0.000:1.050]\n"));
  figure.y_max = 0.8;
  plot_bands(dir, figure, series, kScriptOnly);
  EXPECT_TRUE(contains(read_file(dir / "wide.gp"), "set yrange [0.000:0.800]\n"));
}

TEST(AnalysisPlotStats, MainEffectScriptAndData) {
  const auto dir = testing::fresh_dir("plot_effect");
  EffectFigure figure;
  figure.name = "effect_dca.migration.median";
  figure.factor = "dca.migration.median";
  figure.levels = {"15", "30", "60"};
  const std::vector<EffectPoint> rising{
      {0.1, Interval{0.05, 0.15}}, {0.2, Interval{0.1, 0.3}}, {0.3, std::nullopt}};
  const std::vector<EffectPoint> gap{
      {0.4, Interval{0.3, 0.5}}, {std::nullopt, std::nullopt}, {0.2, Interval{0.1, 0.3}}};
  const std::vector<EffectSeries> series{{"robot antigen", {rising, gap}},
                                         {"true_pose", {gap, rising}}};
  plot_main_effect(dir, figure, series, kScriptOnly);
  // Two series dodge by -0.05 and +0.05 about each level index.
  const std::string dat = read_file(dir / "effect_dca.migration.median.dat");
  EXPECT_TRUE(contains(dat, "\n-0.05,0.1,0.05,0.15\n0.95,0.2,0.1,0.3\n1.95,0.3,NaN,NaN\n\n\n"));
  EXPECT_TRUE(contains(dat, "\n1.05,NaN,NaN,NaN\n2.05,0.2,0.1,0.3\n\n\n"));
  const std::string gp = read_file(dir / "effect_dca.migration.median.gp");
  EXPECT_TRUE(contains(gp, "set xtics (\"15\" 0, \"30\" 1, \"60\" 2)\n"));
  EXPECT_TRUE(contains(gp, "set xrange [-0.5:2.5]\n"));
  EXPECT_TRUE(contains(gp, "set xlabel \"dca.migration.median\"\n"));
  EXPECT_TRUE(contains(gp, "index 3 using 1:2:3:4 with yerrorbars lc 2 pt 7 notitle"));
  EXPECT_TRUE(contains(gp, "title \"true\\\\_pose\""));
  if (gnuplot_available()) {
    plot_main_effect(dir, figure, series);
    EXPECT_TRUE(is_png(dir / "effect_dca.migration.median.png"));
  }
}

TEST(AnalysisPlotStats, BadFiguresAreRefused) {
  const auto dir = testing::fresh_dir("plot_bad");
  BandFigure bands;
  bands.name = "../escape";
  EXPECT_THROW(plot_bands(dir, bands, {}, kScriptOnly), std::invalid_argument);
  bands.name = "ok";
  const std::vector<BandSeries> one_panel{{"a", {{}}}};
  EXPECT_THROW(plot_bands(dir, bands, one_panel, kScriptOnly), std::invalid_argument);
  EffectFigure effect;
  effect.name = "effect";
  EXPECT_THROW(plot_main_effect(dir, effect, {}, kScriptOnly), std::invalid_argument);  // no level
  effect.levels = {"a", "b"};
  const std::vector<EffectSeries> short_series{{"s", {{EffectPoint{}}, {EffectPoint{}}}}};
  EXPECT_THROW(plot_main_effect(dir, effect, short_series, kScriptOnly), std::invalid_argument);
  EXPECT_FALSE(fs::exists(dir / "effect.gp"));
}

}  // namespace
}  // namespace dcabot::analysis
