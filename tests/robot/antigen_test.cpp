// Antigen ids (300 mm squares x 30 deg segments) and equation 2.
#include "dcabot/robot_io/antigen.hpp"

#include <gtest/gtest.h>

namespace dcabot::robot {
namespace {

const config::AntigenSpec kSpec{};

AntigenCell cell(double x_m, double y_m, double heading_deg) {
  return antigen_cell(kSpec, x_m, y_m, heading_deg);
}

TEST(Antigen, SquareBoundaries) {
  EXPECT_EQ(cell(0.0, 0.0, 0), (AntigenCell{0, 0, 0}));
  EXPECT_EQ(cell(0.2999, 0.2999, 0), (AntigenCell{0, 0, 0}));
  EXPECT_EQ(cell(0.3, 0.0, 0), (AntigenCell{1, 0, 0}));
  EXPECT_EQ(cell(0.0, 0.3, 0), (AntigenCell{0, 1, 0}));
  EXPECT_EQ(cell(0.6, 0.9, 0), (AntigenCell{2, 3, 0}));
  EXPECT_EQ(cell(2.99, 2.99, 0), (AntigenCell{9, 9, 0}));
}

TEST(Antigen, NegativeCoordinatesFloor) {
  EXPECT_EQ(cell(-0.001, 0.1, 0), (AntigenCell{-1, 0, 0}));
  EXPECT_EQ(cell(-0.3, -0.3, 0), (AntigenCell{-1, -1, 0}));
  EXPECT_EQ(cell(-0.3001, -0.61, 0), (AntigenCell{-2, -3, 0}));
}

TEST(Antigen, SegmentBoundariesAndWrap) {
  EXPECT_EQ(cell(0.1, 0.1, 29.999).segment, 0);
  EXPECT_EQ(cell(0.1, 0.1, 30.0).segment, 1);
  EXPECT_EQ(cell(0.1, 0.1, 90.0).segment, 3);
  EXPECT_EQ(cell(0.1, 0.1, 359.9).segment, 11);
  EXPECT_EQ(cell(0.1, 0.1, -0.1).segment, 11);
  EXPECT_EQ(cell(0.1, 0.1, -30.0).segment, 11);
  EXPECT_EQ(cell(0.1, 0.1, -30.001).segment, 10);
  EXPECT_EQ(cell(0.1, 0.1, 360.0).segment, 0);
  EXPECT_EQ(cell(0.1, 0.1, 720.0).segment, 0);
  EXPECT_EQ(cell(0.1, 0.1, 750.0).segment, 1);
}

TEST(Antigen, IdsAreDecimalReadableAndRoundTrip) {
  EXPECT_EQ(antigen_id(kSpec, 0.95, 2.15, 160.0), 10031007005ULL);  // square (3, 7), segment 5
  EXPECT_EQ(antigen_id(kSpec, -0.1, -0.1, 0.0), 9990999000ULL);     // square (-1, -1)
  EXPECT_EQ(antigen_id(kSpec, -0.1, 0.7, 359.0), 9991002011ULL);    // square (-1, 2), segment 11
  for (const AntigenCell c : {AntigenCell{-4, 12, 7}, AntigenCell{3, 7, 5}, AntigenCell{0, -1, 0},
                              AntigenCell{999, -999, 11}, AntigenCell{-999, 999, 0}})
    EXPECT_EQ(decode_antigen(encode_antigen(c)), c);
  // One-to-one: cells a whole sy field apart do not collide (the field is four digits).
  EXPECT_NE(encode_antigen({3, 7, 5}), encode_antigen({4, -993, 5}));
  // Neighbouring squares and segments give different ids.
  EXPECT_NE(antigen_id(kSpec, 0.29, 0.1, 10), antigen_id(kSpec, 0.31, 0.1, 10));
  EXPECT_NE(antigen_id(kSpec, 0.1, 0.1, 29), antigen_id(kSpec, 0.1, 0.1, 31));
}

TEST(Equation2, Extremes) {
  EXPECT_EQ(antigen_copies(0.0, 0.0, 0.3, 45.0), 102);   // still
  EXPECT_EQ(antigen_copies(0.3, 45.0, 0.3, 45.0), 2);    // full speed and full turn
  EXPECT_EQ(antigen_copies(-0.3, -45.0, 0.3, 45.0), 2);  // magnitudes
  EXPECT_EQ(antigen_copies(0.6, 90.0, 0.3, 45.0), 2);    // beyond the maxima: clipped
}

TEST(Equation2, Midpoints) {
  EXPECT_EQ(antigen_copies(0.15, 22.5, 0.3, 45.0), 52);  // 37.5 + 1 + 12.5 + 1
  EXPECT_EQ(antigen_copies(0.3, 0.0, 0.3, 45.0), 27);    // 0 + 1 + 25 + 1
  EXPECT_EQ(antigen_copies(0.0, 45.0, 0.3, 45.0), 77);   // 75 + 1 + 0 + 1
  EXPECT_EQ(antigen_copies(0.06, 9.0, 0.3, 45.0), 82);   // 60 + 1 + 20 + 1
}

}  // namespace
}  // namespace dcabot::robot
