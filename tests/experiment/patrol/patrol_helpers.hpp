#pragma once
// Small builders for the patrol tests: specs, presentations, tables compared by value.
#include <gtest/gtest.h>

#include <vector>

#include "dcabot/patrol/exchange.hpp"

namespace dcabot::patrol::testing {

inline config::PatrolSpec patrol_spec(config::Sharing sharing, double loss = 0,
                                      double latency_s = 0, double range_m = 1000) {
  config::PatrolSpec spec;
  spec.sharing = sharing;
  spec.radio.loss = loss;
  spec.radio.latency_s = latency_s;
  spec.radio.range_m = range_m;
  return spec;
}

inline dca::Presentation presentation(dca::AntigenType antigen, int context, double k = 0,
                                      double t_s = 0) {
  dca::Presentation p;
  p.t_s = t_s;
  p.antigen = antigen;
  p.context = context;
  p.k = k;
  return p;
}

using Made = std::vector<std::vector<dca::Presentation>>;

/// Tables equal entry by entry (k sums compared exactly: the tests use k in quarters).
inline void expect_same_table(const dca::McavTable& actual, const dca::McavTable& expected) {
  ASSERT_EQ(actual.entries().size(), expected.entries().size());
  for (const auto& [antigen, entry] : expected.entries()) {
    const dca::McavEntry* got = actual.find(antigen);
    ASSERT_NE(got, nullptr) << "antigen " << antigen;
    EXPECT_EQ(got->presentations, entry.presentations) << "antigen " << antigen;
    EXPECT_EQ(got->mature, entry.mature) << "antigen " << antigen;
    EXPECT_EQ(got->k_sum, entry.k_sum) << "antigen " << antigen;
  }
}

}  // namespace dcabot::patrol::testing
