// The radio alone: range before any draw, loss drawn from its own generator in
// sending order, latency, the per-second rows and radio.csv's text.
#include "dcabot/patrol/radio.hpp"

#include <gtest/gtest.h>

#include <filesystem>

#include "dcabot/common/files.hpp"

namespace dcabot::patrol {
namespace {

config::RadioSpec radio_spec(double range_m, double loss, double latency_s = 0) {
  return {range_m, loss, latency_s};
}

TEST(Radio, OutOfRangeCopiesMakeNoDraw) {
  Radio radio(radio_spec(1.0, 0.5), 7);
  Rng truth(7);  // the same generator, drawn by hand for the in-range copies only
  const Position origin{0, 0};
  const Position near{0.6, 0.8};  // exactly 1 m: in range
  const Position far{0.0, 1.01};
  for (int i = 0; i < 40; ++i) {
    EXPECT_EQ(radio.send(0.1, origin, far, 24), Fate::out_of_range);
    const Fate expected = truth.uniform01() < 0.5 ? Fate::lost : Fate::delivered;
    EXPECT_EQ(radio.send(0.1, origin, near, 24), expected) << "copy " << i;
  }
  EXPECT_EQ(radio.totals().sent, 80u);
  EXPECT_EQ(radio.totals().out_of_range, 40u);
  EXPECT_EQ(radio.totals().lost + radio.totals().delivered, 40u);
  EXPECT_GT(radio.totals().lost, 0u);
  EXPECT_GT(radio.totals().delivered, 0u);
  EXPECT_EQ(radio.totals().bytes, 80u * 24u);
}

TEST(Radio, LossOneLosesEveryCopyAndLossZeroNone) {
  Radio all_lost(radio_spec(10, 1.0), 3);
  Radio none_lost(radio_spec(10, 0.0), 3);
  for (int i = 0; i < 100; ++i) {
    EXPECT_EQ(all_lost.send(0, {0, 0}, {1, 1}, 36), Fate::lost);
    EXPECT_EQ(none_lost.send(0, {0, 0}, {1, 1}, 36), Fate::delivered);
  }
  EXPECT_EQ(all_lost.totals(), (RadioCounts{100, 100, 0, 0, 3600}));
  EXPECT_EQ(none_lost.totals(), (RadioCounts{100, 0, 0, 100, 3600}));
}

TEST(Radio, AHigherLossLosesWhatALowerOneLost) {
  // One draw per in-range copy whatever the loss: the two radios see the same draws.
  Radio low(radio_spec(10, 0.3), 11);
  Radio high(radio_spec(10, 0.6), 11);
  for (int i = 0; i < 200; ++i) {
    const Fate at_low = low.send(0, {0, 0}, {1, 0}, 24);
    const Fate at_high = high.send(0, {0, 0}, {1, 0}, 24);
    if (at_low == Fate::lost) {
      EXPECT_EQ(at_high, Fate::lost) << "copy " << i;
    }
  }
  EXPECT_LT(low.totals().lost, high.totals().lost);
}

TEST(Radio, LatencyMovesTheDueTime) {
  EXPECT_DOUBLE_EQ(Radio(radio_spec(10, 0, 0.25), 1).due_s(1.0), 1.25 - kTimeSlack_s);
  EXPECT_DOUBLE_EQ(Radio(radio_spec(10, 0, 0), 1).due_s(2.0), 2.0 - kTimeSlack_s);
}

TEST(Radio, RowsHoldTheCopiesSentInEachSecond) {
  Radio radio(radio_spec(1.0, 0), 5);
  radio.send(0.0, {0, 0}, {0.5, 0}, 24);       // t <= 0: the first row
  radio.send(0.5, {0, 0}, {5, 0}, 24);         // out of range
  radio.send(10 * 0.1, {0, 0}, {0.5, 0}, 56);  // 1.0000000000000000: still second 1
  radio.send(11 * 0.1, {0, 0}, {0.5, 0}, 24);  // 1.1: second 2
  radio.send(30 * 0.1, {0, 0}, {0.5, 0}, 36);  // 3.0000000000000004: second 3
  radio.cover(3.2);                            // second 4, nothing sent
  ASSERT_EQ(radio.rows().size(), 4u);
  EXPECT_EQ(radio.rows()[0], (RadioRow{1, {3, 0, 1, 2, 104}}));
  EXPECT_EQ(radio.rows()[1], (RadioRow{2, {1, 0, 0, 1, 24}}));
  EXPECT_EQ(radio.rows()[2], (RadioRow{3, {1, 0, 0, 1, 36}}));
  EXPECT_EQ(radio.rows()[3], (RadioRow{4, {}}));
  EXPECT_EQ(radio_csv(radio.rows()),
            "t_s,sent,lost,out_of_range,delivered,bytes\n"
            "1,3,0,1,2,104\n"
            "2,1,0,0,1,24\n"
            "3,1,0,0,1,36\n"
            "4,0,0,0,0,0\n");
  EXPECT_EQ(radio.totals(), (RadioCounts{5, 0, 1, 4, 164}));
}

TEST(Radio, WritesRadioCsvWhole) {
  const auto dir = std::filesystem::temp_directory_path() / "dcabot_radio_csv_test";
  std::filesystem::remove_all(dir);
  const std::vector<RadioRow> rows{{1, {2, 1, 0, 1, 48}}};
  write_radio_csv(dir / "radio.csv", rows);
  EXPECT_EQ(read_file(dir / "radio.csv"),
            "t_s,sent,lost,out_of_range,delivered,bytes\n1,2,1,0,1,48\n");
  EXPECT_FALSE(std::filesystem::exists(dir / "radio.csv.tmp"));
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace dcabot::patrol
