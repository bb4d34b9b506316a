#pragma once
// RGBA8 -> RGB8 rows (the read-back's one copy): the fastest variant the CPU
// has, and each variant by name so tests can hold them to the plain one.
#include <cstddef>
#include <cstdint>

namespace dcabot::render::detail {

/// Drops every fourth byte of `width_px` RGBA pixels into packed RGB.
void rgba_row_to_rgb(const std::uint8_t* rgba, std::uint8_t* rgb, std::size_t width_px);

/// One pixel at a time (the reference).
void rgba_row_to_rgb_plain(const std::uint8_t* rgba, std::uint8_t* rgb, std::size_t width_px);
/// Four pixels per step in 64-bit words (little-endian; otherwise the plain copy).
void rgba_row_to_rgb_words(const std::uint8_t* rgba, std::uint8_t* rgb, std::size_t width_px);
/// Four pixels per SSSE3 byte shuffle, or nullptr where the CPU has no SSSE3.
using RowCopy = void (*)(const std::uint8_t*, std::uint8_t*, std::size_t);
RowCopy rgba_row_to_rgb_shuffle();

}  // namespace dcabot::render::detail
