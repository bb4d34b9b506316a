// take_snapshot (what `dcabot sense` writes): pose checks, CSV shape (the
// pictures: tests/draw).
#include <gtest/gtest.h>

#include "analytic.hpp"
#include "dcabot/common/error.hpp"
#include "dcabot/config/load.hpp"
#include "dcabot/sim/sensors.hpp"
#include "dcabot/sim/snapshot.hpp"

namespace dcabot::sim {
namespace {

config::Config shipped(const char* scenario) {
  config::Config c;
  c.scenario = config::load_scenario(std::string(DCABOT_SOURCE_DIR) + "/scenarios/" + scenario);
  c.sensors.noise = false;
  return c;
}

int rows(const std::string& csv) { return int(std::count(csv.begin(), csv.end(), '\n')); }

TEST(Snapshot, RejectsPosesOutsideThePenOrInsideAnObstacle) {
  const config::Config c = shipped("oates2007.yaml");
  EXPECT_THROW(take_snapshot(c, {3.5, 1.0, 0}, 1, false), InputError);
  EXPECT_THROW(take_snapshot(c, {0.9, 2.1, 0}, 1, false), InputError);  // on A
  EXPECT_THROW(take_snapshot(c, {0.1, 1.5, 0}, 1, false), InputError);  // body in the west wall
  try {
    take_snapshot(c, {2.1, 0.95, 0}, 1, false);
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("B"), std::string::npos) << e.what();
  }
}

TEST(Snapshot, WritesOneRowPerBeamAndTransducer) {
  const config::Config c = shipped("oates2007.yaml");
  const Snapshot snap = take_snapshot(c, {1.5, 0.4, 90}, 1, false);
  const std::string laser = laser_csv(snap.laser);
  EXPECT_EQ(rows(laser), 182);
  EXPECT_EQ(laser.substr(0, laser.find('\n', 20) + 1), "angle_deg,range_m\n-90.000,1.5000\n");
  const std::string sonar = sonar_csv(snap.sonar, c.sensors.sonar);
  EXPECT_EQ(rows(sonar), 17);
  EXPECT_EQ(sonar.substr(0, sonar.find('\n')), "index,heading_deg,range_m");
  // Straight ahead the laser crosses the pen to the north wall: 3 - 0.4 - 0.02.
  EXPECT_NEAR(snap.laser.range_m[90], 2.58, 1e-3);
}

TEST(Snapshot, LargePenRangesEqualAnalyticCasts) {
  // The shipped second scenario has a yawed box and cylinders of other sizes.
  const config::Config c = shipped("large_pen.yaml");
  const config::Pose2 pose{1.2, 1.0, 20};
  const Snapshot snap = take_snapshot(c, pose, 1, false);
  const double h = pose.heading_deg * test::kDeg;
  const Eigen::Vector3d origin{pose.x_m + 0.02 * std::cos(h), pose.y_m + 0.02 * std::sin(h), 0.33};
  int hits_crate = 0;
  for (int i = 0; i < 181; ++i) {
    const double a = h + (i - 90) * test::kDeg;
    const double truth = test::cast(c.scenario, origin, {std::cos(a), std::sin(a), 0});
    EXPECT_NEAR(snap.laser.range_m[std::size_t(i)], std::min(truth, 8.0), 1e-3) << "beam " << i;
    if (truth < 1.2) ++hits_crate;
  }
  EXPECT_GT(hits_crate, 5);  // the crate at (2.2, 1.5) is right ahead
}

}  // namespace
}  // namespace dcabot::sim
