// MCAV arithmetic, the 0.6 threshold and the CSV text.
#include <gtest/gtest.h>

#include "dcabot/dca/mcav.hpp"
#include "dcabot/dca/replay.hpp"

namespace dcabot::dca {
namespace {

TEST(Mcav, FractionOfMaturePresentations) {
  McavTable table;
  for (int context : {1, 1, 0, 1}) table.add(20, context);     // 3 of 4
  for (int context : {1, 0, 1, 0, 1}) table.add(10, context);  // 3 of 5 = 0.6
  table.add(Presentation{0.0, 0, 30, 0, 0});                   // 0 of 1
  EXPECT_DOUBLE_EQ(table.entries().at(20).mcav(), 0.75);
  EXPECT_EQ(table.entries().at(10).presentations, 5u);
  EXPECT_EQ(table.entries().at(10).mature, 3u);
  EXPECT_DOUBLE_EQ(table.entries().at(10).mcav(), 0.6);
  EXPECT_EQ(table.entries().at(30).mcav(), 0.0);
  EXPECT_EQ(McavEntry{}.mcav(), 0.0);
  EXPECT_TRUE(table.anomalous(20, 0.6));
  EXPECT_FALSE(table.anomalous(10, 0.6)) << "equal to the threshold counts as normal";
  EXPECT_FALSE(table.anomalous(30, 0.6));
  EXPECT_FALSE(table.anomalous(99, 0.6)) << "never presented";
  EXPECT_EQ(count_anomalous(table, 0.6), 1u);
  EXPECT_EQ(count_anomalous(table, 0.5), 2u);
  EXPECT_EQ(mcav_csv(table),
            "antigen,presentations,mature,mcav\n"
            "10,5,3,0.6\n"
            "20,4,3,0.75\n"
            "30,1,0,0\n");
}

TEST(Mcav, PresentationsCsv) {
  const std::vector<Presentation> ps{{0.1, 3, 42, 0, 1}, {12.5, 0, 7, 9, 0}};
  EXPECT_EQ(presentations_csv(ps),
            "t_s,cell,antigen,context\n"
            "0.1,3,42,1\n"
            "12.5,0,7,0\n");
}

}  // namespace
}  // namespace dcabot::dca
