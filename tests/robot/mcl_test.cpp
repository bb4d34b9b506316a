// Monte Carlo localisation against an analytic pen: its steps by hand, and the
// whole filter on a drifting odometry with exact (noisy) laser scans.
#include "dcabot/robot/mcl.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <vector>

#include "pen_world.hpp"

namespace dcabot::robot {
namespace {

constexpr double kPi = std::numbers::pi;

TEST(LowVarianceSelect, ChoosesEachParticleInProportionToItsWeight) {
  const std::vector<Particle> particles{{{}, 0.5}, {{}, 0.25}, {{}, 0.25}, {{}, 0.0}};
  std::vector<std::size_t> out(4);
  for (double r : {1e-9, 0.1, 0.25}) {  // any offset in (0, 1/4] gives the same counts
    low_variance_select(particles, r, out);
    EXPECT_EQ(out, (std::vector<std::size_t>{0, 0, 1, 2})) << r;
  }
  std::vector<std::size_t> eight(8);
  low_variance_select(particles, 0.06, eight);  // 0.5 x 8 = 4, 2, 2, 0
  EXPECT_EQ(eight, (std::vector<std::size_t>{0, 0, 0, 0, 1, 1, 2, 2}));
}

/// The default pen's map and a likelihood field for `params` (an LMS200 mounted 2 cm ahead).
struct Field {
  explicit Field(const MclParams& params = {})
      : map(test::default_pen(), {}), field(map, params, kLaser) {}
  static constexpr LaserMount kLaser{0.02, 8.0};
  LaserMap map;
  LikelihoodField field;
};

TEST(LikelihoodField, TabulatesTheHitAndRandomTermsOfTheMapDistance) {
  MclParams p;
  p.z_hit = 0.8, p.z_rand = 0.2, p.sigma_hit = 0.1;
  const Field f(p);
  for (const auto& [x, y] : {std::pair{1.5, 1.5}, {2.9, 1.0}, {0.3, 2.7}, {2.0, 0.9}}) {
    const double d = f.map.distance_m(x, y);
    const double expected = std::log(0.8 * std::exp(-d * d / (2 * 0.01)) + 0.2 / 8.0);
    EXPECT_NEAR(f.field.log_p(x, y), expected, 1e-6) << x << ", " << y;
  }
  EXPECT_NEAR(f.field.log_p(-9, -9), std::log(0.8 * std::exp(-4.0 / 0.02) + 0.025), 1e-6);
}

TEST(Mcl, WithoutNoiseParticlesMoveExactlyByTheOdometry) {
  MclParams p;
  p.particles = 3;
  p.alpha1 = p.alpha2 = p.alpha3 = p.alpha4 = 0;
  p.initial_sigma_xy = p.initial_sigma_heading = 0;
  const Field f(p);
  Mcl mcl(f.field, p, Field::kLaser, {1.0, 1.0, 0.0}, Rng(1));
  // Odometry frame rotated 90 deg from the pen's: forward 0.2 m, then a 30 deg left turn.
  mcl.predict({5.0, 5.0, kPi / 2}, {5.0, 5.2, kPi / 2 + kPi / 6});
  for (const Particle& q : mcl.particles()) {
    EXPECT_NEAR(q.pose.x_m, 1.2, 1e-12);
    EXPECT_NEAR(q.pose.y_m, 1.0, 1e-12);
    EXPECT_NEAR(q.pose.heading_rad, kPi / 6, 1e-12);
  }
  mcl.predict({0, 0, 0}, {-0.1, 0, 0});  // backwards, no turn
  EXPECT_NEAR(mcl.particles()[0].pose.x_m, 1.2 - 0.1 * std::cos(kPi / 6), 1e-12);
  EXPECT_NEAR(mcl.particles()[0].pose.heading_rad, kPi / 6, 1e-12);
}

TEST(Mcl, NoiseGrowsWithTheMotion) {
  MclParams p;
  p.particles = 2000;
  p.initial_sigma_xy = p.initial_sigma_heading = 0;
  p.alpha1 = p.alpha2 = p.alpha4 = 0;
  p.alpha3 = 0.01;  // translation variance = 0.01 * trans^2: sd 0.1 * 0.5 m = 5 cm
  const Field f(p);
  Mcl mcl(f.field, p, Field::kLaser, {1.0, 1.5, 0.0}, Rng(2));
  mcl.predict({0, 0, 0}, {0.5, 0, 0});
  double sum = 0, squares = 0;
  for (const Particle& q : mcl.particles()) sum += q.pose.x_m, squares += q.pose.x_m * q.pose.x_m;
  const double n = static_cast<double>(mcl.particles().size()), mean = sum / n;
  EXPECT_NEAR(mean, 1.5, 0.005);
  EXPECT_NEAR(std::sqrt(squares / n - mean * mean), 0.05, 0.005);
}

TEST(Mcl, TheTruePoseOutweighsAShiftedOne) {
  MclParams p;
  p.particles = 2;
  p.initial_sigma_xy = p.initial_sigma_heading = 0;
  const Field f(p);
  const LaserScan scan = test::pen_scan(0, 1.2, 1.4, kPi / 6, 0.02, nullptr);
  Mcl at_truth(f.field, p, Field::kLaser, {1.2, 1.4, 30.0}, Rng(3));
  Mcl shifted(f.field, p, Field::kLaser, {1.3, 1.4, 30.0}, Rng(3));  // 10 cm off
  Mcl turned(f.field, p, Field::kLaser, {1.2, 1.4, 33.0}, Rng(3));   // 3 deg off
  const double truth = at_truth.weigh(scan);
  EXPECT_GT(truth, 100 * shifted.weigh(scan));
  EXPECT_GT(truth, 10 * turned.weigh(scan));
  for (const Particle& q : at_truth.particles()) EXPECT_NEAR(q.weight, 0.5, 1e-12);  // normalised
}

/// A robot driving circles of 0.5 m radius about (1.5, 1.6) at 0.3 m/s, with
/// odometry whose wheels read `scale_error` too far (left) and too short (right).
struct Drive {
  double x{1.5}, y{1.1}, th{0};     // truth
  double ox{1.5}, oy{1.1}, oth{0};  // odometry
  void step(double dt, double scale_error) {
    const double v = 0.3, w = 0.6, half_base = 0.357 / 2;
    const double left = (v - w * half_base) * dt, right = (v + w * half_base) * dt;
    auto integrate = [](double& px, double& py, double& pth, double l, double r) {
      const double d = 0.5 * (l + r), dth = (r - l) / 0.357, mid = pth + 0.5 * dth;
      px += d * std::cos(mid), py += d * std::sin(mid), pth += dth;
    };
    integrate(x, y, th, left, right);
    integrate(ox, oy, oth, left * (1 + scale_error), right * (1 - scale_error));
  }
};

struct Errors {
  double mcl_rmse_m{0}, odom_final_m{0}, mcl_max_m{0};
};

Errors localise(double scale_error, std::uint64_t seed, int cycles,
                std::vector<PoseRad>* estimates = nullptr) {
  const Field f;
  Mcl mcl(f.field, {}, Field::kLaser, {1.5, 1.1, 0.0}, Rng(seed));
  Rng noise(seed + 100);
  Drive d;
  double squares = 0;
  Errors e;
  for (int k = 0; k < cycles; ++k) {  // sense at the current pose, then drive one period
    const LaserScan scan = test::pen_scan(0.1 * k, d.x, d.y, d.th, 0.02, &noise);
    mcl.update(d.ox, d.oy, d.oth, &scan);
    const PoseRad est = mcl.estimate();
    if (estimates) estimates->push_back(est);
    const double err = std::hypot(est.x_m - d.x, est.y_m - d.y);
    squares += err * err;
    e.mcl_max_m = std::max(e.mcl_max_m, err);
    d.step(0.1, scale_error);
  }
  e.mcl_rmse_m = std::sqrt(squares / cycles);
  e.odom_final_m = std::hypot(d.ox - d.x, d.oy - d.y);
  return e;
}

TEST(Mcl, StaysWithinAFewCentimetresWhileTheOdometryDrifts) {
  const Errors e = localise(0.01, 7, 1200);  // 120 s, 1% wheel scale error: 10x the default
  EXPECT_GT(e.odom_final_m, 0.2);            // dead reckoning is lost by then
  EXPECT_LT(e.mcl_rmse_m, 0.02);
  EXPECT_LT(e.mcl_max_m, 0.05);
}

TEST(Mcl, SameSeedSameEstimatesOtherSeedOtherParticles) {
  std::vector<PoseRad> a, b, c;
  localise(0.01, 11, 100, &a);
  localise(0.01, 11, 100, &b);
  localise(0.01, 12, 100, &c);
  ASSERT_EQ(a.size(), b.size());
  bool differs = false;
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].x_m, b[i].x_m);
    EXPECT_EQ(a[i].heading_rad, b[i].heading_rad);
    differs = differs || a[i].x_m != c[i].x_m;
  }
  EXPECT_TRUE(differs);
}

TEST(Mcl, UpdatesOnlyAfterTheRobotMovedOrTurnedEnough) {
  MclParams p;
  p.update_min_d = 0.05;
  p.update_min_a = 0.1;
  const Field f(p);
  Mcl mcl(f.field, p, Field::kLaser, {1.5, 1.5, 0.0}, Rng(5));
  const LaserScan scan = test::pen_scan(0, 1.5, 1.5, 0, 0.02, nullptr);
  mcl.update(0, 0, 0, &scan);     // the baseline
  mcl.update(0.04, 0, 0, &scan);  // 4 cm: not yet
  EXPECT_EQ(mcl.updates(), 0U);
  EXPECT_NEAR(mcl.estimate().x_m, 1.54, 1e-12);  // carried forward by the odometry
  mcl.update(0.06, 0, 0, &scan);                 // 6 cm
  EXPECT_EQ(mcl.updates(), 1U);
  mcl.update(0.06, 0, 0.12, &scan);  // a 0.12 rad turn in place
  EXPECT_EQ(mcl.updates(), 2U);
  mcl.update(0.2, 0, 0.12, nullptr);  // moved, but no scan this cycle
  EXPECT_EQ(mcl.updates(), 2U);
}

}  // namespace
}  // namespace dcabot::robot
