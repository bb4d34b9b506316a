// The sonar cone against closed-form casts, and what makes the paper work:
// the cone hears the short cylinder A that the laser plane misses.
#include <gtest/gtest.h>

#include "analytic.hpp"
#include "dcabot/sim/sensors.hpp"

namespace dcabot::sim {
namespace {

using test::kDeg;

Eigen::Vector3d yawed(const Eigen::Vector3d& v, double yaw_rad) {
  return {std::cos(yaw_rad) * v.x() - std::sin(yaw_rad) * v.y(),
          std::sin(yaw_rad) * v.x() + std::cos(yaw_rad) * v.y(), v.z()};
}

/// Nearest analytic echo over the cone, clipped as the sonar clips.
double analytic_sonar(const config::ScenarioSpec& s, const config::SonarSpec& spec,
                      const SonarRing& ring, const config::Pose2& pose, int index) {
  const auto& t = spec.transducers[std::size_t(index)];
  const double h = pose.heading_deg * kDeg;
  const Eigen::Vector3d origin{pose.x_m + std::cos(h) * t.x_m - std::sin(h) * t.y_m,
                               pose.y_m + std::sin(h) * t.x_m + std::cos(h) * t.y_m, spec.height_m};
  double best = test::kNoHit;
  for (const auto& ray : ring.cone()) {
    best = std::min(best, test::cast(s, origin, yawed(ray, h + t.heading_deg * kDeg)));
  }
  return std::clamp(best, spec.range_min_m, spec.range_max_m);
}

TEST(Sonar, ConeHasCentrePlusRingsReachingTheHalfAngle) {
  const config::SonarSpec spec;
  const SonarRing ring(spec);
  ASSERT_EQ(ring.cone().size(), std::size_t(1 + spec.cone_rings * spec.rays_per_ring));
  double widest = 0, lowest = 0;
  for (const auto& ray : ring.cone()) {
    EXPECT_NEAR(ray.norm(), 1.0, 1e-12);
    widest = std::max(widest, std::acos(ray.x()));
    lowest = std::min(lowest, ray.z());
  }
  EXPECT_NEAR(widest, spec.cone_deg / 2 * kDeg, 1e-9);
  EXPECT_NEAR(lowest, -std::sin(spec.cone_deg / 2 * kDeg), 1e-9);
}

class SonarTest : public ::testing::TestWithParam<config::Pose2> {};

TEST_P(SonarTest, EveryTransducerEqualsTheAnalyticConeWithinOneMillimetre) {
  const config::ScenarioSpec scenario = test::oates_pen();
  const config::SonarSpec spec;
  const SonarRing ring(spec);
  World world(scenario, {}, 100.0, GetParam());
  for (int i = 0; i < ring.count(); ++i) {
    EXPECT_NEAR(ring.fire(world, i, nullptr), analytic_sonar(scenario, spec, ring, GetParam(), i),
                1e-3)
        << "transducer " << i;
  }
}

INSTANTIATE_TEST_SUITE_P(Poses, SonarTest,
                         ::testing::Values(config::Pose2{1.5, 0.4, 90}, config::Pose2{1.5, 1.5, 0},
                                           config::Pose2{0.45, 2.1, 0},
                                           config::Pose2{2.1, 1.5, -90},
                                           config::Pose2{2.5, 2.4, 160}));

TEST(Sonar, HearsCylinderAThatTheLaserMisses) {
  const config::ScenarioSpec scenario = test::oates_pen();
  const config::SonarSpec spec;
  const SonarRing ring(spec);
  World world(scenario, {}, 100.0, {0.45, 2.1, 0});
  const auto laser = scan_laser(world, {}, 0.0, nullptr);
  EXPECT_GT(laser.range_m[90], 2.0f);  // the east wall, over A
  // Transducer 3 at (0.616, 2.127), axis 10 deg left: A's surface is ~0.19 m away.
  const double to_a_m = std::hypot(0.9 - 0.616, 2.1 - 2.127) - 0.10;
  EXPECT_NEAR(ring.fire(world, 3, nullptr), to_a_m, 0.01);
  EXPECT_NEAR(ring.fire(world, 4, nullptr), std::hypot(0.9 - 0.616, 2.1 - 2.073) - 0.10, 0.01);
}

TEST(Sonar, LowerRaysHearAnObjectBelowTheTransducerPlane) {
  config::ScenarioSpec scenario = test::oates_pen();
  scenario.cylinders = {{"low", 1.5 + 0.166 + 0.6, 1.5, 0.05, 0.12, {}, false}};
  const config::SonarSpec spec;
  const SonarRing ring(spec);
  World world(scenario, {}, 100.0, {1.5, 1.5, 0});
  const double range_m = ring.fire(world, 3, nullptr);
  EXPECT_LT(range_m, 0.7);  // far below the 1.2 m to the east wall
  EXPECT_NEAR(range_m, analytic_sonar(scenario, spec, ring, {1.5, 1.5, 0}, 3), 1e-3);
  // The laser plane, at 0.33 m, sees the wall.
  EXPECT_NEAR(scan_laser(world, {}, 0.0, nullptr).range_m[90], 3.0 - 1.52, 1e-3);
}

TEST(Sonar, NoiseIsSeededAndClipped) {
  const config::ScenarioSpec scenario = test::oates_pen();
  const SonarRing ring(config::SonarSpec{});
  World world(scenario, {}, 100.0, {1.5, 1.5, 0});
  Rng a(derive_seed(3, "sonar")), b(derive_seed(3, "sonar"));
  const double exact = ring.fire(world, 3, nullptr);
  double sum2 = 0;
  for (int k = 0; k < 400; ++k) {
    const double x = ring.fire(world, 3, &a);
    EXPECT_EQ(x, ring.fire(world, 3, &b));
    sum2 += (x - exact) * (x - exact);
  }
  EXPECT_NEAR(std::sqrt(sum2 / 400), 0.01, 0.0015);
}

}  // namespace
}  // namespace dcabot::sim
