// Sharing MCAV tables: two robots and hand-made presentations; what a robot
// learns after a lost table is the hand-computed difference to the last one it
// applied, and its merged view is its own table plus what it learnt.
#include <gtest/gtest.h>

#include "dcabot/patrol/exchange.hpp"
#include "patrol_helpers.hpp"

namespace dcabot::patrol {
namespace {

using config::Sharing;
using testing::Made;
using testing::patrol_spec;
using testing::presentation;

const std::vector<Position> kNear{{0, 0}, {1, 0}};
const std::vector<Position> kApart{{0, 0}, {9, 0}};

/// Robot 0's and robot 1's presentations, by cycle index at 10 Hz.
Made made_at(int k) {
  Made made(2);
  if (k == 3) made[0] = {presentation(5, 1, 0.5)};
  if (k == 5) made[1] = {presentation(9, 1, 0.25)};
  if (k == 7) made[0] = {presentation(5, 0, -1.25), presentation(9, 1, 2.0)};
  if (k == 15) made[0] = {presentation(9, 0, -0.5)};
  if (k == 24) made[0] = {presentation(5, 1, 1.0)};
  return made;
}

struct Seen {
  std::vector<std::vector<Learnt>> by_cycle[2];  ///< [robot][cycle index]
};

/// 10 Hz cycles from k = 1 to 32 (3.2 s); `far_at(k)`: the robots are apart at cycle k.
template <class FarAt>
Seen run(Exchange& exchange, FarAt far_at) {
  Seen seen;
  for (int k = 1; k <= 32; ++k) {
    exchange.cycle(0.1 * k, far_at(k) ? kApart : kNear, made_at(k));
    for (std::size_t r = 0; r < 2; ++r) seen.by_cycle[r].push_back(exchange.learnt(r));
  }
  return seen;
}

/// Everything robot `r` learnt, cycle by cycle, as (cycle index, learnt) pairs.
std::vector<std::pair<int, Learnt>> flat(const Seen& seen, std::size_t r) {
  std::vector<std::pair<int, Learnt>> out;
  for (std::size_t i = 0; i < seen.by_cycle[r].size(); ++i)
    for (const Learnt& l : seen.by_cycle[r][i]) out.emplace_back(static_cast<int>(i) + 1, l);
  return out;
}

TEST(McavSharing, ALostTableIsMadeUpForByTheNext) {
  Exchange exchange(patrol_spec(Sharing::mcav, 0, 0, 5.0), 2, 1);
  // Apart at t = 1.0 (the first tables go out of range), together after.
  const Seen seen = run(exchange, [](int k) { return k == 10; });
  // At 2.0 robot 0's table is {5: 2 presentations, 1 mature, k 0.5 - 1.25;
  // 9: 2, 1, 2.0 - 0.5}: all of it is new to robot 1 (learnt the cycle after, 2.1).
  // At 3.0 only type 5 changed (one more mature, k + 1.0).
  EXPECT_EQ(flat(seen, 1), (std::vector<std::pair<int, Learnt>>{
                               {21, {0, 5, 1, 1, -0.75}},
                               {21, {0, 9, 1, 1, 1.5}},
                               {31, {0, 5, 1, 0, 1.0}},
                           }));
  // Robot 1's table, {9: 1, 1, 0.25}, arrives at 2.1 and never changes after.
  EXPECT_EQ(flat(seen, 0), (std::vector<std::pair<int, Learnt>>{{21, {1, 9, 1, 0, 0.25}}}));
  // Tables at 1, 2 and 3 s, each to the other robot: robot 0's has 2 types
  // (56 bytes), robot 1's 1 type (36 bytes).
  ASSERT_EQ(exchange.rows().size(), 4u);
  EXPECT_EQ(exchange.rows()[0].counts, (RadioCounts{2, 0, 2, 0, 92}));
  EXPECT_EQ(exchange.rows()[1].counts, (RadioCounts{2, 0, 0, 2, 92}));
  EXPECT_EQ(exchange.rows()[2].counts, (RadioCounts{2, 0, 0, 2, 92}));
  EXPECT_EQ(exchange.rows()[3].counts, RadioCounts{});
  EXPECT_EQ(exchange.totals(), (RadioCounts{6, 0, 2, 4, 276}));
}

TEST(McavSharing, MergedIsOwnPlusLearnt) {
  Exchange exchange(patrol_spec(Sharing::mcav, 0, 0, 5.0), 2, 1);
  run(exchange, [](int k) { return k == 10; });
  dca::McavTable robot0;  // own: 5 (m, s, m), 9 (m, s); learnt: 9 (m, 0.25)
  for (auto [type, context, k] :
       {std::tuple{5, 1, 0.5}, {5, 0, -1.25}, {9, 1, 2.0}, {9, 0, -0.5}, {5, 1, 1.0}, {9, 1, 0.25}})
    robot0.add(static_cast<dca::AntigenType>(type), context, k);
  testing::expect_same_table(exchange.merged(0), robot0);
  dca::McavTable robot1;  // own: 9 (m, 0.25); learnt all of robot 0's
  for (auto [type, context, k] :
       {std::tuple{9, 1, 0.25}, {5, 1, 0.5}, {5, 0, -1.25}, {9, 1, 2.0}, {9, 0, -0.5}, {5, 1, 1.0}})
    robot1.add(static_cast<dca::AntigenType>(type), context, k);
  testing::expect_same_table(exchange.merged(1), robot1);
  EXPECT_EQ(exchange.own(1).entries().size(), 1u);
}

TEST(McavSharing, NoTableArrivesOutOfRange) {
  Exchange exchange(patrol_spec(Sharing::mcav, 0, 0, 5.0), 2, 1);
  const Seen seen = run(exchange, [](int) { return true; });
  EXPECT_TRUE(flat(seen, 0).empty());
  EXPECT_TRUE(flat(seen, 1).empty());
  EXPECT_EQ(exchange.totals().out_of_range, 6u);
  testing::expect_same_table(exchange.merged(1), exchange.own(1));
}

/// A seed whose first two draws lose robot 0's first table and deliver its second:
/// draws go (0 -> 1), (1 -> 0) at each period.
std::uint64_t seed_losing_the_first_table() {
  for (std::uint64_t seed = 1;; ++seed) {
    Rng truth(seed);
    const double first = truth.uniform01();
    truth.uniform01();
    if (first < 0.5 && truth.uniform01() >= 0.5) return seed;
  }
}

TEST(McavSharing, ATableLostToTheDrawIsMadeUpForToo) {
  const std::uint64_t seed = seed_losing_the_first_table();
  Exchange exchange(patrol_spec(Sharing::mcav, 0.5), 2, seed);
  const Seen seen = run(exchange, [](int) { return false; });
  const auto learnt = flat(seen, 1);
  ASSERT_GE(learnt.size(), 2u);
  EXPECT_EQ(learnt[0], (std::pair<int, Learnt>{21, {0, 5, 1, 1, -0.75}}));
  EXPECT_EQ(learnt[1], (std::pair<int, Learnt>{21, {0, 9, 1, 1, 1.5}}));
  Rng truth(seed);
  std::uint64_t lost = 0;
  for (int draw = 0; draw < 6; ++draw) lost += truth.uniform01() < 0.5 ? 1 : 0;
  EXPECT_EQ(exchange.totals().lost, lost);
  EXPECT_EQ(exchange.totals().sent, 6u);
}

TEST(McavSharing, OneTablePerCycleAndNoneBeforeThePeriod) {
  config::PatrolSpec spec = patrol_spec(Sharing::mcav);
  spec.mcav_period_s = 1.0;
  Exchange exchange(spec, 2, 1);
  exchange.cycle(0.5, kNear, Made(2));
  EXPECT_EQ(exchange.totals().sent, 0u) << "before the first period";
  exchange.cycle(3.5, kNear, Made(2));  // a gap past three periods: one table each
  EXPECT_EQ(exchange.totals().sent, 2u);
  exchange.cycle(3.9, kNear, Made(2));
  EXPECT_EQ(exchange.totals().sent, 2u) << "the next at 4 s";
  exchange.cycle(4.0, kNear, Made(2));
  EXPECT_EQ(exchange.totals().sent, 4u);
  EXPECT_EQ(exchange.totals().bytes, 4 * kMcavHeaderBytes) << "empty tables: the header only";
}

}  // namespace
}  // namespace dcabot::patrol
