// Sharing presentations: hand-computed message flows (range, loss drawn by hand
// in the canonical order, latency), the merged view, and repeatability.
#include "dcabot/patrol/exchange.hpp"

#include <gtest/gtest.h>

#include <stdexcept>

#include "patrol_helpers.hpp"

namespace dcabot::patrol {
namespace {

using config::Sharing;
using testing::Made;
using testing::patrol_spec;
using testing::presentation;

const std::vector<Position> kTogether{{0, 0}, {1, 0}, {0, 1}};

TEST(Exchange, ARobotOutOfRangeReceivesNothing) {
  Exchange exchange(patrol_spec(Sharing::presentations, 0, 0, 5.0), 3, 1);
  const std::vector<Position> apart{{0, 0}, {3, 4}, {10, 0}};  // 0-1: 5 m (in range); 2: far
  exchange.cycle(0.1, apart,
                 Made{{presentation(4, 1, 0.5), presentation(6, 0)}, {}, {presentation(8, 1)}});
  for (std::size_t r = 0; r < 3; ++r) EXPECT_TRUE(exchange.learnt(r).empty()) << "same cycle";
  exchange.cycle(0.2, apart, Made(3));
  EXPECT_TRUE(exchange.learnt(0).empty()) << "robot 2's presentation never arrives";
  EXPECT_EQ(exchange.learnt(1), (std::vector<Learnt>{{0, 4, 1, 0, 0.5}, {0, 6, 0, 1, 0}}));
  EXPECT_TRUE(exchange.learnt(2).empty());
  // 0 -> 1 twice (delivered), 0 -> 2 twice and 2 -> 0, 2 -> 1 (out of range).
  EXPECT_EQ(exchange.totals(), (RadioCounts{6, 0, 4, 2, 6 * kPresentationBytes}));
  EXPECT_EQ(exchange.merged(2).entries().size(), 1u);
  EXPECT_EQ(exchange.merged(1).entries().size(), 2u);
}

/// Three robots over ten cycles: robot r makes (cycle + r) % 3 presentations.
Made made_at(int cycle) {
  Made made(3);
  for (std::size_t r = 0; r < 3; ++r)
    for (int i = 0; i < (cycle + static_cast<int>(r)) % 3; ++i)
      made[r].push_back(presentation(static_cast<dca::AntigenType>(10 * r + i), i % 2,
                                     0.25 * (i + 1) - 0.5, 0.1 * cycle));
  return made;
}

TEST(Exchange, LossOneEqualsSharingNone) {
  Exchange lossy(patrol_spec(Sharing::presentations, 1.0), 3, 9);
  Exchange alone(patrol_spec(Sharing::none), 3, 9);
  for (int k = 1; k <= 10; ++k) {
    lossy.cycle(0.1 * k, kTogether, made_at(k));
    alone.cycle(0.1 * k, kTogether, made_at(k));
    for (std::size_t r = 0; r < 3; ++r) {
      EXPECT_TRUE(lossy.learnt(r).empty());
      EXPECT_TRUE(alone.learnt(r).empty());
    }
  }
  for (std::size_t r = 0; r < 3; ++r) {
    testing::expect_same_table(lossy.merged(r), alone.merged(r));
    testing::expect_same_table(alone.merged(r), alone.own(r));
  }
  EXPECT_GT(lossy.totals().sent, 0u);
  EXPECT_EQ(lossy.totals().lost, lossy.totals().sent);
  EXPECT_EQ(lossy.totals().delivered, 0u);
  EXPECT_EQ(alone.totals(), RadioCounts{});
}

TEST(Exchange, LossHalfFollowsTheGeneratorDrawnByHand) {
  const std::uint64_t seed = derive_seed(42, "radio");
  Exchange exchange(patrol_spec(Sharing::presentations, 0.5), 3, seed);
  Rng truth(seed);
  std::vector<dca::McavTable> expected_merged(3);
  std::vector<std::vector<Learnt>> in_flight(3);  // what each recipient gets next cycle
  std::uint64_t lost = 0;
  std::uint64_t sent = 0;
  for (int k = 1; k <= 10; ++k) {
    const Made made = made_at(k);
    exchange.cycle(0.1 * k, kTogether, made);
    for (std::size_t r = 0; r < 3; ++r) {
      EXPECT_EQ(exchange.learnt(r), in_flight[r]) << "robot " << r << " at cycle " << k;
      for (const Learnt& l : in_flight[r])
        expected_merged[r].add(l.antigen, l.mature ? 1 : 0, l.k_sum);
      for (const dca::Presentation& p : made[r]) expected_merged[r].add(p);
      in_flight[r].clear();
    }
    // Canonical order: sender, recipient, presentation.
    for (std::size_t from = 0; from < 3; ++from)
      for (std::size_t to = 0; to < 3; ++to)
        for (const dca::Presentation& p : made[from]) {
          if (to == from) continue;
          ++sent;
          if (truth.uniform01() < 0.5) {
            ++lost;
          } else {
            const std::uint64_t mature = p.context == 1 ? 1 : 0;
            in_flight[to].push_back({from, p.antigen, mature, 1 - mature, p.k});
          }
        }
  }
  EXPECT_EQ(exchange.totals().sent, sent);
  EXPECT_EQ(exchange.totals().lost, lost);
  EXPECT_EQ(exchange.totals().delivered, sent - lost);
  EXPECT_GT(lost, 0u);
  EXPECT_LT(lost, sent);
  for (std::size_t r = 0; r < 3; ++r)
    testing::expect_same_table(exchange.merged(r), expected_merged[r]);
}

/// The first cycle (its index) at which robot 1 learns robot 0's presentation
/// made at cycle `sent`, cycles at k / rate_hz (or, `summed`, a sum of 1 / rate_hz).
int learnt_at(double rate_hz, double latency_s, int sent, bool summed = false) {
  Exchange exchange(patrol_spec(Sharing::presentations, 0, latency_s), 2, 1);
  const std::vector<Position> positions{{0, 0}, {1, 0}};
  double sum_s = 0;
  for (int k = 0; k <= 5 * static_cast<int>(rate_hz); ++k, sum_s += 1 / rate_hz) {
    Made made(2);
    if (k == sent) made[0].push_back(presentation(3, 1));
    exchange.cycle(summed ? sum_s : k / rate_hz, positions, made);
    if (!exchange.learnt(1).empty()) return k;
  }
  return -1;
}

TEST(Exchange, LatencyDelaysToTheFirstCycleAfterIt) {
  EXPECT_EQ(learnt_at(10, 0.25, 10), 13) << "sent at 1.0 s, learnt at 1.3 s";
  EXPECT_EQ(learnt_at(20, 0.25, 20), 25) << "sent at 1.0 s, learnt at 1.25 s";
  EXPECT_EQ(learnt_at(10, 0.0, 10), 11) << "no latency: the next cycle, never the same";
  EXPECT_EQ(learnt_at(10, 0.2, 4, true), 6)
      << "sent at 0.4, due at 0.6000000000000001: the cycle at 0.6 (summed) is within 1e-9";
}

TEST(Exchange, SameInputsGiveTheSameOutputs) {
  auto run = [](Sharing sharing) {
    config::PatrolSpec spec = patrol_spec(sharing, 0.3, 0.2, 2.0);
    spec.mcav_period_s = 0.5;
    Exchange exchange(spec, 3, derive_seed(7, "radio"));
    std::vector<std::vector<Learnt>> learnt;
    for (int k = 1; k <= 40; ++k) {
      const double t_s = 0.1 * k;
      const std::vector<Position> moving{{0, 0}, {0.1 * k, 0}, {0, 3.0 - 0.1 * k}};
      exchange.cycle(t_s, moving, made_at(k));
      for (std::size_t r = 0; r < 3; ++r) learnt.push_back(exchange.learnt(r));
    }
    return std::pair{learnt, radio_csv(exchange.rows())};
  };
  for (Sharing sharing : {Sharing::presentations, Sharing::mcav}) {
    const auto first = run(sharing);
    const auto second = run(sharing);
    EXPECT_EQ(first.first, second.first);
    EXPECT_EQ(first.second, second.second);
    EXPECT_NE(first.second.find("\n4,"), std::string::npos) << first.second;
  }
}

TEST(Exchange, RefusesInputsOfTheWrongShape) {
  Exchange exchange(patrol_spec(Sharing::presentations), 2, 1);
  EXPECT_THROW(exchange.cycle(0.1, kTogether, Made(2)), std::invalid_argument);
  EXPECT_THROW(exchange.cycle(0.1, {{0, 0}, {1, 0}}, Made(3)), std::invalid_argument);
  exchange.cycle(0.2, {{0, 0}, {1, 0}}, Made(2));
  EXPECT_THROW(exchange.cycle(0.1, {{0, 0}, {1, 0}}, Made(2)), std::invalid_argument);
}

}  // namespace
}  // namespace dcabot::patrol
