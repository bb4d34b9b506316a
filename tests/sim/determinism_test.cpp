// Same seed, same bytes: two worlds after 60 s of driving, and a pinned hash
// over laser, sonar and encoder bytes (camera pixels are left out: llvmpipe
// may round differently on other CPUs).
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>

#include "analytic.hpp"
#include "dcabot/sim/sim_device.hpp"

namespace dcabot::sim {
namespace {

struct Fnv {
  std::uint64_t h{0xCBF29CE484222325ULL};
  template <typename T>
  void add(const T& value) {
    unsigned char bytes[sizeof(T)];
    std::memcpy(bytes, &value, sizeof(T));
    for (unsigned char b : bytes) h = (h ^ b) * 0x100000001B3ULL;
  }
};

std::uint64_t drive_60s(std::uint64_t seed) {
  config::Config c;
  c.scenario = test::oates_pen();
  SimDevice dev(c, seed, {.camera = false});
  Fnv fnv;
  for (int i = 0; i < 600; ++i) {
    const double t = 0.1 * i;
    dev.write({0.25, 0.7 * std::sin(0.35 * t)});  // a scripted wander
    const robot::SensorFrame f = dev.read();
    fnv.add(f.stamp_s);
    fnv.add(f.encoders->left_ticks);
    fnv.add(f.encoders->right_ticks);
    for (float r : f.laser->range_m) fnv.add(r);
    for (const auto& e : f.sonar) {
      fnv.add(e.index);
      fnv.add(e.range_m);
    }
  }
  return fnv.h;
}

TEST(Determinism, SameSeedSameBytesAfterSixtySeconds) {
  const std::uint64_t a = drive_60s(2007);
  EXPECT_EQ(a, drive_60s(2007));
  EXPECT_NE(a, drive_60s(2008));
}

TEST(Determinism, GoldenHash) {
  // Pinned on Debian 12 (Bullet 3.24, float); any change to the models,
  // schedules or noise streams changes it on purpose.
  EXPECT_EQ(drive_60s(2007), 0x6d31228de208ece8ULL);
}

}  // namespace
}  // namespace dcabot::sim
