#include "dcabot/analysis/theory.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "dcabot/common/error.hpp"
#include "dcabot/robot_io/antigen.hpp"
#include "scenarios.hpp"

namespace dcabot::analysis {
namespace {

const config::AntigenSpec kAntigen{};    // 300 mm x 30 deg
const config::AnalysisSpec kAnalysis{};  // +-22 deg, 1200 mm, 30 mm, 3 deg

double mcav_of(const std::vector<TheoreticalEntry>& square, int segment) {
  return square.at(static_cast<std::size_t>(segment)).mcav;
}

// Square (2, 5) is x 0.6..0.9, y 1.5..1.8: A at (0.9, 2.1) lies 45..90 deg
// from every position in it, at most 0.67 m away, and no wall is nearer than
// 1.2 m in directions 15..135 deg. With a +-45 deg field every heading of
// segment 2 (60..90) sees it: MCAV exactly 1. With the paper's +-22 deg only
// the poses near the square's corner (0.6, 1.8) turned past ~75 deg miss it:
// near 1.
TEST(AnalysisTruth, SquareFacingAIsAnomalous) {
  const World2d world = make_world(testing::oates2007());
  config::AnalysisSpec wide;
  wide.truth_fov_half_deg = 45.0;
  EXPECT_DOUBLE_EQ(mcav_of(theory_for_square(world, 2, 5, kAntigen, wide), 2), 1.0);
  const auto square = theory_for_square(world, 2, 5, kAntigen, kAnalysis);
  ASSERT_EQ(square.size(), 12u);
  EXPECT_GT(mcav_of(square, 2), 0.95);
  EXPECT_LT(mcav_of(square, 2), 1.0);
  EXPECT_EQ(square[2].anomalous, 1);
  EXPECT_EQ(square[2].antigen, robot::encode_antigen({2, 5, 2}));
  EXPECT_EQ(square[2].poses, 100 * 10);
  // Facing away (segment 8: 240..270 deg, towards the south wall): never A.
  EXPECT_DOUBLE_EQ(mcav_of(square, 8), 0.0);
}

// Square (5, 2) is x 1.5..1.8, y 0.6..0.9: B at (2.1, 0.9) lies 0..45 deg from
// it (the mirror image of the case above). B is not anomalous: 0. With the
// roles swapped (B anomalous, A not) the mirrored poses give the same MCAV as
// the square facing A.
TEST(AnalysisTruth, SquareFacingBIsNormalUnlessBIsTheAnomaly) {
  auto scenario = testing::oates2007();
  auto square = theory_for_square(make_world(scenario), 5, 2, kAntigen, kAnalysis);
  EXPECT_DOUBLE_EQ(mcav_of(square, 0), 0.0);
  EXPECT_EQ(square[0].anomalous, 0);
  scenario.cylinders[0].anomalous = false;
  scenario.cylinders[1].anomalous = true;
  square = theory_for_square(make_world(scenario), 5, 2, kAntigen, kAnalysis);
  const auto facing_a =
      theory_for_square(make_world(testing::oates2007()), 2, 5, kAntigen, kAnalysis);
  EXPECT_GT(mcav_of(square, 0), 0.95);
  EXPECT_DOUBLE_EQ(mcav_of(square, 0), mcav_of(facing_a, 2));
}

// Square (0, 7) (x 0..0.3, y 2.1..2.4) facing the west wall (segment 6: 180..210
// deg): the wall is within 0.3 m, A is behind. Square (5, 5) in open space
// facing east (segment 0): only the east wall ahead.
TEST(AnalysisTruth, WallAndOpenSpaceAreNormal) {
  const World2d world = make_world(testing::oates2007());
  EXPECT_DOUBLE_EQ(mcav_of(theory_for_square(world, 0, 7, kAntigen, kAnalysis), 6), 0.0);
  EXPECT_DOUBLE_EQ(mcav_of(theory_for_square(world, 5, 5, kAntigen, kAnalysis), 0), 0.0);
}

// Hand-made: an anomalous wall-like box (rotated 90 deg) whose near face is the
// line x = 1.35; field +-45 deg so every heading of segments 11 and 0 contains
// the ray straight at it. The nearest point is at 1.35 - x, in range (1.2 m)
// iff x >= 0.15: 5 of the 10 sample columns (x = 0.015 .. 0.285). MCAV 0.5.
config::ScenarioSpec half_in_range() {
  config::ScenarioSpec s;
  config::BoxSpec box;
  box.x_m = 1.45;
  box.y_m = 0.0;
  box.size_x_m = 10.0;
  box.size_y_m = 0.2;
  box.yaw_deg = 90.0;
  box.anomalous = true;
  s.boxes.push_back(box);
  s.min_x_m = -5;
  s.min_y_m = -5;
  s.max_x_m = 5;
  s.max_y_m = 5;
  return s;
}

TEST(AnalysisTruth, HalfTheSquareHasTheAnomalyInRange) {
  config::AnalysisSpec analysis;
  analysis.truth_fov_half_deg = 45.0;
  const auto square = theory_for_square(make_world(half_in_range()), 0, 0, kAntigen, analysis);
  ASSERT_EQ(square.size(), 12u);
  EXPECT_DOUBLE_EQ(mcav_of(square, 0), 0.5);
  EXPECT_DOUBLE_EQ(mcav_of(square, 11), 0.5);
  EXPECT_EQ(square[0].anomalous, 0);  // 0.5 is not above 0.6
  // Headings 90..270 deg: the face is at least 1.065 / cos(46.5 deg) = 1.55 m away.
  for (int s = 3; s <= 8; ++s) {
    EXPECT_DOUBLE_EQ(mcav_of(square, s), 0.0) << "segment " << s;
  }
}

TEST(AnalysisTruth, NearerNormalObjectHidesTheAnomaly) {
  auto scenario = half_in_range();
  config::WallSpec screen;
  screen.x0_m = 1.0;
  screen.y0_m = -5.0;
  screen.x1_m = 1.0;
  screen.y1_m = 5.0;
  scenario.walls.push_back(screen);
  config::AnalysisSpec analysis;
  analysis.truth_fov_half_deg = 45.0;
  const auto square = theory_for_square(make_world(scenario), 0, 0, kAntigen, analysis);
  EXPECT_DOUBLE_EQ(mcav_of(square, 0), 0.0);
}

TEST(AnalysisTruth, DefaultTableCoversThePenAndOnlyNearA) {
  const TheoreticalModel table = compute_theory(testing::oates2007(), kAntigen, kAnalysis);
  const TheoreticalModel again = compute_theory(testing::oates2007(), kAntigen, kAnalysis);
  ASSERT_EQ(table.entries.size(), 10u * 10u * 12u);
  int anomalous = 0;
  for (std::size_t i = 0; i < table.entries.size(); ++i) {
    const auto& e = table.entries[i];
    if (i > 0) {
      EXPECT_LT(table.entries[i - 1].antigen, e.antigen);
    }
    if (e.anomalous == 0) continue;
    ++anomalous;
    // Some pose of the square is within 1.2 m of A's surface.
    const double cx = (e.square_x + 0.5) * 0.3, cy = (e.square_y + 0.5) * 0.3;
    EXPECT_LT(std::hypot(cx - 0.9, cy - 2.1), 1.2 + 0.1 + 0.3 * std::sqrt(0.5));
  }
  EXPECT_GT(anomalous, 0);
  ASSERT_NE(table.find(robot::encode_antigen({2, 5, 2})), nullptr);
  EXPECT_EQ(table.find(robot::encode_antigen({2, 5, 2}))->anomalous, 1);
  EXPECT_EQ(table.find(robot::encode_antigen({10, 5, 2})), nullptr);  // outside the pen
  // Same inputs, same bytes; and the CSV reads back to the same table.
  const std::string csv = theory_csv(table);
  EXPECT_EQ(csv, theory_csv(again));
  EXPECT_EQ(theory_csv(parse_theory_csv(csv, "truth.csv")), csv);
  EXPECT_EQ(csv.substr(0, csv.find('\n')), "antigen,square_x,square_y,segment,mcav,class");
}

// A second pen: 2.4 x 1.65 m, an anomalous rotated box at (1.8, 0.9). Square
// (4, 2) (x 1.2..1.5, y 0.6..0.9) sees it at 0..45 deg, within every field of
// segment 0 for most headings. The top row of squares (y 1.5..1.8) is half outside the pen: only
// its 5 lower sample rows are poses.
TEST(AnalysisTruth, WorksForAnotherPen) {
  auto scenario = testing::pen(2.4, 1.65);
  config::BoxSpec box;
  box.x_m = 1.8;
  box.y_m = 0.9;
  box.yaw_deg = 30.0;
  box.anomalous = true;
  scenario.boxes.push_back(box);
  scenario.cylinders.push_back(testing::cylinder("tall", 0.6, 1.2, 0.6, false));
  const TheoreticalModel table = compute_theory(scenario, kAntigen, kAnalysis);
  EXPECT_EQ(table.entries.size(), 8u * 6u * 12u);
  const TheoreticalEntry* facing = table.find(robot::encode_antigen({4, 2, 0}));
  ASSERT_NE(facing, nullptr);
  EXPECT_GT(facing->mcav, 0.95);
  EXPECT_EQ(facing->anomalous, 1);
  const TheoreticalEntry* top = table.find(robot::encode_antigen({0, 5, 0}));
  ASSERT_NE(top, nullptr);
  EXPECT_EQ(top->poses, 5 * 10 * 10);
  // The tall cylinder is not anomalous: facing it from square (1, 3) (x 0.3..0.6,
  // y 0.9..1.2; it is at 0..90 deg) segment 1 gives nothing.
  EXPECT_DOUBLE_EQ(table.find(robot::encode_antigen({1, 3, 1}))->mcav, 0.0);
}

// Every field's nearest hit found ray by ray, the first of equal ones deciding,
// against the table's block-wise search: same MCAV to the bit, for fields of
// fewer rays than one heading step (0.2, 1 deg), of a few steps and the paper's.
double brute_mcav(const World2d& world, int square_x, int square_y, int segment,
                  const config::AnalysisSpec& analysis) {
  const int segments = 12,
            per_segment = static_cast<int>(std::lround(30.0 / analysis.truth_heading_step_deg));
  const double heading_step = 30.0 / per_segment;
  const int per_heading = static_cast<int>(std::ceil(heading_step / 0.5 - 1e-9));
  const double step = heading_step / per_heading, first = 0.5 * heading_step;
  const int rays = segments * per_segment * per_heading;
  const int half = static_cast<int>(std::floor(analysis.truth_fov_half_deg / step + 1e-9));
  const double range_m = analysis.truth_range_mm / 1000.0;
  int poses = 0, hits = 0;
  for (int ix = 0; ix < 10; ++ix) {
    for (int iy = 0; iy < 10; ++iy) {
      const double x = (square_x + (ix + 0.5) / 10) * 0.3, y = (square_y + (iy + 0.5) / 10) * 0.3;
      if (blocked(world, x, y)) continue;
      for (int h = segment * per_segment; h < (segment + 1) * per_segment; ++h) {
        ++poses;
        double nearest = std::numeric_limits<double>::infinity();
        bool anomalous = false;
        for (int r = h * per_heading - half; r <= h * per_heading + half; ++r) {
          const double deg = first + ((r % rays + rays) % rays) * step;
          const auto hit = cast_ray(world, x, y, std::cos(deg * M_PI / 180),
                                    std::sin(deg * M_PI / 180), range_m);
          if (hit && hit->distance_m < nearest) {
            nearest = hit->distance_m;
            anomalous = hit->anomalous;
          }
        }
        hits += anomalous ? 1 : 0;
      }
    }
  }
  return static_cast<double>(hits) / poses;
}

TEST(AnalysisTruth, FieldSearchEqualsRayByRay) {
  const World2d world = make_world(testing::oates2007());
  for (double half_deg : {0.2, 1.0, 2.9, 22.0}) {
    for (double heading_step_deg : {3.0, 2.0}) {
      config::AnalysisSpec analysis;
      analysis.truth_fov_half_deg = half_deg;
      analysis.truth_heading_step_deg = heading_step_deg;
      for (const auto& [sx, sy] : {std::pair{2, 5}, std::pair{1, 1}, std::pair{6, 2}}) {
        const auto square = theory_for_square(world, sx, sy, kAntigen, analysis);
        ASSERT_EQ(square.size(), 12u);
        for (int segment = 0; segment < 12; ++segment) {
          EXPECT_EQ(mcav_of(square, segment), brute_mcav(world, sx, sy, segment, analysis))
              << half_deg << ' ' << heading_step_deg << ' ' << sx << ' ' << sy << ' ' << segment;
        }
      }
    }
  }
}

// Rays are cast only within the angle each shape spans: a box turned by 30 deg
// (anomalous, so a missed ray would show) and one by -100 deg, both near A.
TEST(AnalysisTruth, FieldSearchEqualsRayByRayAroundTurnedBoxes) {
  config::ScenarioSpec scenario = testing::oates2007();
  scenario.boxes.push_back({"crate", 1.3, 1.4, 0.4, 0.25, 0.3, 30.0, {}, true});
  scenario.boxes.push_back({"board", 0.5, 2.6, 0.5, 0.05, 0.3, -100.0, {}, false});
  const World2d world = make_world(scenario);
  const config::AnalysisSpec analysis;
  for (const auto& [sx, sy] :
       {std::pair{3, 4}, std::pair{4, 4}, std::pair{2, 7}, std::pair{5, 3}}) {
    const auto square = theory_for_square(world, sx, sy, kAntigen, analysis);
    ASSERT_EQ(square.size(), 12u);
    for (int segment = 0; segment < 12; ++segment) {
      EXPECT_EQ(mcav_of(square, segment), brute_mcav(world, sx, sy, segment, analysis))
          << sx << ' ' << sy << ' ' << segment;
    }
  }
}

TEST(AnalysisTruth, ReaderRejectsBadRows) {
  const std::string header = "antigen,square_x,square_y,segment,mcav,class\n";
  const std::string id0 = std::to_string(robot::encode_antigen({0, 0, 0}));
  const std::string id1 = std::to_string(robot::encode_antigen({0, 0, 1}));
  EXPECT_THROW(parse_theory_csv("antigen,mcav\n", "t.csv"), InputError);
  EXPECT_THROW(parse_theory_csv(header + id0 + ",0,0,0,0.5\n", "t.csv"), InputError);
  EXPECT_THROW(parse_theory_csv(header + id1 + ",0,0,0,0.5,0\n", "t.csv"), InputError);
  EXPECT_THROW(parse_theory_csv(header + id0 + ",0,0,0,x,0\n", "t.csv"), InputError);
  EXPECT_EQ(parse_theory_csv(header + id0 + ",0,0,0,0.5,0\n", "t.csv").entries.size(), 1u);
  try {
    parse_theory_csv(header + id0 + ",0,0,0,0.5,0\n" + id1 + ",0,0,1,0.5,2\n", "t.csv");
    FAIL() << "class 2 accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("t.csv:3"), std::string::npos) << e.what();
  }
}

// The loader's bound on the model's work holds in compute_theory itself, so
// a scenario read on its own (truth --scenario) cannot skip it: a 100 m pen
// at the default 30 mm grid is 334^2 squares x 10^2 positions.
TEST(AnalysisTruth, TheBoundOnSampledPositionsHoldsInTheModelBuilder) {
  const auto big = testing::pen(100, 100);
  try {
    compute_theory(big, kAntigen, kAnalysis);
    ADD_FAILURE() << "built";
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(),
                 "analysis.truth_grid_mm: the theoretical model would sample 11155600 positions "
                 "(at most 1000000): choose a coarser grid");
  }
  // At a 300 mm grid (one position a square) the same pen is within the bound ...
  config::AnalysisSpec coarse;
  coarse.truth_grid_mm = 300;
  EXPECT_FALSE(config::theory_problem(big, kAntigen, coarse));
  // ... and just over the bound in positions is refused: 101 x 101 squares x 10^2.
  EXPECT_THROW(compute_theory(testing::pen(30.3, 30.3), kAntigen, kAnalysis), InputError);
  EXPECT_FALSE(config::theory_problem(testing::pen(30.0, 30.0), kAntigen, kAnalysis));
}

}  // namespace
}  // namespace dcabot::analysis
