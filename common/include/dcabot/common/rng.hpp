#pragma once
// A small, seedable generator with the draws written out (the std
// distributions differ between standard libraries). What is portable: the
// integer stream, uniform01, uniform and below are pure integer and IEEE
// arithmetic, the same on any conforming C++20 compiler. What is not: normal()
// uses the C library's log and cos, which are not correctly rounded, so its
// last bits (and every result that depends on noise) may differ with another
// libm. Runs are byte-identical on one platform (Debian 12, glibc 2.36, where
// the golden hash is pinned), not across platforms.
#include <cmath>
#include <cstdint>
#include <initializer_list>
#include <numbers>
#include <string_view>

#include "dcabot/common/hash.hpp"

namespace dcabot {

/// SplitMix64 step: used to expand a seed and to mix seed components.
constexpr std::uint64_t splitmix64(std::uint64_t& state) {
  std::uint64_t z = (state += 0x9E3779B97F4A7C15ULL);
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
  return z ^ (z >> 31);
}

/// Seed for one purpose ("world", "dca", ...) from a base seed and indices.
constexpr std::uint64_t derive_seed(std::uint64_t base, std::string_view purpose,
                                    std::initializer_list<std::uint64_t> indices = {}) {
  std::uint64_t state = base ^ fnv1a64(purpose);  // purposes give different seeds
  std::uint64_t out = splitmix64(state);
  for (std::uint64_t i : indices) {
    state ^= i + 0x632BE59BD9B4E019ULL;
    out = splitmix64(state);
  }
  return out;
}

/// xoshiro256** with SplitMix64 seeding; one instance per run and purpose.
class Rng {
 public:
  explicit Rng(std::uint64_t seed) {
    std::uint64_t s = seed;
    for (auto& word : s_) word = splitmix64(s);
  }

  std::uint64_t next_u64() {
    const std::uint64_t result = rotl(s_[1] * 5, 7) * 9;
    const std::uint64_t t = s_[1] << 17;
    s_[2] ^= s_[0];
    s_[3] ^= s_[1];
    s_[1] ^= s_[2];
    s_[0] ^= s_[3];
    s_[2] ^= t;
    s_[3] = rotl(s_[3], 45);
    return result;
  }

  /// Uniform in [0, 1) with 53 random bits.
  double uniform01() { return static_cast<double>(next_u64() >> 11) * 0x1.0p-53; }

  /// Uniform in [lo, hi).
  double uniform(double lo, double hi) { return lo + (hi - lo) * uniform01(); }

  /// Uniform integer in [0, n) without modulo bias (Lemire's method); n > 0.
  std::uint64_t below(std::uint64_t n) {
    __extension__ using u128 = unsigned __int128;
    u128 m = static_cast<u128>(next_u64()) * n;
    auto low = static_cast<std::uint64_t>(m);
    if (low < n) {
      const std::uint64_t threshold = (0 - n) % n;
      while (low < threshold) {
        m = static_cast<u128>(next_u64()) * n;
        low = static_cast<std::uint64_t>(m);
      }
    }
    return static_cast<std::uint64_t>(m >> 64);
  }

  /// Standard normal by Box-Muller (no cached second value: stateless draws).
  double normal() {
    const double u1 = 1.0 - uniform01();  // (0, 1]
    const double u2 = uniform01();
    return std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * std::numbers::pi * u2);
  }

  double normal(double mean, double sigma) { return mean + sigma * normal(); }

 private:
  static constexpr std::uint64_t rotl(std::uint64_t x, int k) { return (x << k) | (x >> (64 - k)); }
  std::uint64_t s_[4]{};
};

}  // namespace dcabot
