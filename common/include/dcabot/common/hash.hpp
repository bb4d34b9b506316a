#pragma once
// FNV-1a 64, the one text hash dcabot uses (seed purposes, configuration
// hashes, file checksums in run.done).
#include <cstdint>
#include <string_view>

namespace dcabot {

inline constexpr std::uint64_t kFnv1a64Offset = 0xCBF29CE484222325ULL;

/// FNV-1a 64 of `text`, continuing from `h` (default: the offset basis).
constexpr std::uint64_t fnv1a64(std::string_view text, std::uint64_t h = kFnv1a64Offset) {
  for (char c : text) {
    h ^= static_cast<unsigned char>(c);
    h *= 0x100000001B3ULL;
  }
  return h;
}

}  // namespace dcabot
