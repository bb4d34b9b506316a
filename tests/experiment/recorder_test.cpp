// The recorder's report clock: MCAV snapshots about once a second of cycle time.
#include "recorder.hpp"

#include <gtest/gtest.h>

#include <vector>

namespace dcabot::experiment {
namespace {

std::vector<double> due_times(ReportClock clock, const std::vector<double>& times) {
  std::vector<double> due;
  for (double t : times)
    if (clock.tick(t)) due.push_back(t);
  return due;
}

TEST(ReportClock, FirstReportOnePeriodAfterTheFirstCycleThenOnTheGrid) {
  std::vector<double> times;
  for (int k = 0; k < 60; ++k) times.push_back(0.1 * k);  // 0.0 .. 5.9 s at 10 Hz
  const auto due = due_times(ReportClock(1.0), times);
  ASSERT_EQ(due.size(), 5U);  // 1.0, 2.0, ..., 5.0 (0.1 * k is not exact: >= the grid point)
  for (std::size_t i = 0; i < due.size(); ++i) EXPECT_NEAR(due[i], 1.0 + i, 0.1 + 1e-9);
}

TEST(ReportClock, SparseCyclesSkipWholePeriodsAndStayOnTheGrid) {
  // Grid 1.5, 2.5, 3.5, 4.5: due at 3.2 (1.5 and 2.5 skipped), 3.6 (3.5) and 4.5 (4.5 itself).
  const auto due = due_times(ReportClock(1.0), {0.5, 3.2, 3.6, 4.5});
  EXPECT_EQ(due, (std::vector<double>{3.2, 3.6, 4.5}));
}

TEST(ReportClock, RejectsANonPositivePeriod) {
  EXPECT_THROW(ReportClock(0.0), std::invalid_argument);
  EXPECT_THROW(ReportClock(-1.0), std::invalid_argument);
}

}  // namespace
}  // namespace dcabot::experiment
