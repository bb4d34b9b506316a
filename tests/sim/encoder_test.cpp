// The encoder error model: exact ticks with noise off; with noise on, the
// drawn scale errors and the per-step slip have the configured spread.
#include <gtest/gtest.h>

#include <numbers>
#include <vector>

#include "dcabot/sim/sensors.hpp"

namespace dcabot::sim {
namespace {

double sample_sd(const std::vector<double>& xs, double* mean_out = nullptr) {
  double sum = 0, sum2 = 0;
  for (double x : xs) sum += x;
  const double mean = sum / double(xs.size());
  for (double x : xs) sum2 += (x - mean) * (x - mean);
  if (mean_out) *mean_out = mean;
  return std::sqrt(sum2 / double(xs.size() - 1));
}

TEST(Encoders, NoiseOffCountsTheCommandedTravelExactly) {
  const config::BodySpec body;
  Encoders enc(body, {}, std::nullopt);
  for (int i = 0; i < 500; ++i) enc.advance(0.003, -0.001);
  const double per_m = body.ticks_per_rev / (std::numbers::pi * body.wheel_diameter_m);
  const auto r = enc.reading(5.0);
  EXPECT_EQ(r.left_ticks, static_cast<std::int64_t>(std::floor(1.5 * per_m)));
  EXPECT_EQ(r.right_ticks, static_cast<std::int64_t>(std::floor(-0.5 * per_m)));
  EXPECT_EQ(r.stamp_s, 5.0);
  EXPECT_EQ(enc.left_scale(), 1.0);
}

TEST(Encoders, ScaleErrorsDrawnPerRunHaveTheConfiguredSigma) {
  const config::EncoderSpec spec{0.01, 0.05};
  std::vector<double> errors;
  for (std::uint64_t seed = 0; seed < 600; ++seed) {
    Encoders enc({}, spec, Rng(derive_seed(seed, "encoders")));
    errors.push_back(enc.left_scale() - 1.0);
    errors.push_back(enc.right_scale() - 1.0);
  }
  double mean = 0;
  const double sd = sample_sd(errors, &mean);
  EXPECT_NEAR(sd, spec.scale_error_sigma, 0.08 * spec.scale_error_sigma);
  EXPECT_NEAR(mean, 0.0, 4 * spec.scale_error_sigma / std::sqrt(double(errors.size())));
}

TEST(Encoders, SlipSpreadsEachStepsIncrementAroundTheScaledTravel) {
  const config::EncoderSpec spec{0.01, 0.05};
  Encoders enc({}, spec, Rng(derive_seed(11, "encoders")));
  std::vector<double> left, right;
  auto last = enc.reading(0);
  for (int i = 0; i < 4000; ++i) {
    enc.advance(1.0, 1.0);  // large steps: tick rounding is negligible
    const auto now = enc.reading(0);
    left.push_back(double(now.left_ticks - last.left_ticks) / enc.ticks_per_m() / enc.left_scale());
    right.push_back(double(now.right_ticks - last.right_ticks) / enc.ticks_per_m() /
                    enc.right_scale());
    last = now;
  }
  for (const auto* xs : {&left, &right}) {
    double mean = 0;
    const double sd = sample_sd(*xs, &mean);
    EXPECT_NEAR(sd, spec.slip_sigma, 0.05 * spec.slip_sigma);
    EXPECT_NEAR(mean, 1.0, 4 * spec.slip_sigma / std::sqrt(4000.0));
  }
}

TEST(Encoders, LongRunDriftFollowsTheScaleError) {
  const config::EncoderSpec spec{0.01, 0.05};
  Encoders enc({}, spec, Rng(derive_seed(5, "encoders")));
  for (int i = 0; i < 60000; ++i) enc.advance(0.003, 0.003);  // 180 m at 100 Hz
  const double left_m = double(enc.reading(0).left_ticks) / enc.ticks_per_m();
  // Slip averages out (0.05 / sqrt(60000) ~ 2e-4); the scale error remains.
  EXPECT_NEAR(left_m / 180.0, enc.left_scale(), 1e-3);
  EXPECT_GT(std::abs(enc.left_scale() - enc.right_scale()), 0.0);
}

}  // namespace
}  // namespace dcabot::sim
