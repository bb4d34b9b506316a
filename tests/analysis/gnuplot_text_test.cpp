// Issue 24, class 1: no text of a user's files reaches gnuplot as script.
// gnuplot_string is checked against hand-written literals, then gnuplot itself
// draws figures whose every label holds each printable ASCII character and a
// backquoted command: no command runs and each figure is still drawn.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "dcabot/analysis/plot.hpp"
#include "dcabot/analysis/plot_stats.hpp"
#include "dcabot/analysis/theory.hpp"
#include "dcabot/common/files.hpp"
#include "scenarios.hpp"
#include "temp_dir.hpp"

namespace dcabot::analysis {
namespace {
namespace fs = std::filesystem;

bool is_png(const fs::path& file) {
  return fs::is_regular_file(file) && read_file(file).rfind("\x89PNG\r\n\x1a\n", 0) == 0;
}

// Every printable ASCII character, then commands gnuplot would run if it read
// the text as script: backquotes, a macro, a pipe, and a backquote after a backslash.
std::string hostile_text(const fs::path& marker) {
  std::string text;
  for (char c = ' '; c <= '~'; ++c) text += c;
  const std::string touch = "touch " + marker.string();
  return text + " `" + touch + "` \\`" + touch + "` @x \"; system('" + touch + "') #";
}

TEST(GnuplotText, BackquoteIsItsOctalCode) {
  // gnuplot's scanner runs `...` inside "..." even after an escaped backslash.
  EXPECT_EQ(gnuplot_label("A`id`"), R"("A\140id\140")");
  EXPECT_EQ(gnuplot_label("\\`id`"), R"("\\\\\140id\140")");
  EXPECT_EQ(gnuplot_file_name("a`b"), R"("a\140b")");
  EXPECT_EQ(gnuplot_string("`", GnuplotText::tic_label), R"("\140")");
}

TEST(GnuplotText, QuotesBackslashesAndControlBytes) {
  EXPECT_EQ(gnuplot_label("say \"hi\""), R"("say \"hi\"")");
  EXPECT_EQ(gnuplot_label("two\nlines"), R"("two\nlines")");
  EXPECT_EQ(gnuplot_label(std::string("tab\tcr\r\x7f")), R"("tab\011cr\015\177")");
  EXPECT_EQ(gnuplot_label(std::string("n\0ul", 4)), R"("nul")");  // a NUL draws nothing
  EXPECT_EQ(gnuplot_label("caf\xc3\xa9"), "\"caf\xc3\xa9\"");     // UTF-8 as written
  // A file name is not enhanced text: one backslash stays one.
  EXPECT_EQ(gnuplot_file_name(R"(a\b_c)"), R"("a\\b_c")");
  EXPECT_THROW(gnuplot_file_name(std::string("a\0b", 3)), std::invalid_argument);
}

TEST(GnuplotText, EnhancedTextAndFormats) {
  EXPECT_EQ(gnuplot_label("a_b^c@d&e~f{g}h%i$j'k#l"), R"("a\\_b\\^c\\@d\\&e\\~f\\{g\\}h%i$j'k#l")");
  // An explicit tic label is a format: % doubled, or "%s" is "Bad format character".
  EXPECT_EQ(gnuplot_string("50%_%s", GnuplotText::tic_label), R"("50%%\\_%%s")");
  EXPECT_EQ(gnuplot_string("50%", GnuplotText::file_name), R"("50%")");
}

TEST(GnuplotText, FileNamesGnuplotWouldReadAsSpecial) {
  EXPECT_EQ(gnuplot_file_name("M030/run0/trajectory.csv"), R"("M030/run0/trajectory.csv")");
  EXPECT_EQ(gnuplot_file_name("/abs/x.dat"), R"("/abs/x.dat")");
  EXPECT_EQ(gnuplot_file_name(".hidden"), R"(".hidden")");
  EXPECT_EQ(gnuplot_file_name("<touch x"), R"("./<touch x")");  // not a pipe
  EXPECT_EQ(gnuplot_file_name("-"), R"("./-")");                // not the terminal
  EXPECT_EQ(gnuplot_file_name("+"), R"("./+")");                // not the pseudo-file
  EXPECT_EQ(gnuplot_file_name("$data"), R"("./$data")");        // not a data block
  EXPECT_EQ(gnuplot_file_name(""), R"("./")");
}

TEST(GnuplotText, GnuplotRunsNoCommandFromAnyLabel) {
  if (!gnuplot_available()) GTEST_SKIP() << "gnuplot not installed";
  const auto dir = testing::fresh_dir("gnuplot_hostile");
  const fs::path marker = dir / "PWNED";
  const std::string text = hostile_text(marker);

  // truth.png: the scenario's name in the title, a cylinder's name in a label.
  config::ScenarioSpec scenario = testing::oates2007();
  scenario.name = text;
  scenario.cylinders[0].name = text;
  config::AnalysisSpec coarse;
  coarse.truth_grid_mm = 150.0;
  coarse.truth_heading_step_deg = 30.0;
  const config::AntigenSpec antigen;
  plot_truth(dir, scenario, antigen, compute_theory(scenario, antigen, coarse));
  EXPECT_TRUE(is_png(dir / "truth.png"));

  // A study's figures: a factor's name and levels in the title, axes, tics and key.
  const std::vector<BandPoint> points{{0, 0.1, Interval{0, 0.2}}, {1, 0.2, std::nullopt}};
  BandFigure bands;
  bands.name = "bands_1e+3";  // a study's file_text keeps '+': a level 1e+3 was "not plain"
  bands.title = text;
  bands.x_label = text;
  bands.y_labels = {text};
  plot_bands(dir, bands, std::vector<BandSeries>{{text, {points}}});
  EXPECT_TRUE(is_png(dir / "bands_1e+3.png"));
  EffectFigure effect;
  effect.name = "effect";
  effect.title = effect.factor = text;
  effect.levels = {text, "%s%n`" + marker.string() + "`"};
  effect.y_labels = {text};
  const std::vector<EffectPoint> two{{0.1, Interval{0, 0.2}}, {0.3, std::nullopt}};
  plot_main_effect(dir, effect, std::vector<EffectSeries>{{text, {two}}});
  EXPECT_TRUE(is_png(dir / "effect.png"));

  EXPECT_FALSE(fs::exists(marker)) << "gnuplot ran a command from a label";
}

// Issue 24, class 10: SIGINT while gnuplot draws left an empty PNG under its final name.
TEST(GnuplotFigure, AnInterruptedFigureLeavesNoEmptyPng) {
  const auto dir = testing::fresh_dir("gnuplot_interrupted");
  // A stand-in for gnuplot that starts the output it is told to and is then interrupted.
  const fs::path fake = dir / "interrupted-gnuplot";
  write_file_atomic(fake,
                    "#!/bin/sh\nout=$(sed -n \"s/^set output '\\(.*\\)'$/\\1/p\" \"$1\")\n"
                    ": > \"$out\"\nkill -INT $$\n");
  fs::permissions(fake, fs::perms::owner_all);
  write_file_atomic(dir / "fig.png", "the previous figure");
  const std::string script = "set terminal pngcairo\nset output 'fig.png'\nplot x\n";
  EXPECT_THROW(draw_figure(dir, "fig", script, Gnuplot{fake.string()}), std::runtime_error);
  EXPECT_EQ(read_file(dir / "fig.png"), "the previous figure");  // not emptied
  EXPECT_FALSE(fs::exists(dir / "fig.png.tmp"));
  EXPECT_FALSE(fs::exists(dir / "fig.gp.run.tmp"));
  EXPECT_EQ(read_file(dir / "fig.gp"), script);  // the script a user reruns names fig.png
  if (gnuplot_available()) {
    draw_figure(dir, "fig", script);
    EXPECT_TRUE(is_png(dir / "fig.png"));
    EXPECT_FALSE(fs::exists(dir / "fig.png.tmp"));
  }
  EXPECT_THROW(draw_figure(dir, "fig", "plot x\n", Gnuplot{"true"}), std::logic_error);
}

}  // namespace
}  // namespace dcabot::analysis
