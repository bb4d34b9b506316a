#include "pixels.hpp"

#include <bit>
#include <cstring>

#if defined(__x86_64__) && defined(__GNUC__)
#include <immintrin.h>
#define DCABOT_RENDER_SSSE3 1
#endif

namespace dcabot::render::detail {

void rgba_row_to_rgb_plain(const std::uint8_t* rgba, std::uint8_t* rgb, std::size_t width_px) {
  for (std::size_t col = 0; col < width_px; ++col) std::memcpy(rgb + 3 * col, rgba + 4 * col, 3);
}

// Two 8-byte loads, the alpha bytes masked out, one 8-byte and one 4-byte store.
void rgba_row_to_rgb_words(const std::uint8_t* rgba, std::uint8_t* rgb, std::size_t width_px) {
  std::size_t col = 0;
  if constexpr (std::endian::native == std::endian::little) {
    constexpr std::uint64_t kLow = 0xFFFFFFULL, kHigh = 0xFFFFFF000000ULL;
    for (; col + 4 <= width_px; col += 4) {
      std::uint64_t a = 0, b = 0;
      std::memcpy(&a, rgba + 4 * col, 8);
      std::memcpy(&b, rgba + 4 * col + 8, 8);
      const std::uint64_t first = (a & kLow) | ((a >> 8) & kHigh);   // pixels 0, 1: 6 bytes
      const std::uint64_t second = (b & kLow) | ((b >> 8) & kHigh);  // pixels 2, 3
      const std::uint64_t head = first | second << 48;
      const auto tail = static_cast<std::uint32_t>(second >> 16);
      std::memcpy(rgb + 3 * col, &head, 8);
      std::memcpy(rgb + 3 * col + 8, &tail, 4);
    }
  }
  rgba_row_to_rgb_plain(rgba + 4 * col, rgb + 3 * col, width_px - col);
}

#ifdef DCABOT_RENDER_SSSE3
namespace {

// Each 16-byte store fills 12 bytes and writes 4 more that the next store
// overwrites, so it runs while 16 bytes fit in the row: 3 * col + 16 <= 3 * width.
__attribute__((target("ssse3"))) void rgba_row_to_rgb_ssse3(const std::uint8_t* rgba,
                                                            std::uint8_t* rgb,
                                                            std::size_t width_px) {
  const __m128i drop_alpha = _mm_setr_epi8(0, 1, 2, 4, 5, 6, 8, 9, 10, 12, 13, 14, -1, -1, -1, -1);
  std::size_t col = 0;
  for (; 3 * col + 16 <= 3 * width_px; col += 4) {
    const __m128i four = _mm_loadu_si128(reinterpret_cast<const __m128i*>(rgba + 4 * col));
    _mm_storeu_si128(reinterpret_cast<__m128i*>(rgb + 3 * col), _mm_shuffle_epi8(four, drop_alpha));
  }
  rgba_row_to_rgb_words(rgba + 4 * col, rgb + 3 * col, width_px - col);
}

}  // namespace
#endif

RowCopy rgba_row_to_rgb_shuffle() {
#ifdef DCABOT_RENDER_SSSE3
  if (__builtin_cpu_supports("ssse3")) return &rgba_row_to_rgb_ssse3;
#endif
  return nullptr;
}

void rgba_row_to_rgb(const std::uint8_t* rgba, std::uint8_t* rgb, std::size_t width_px) {
  static const RowCopy fastest = [] {
    const RowCopy shuffle = rgba_row_to_rgb_shuffle();
    return shuffle != nullptr ? shuffle : &rgba_row_to_rgb_words;
  }();
  fastest(rgba, rgb, width_px);
}

}  // namespace dcabot::render::detail
