// The read-back's RGBA -> RGB copies: every variant gives the plain copy's
// bytes, for every row width (each tail length of every step), and writes
// nothing past the row.
#include "pixels.hpp"

#include <gtest/gtest.h>

#include <cstdint>
#include <vector>

namespace dcabot::render::detail {
namespace {

void expect_same_as_plain(RowCopy copy) {
  for (std::size_t width = 0; width <= 70; ++width) {
    std::vector<std::uint8_t> rgba(4 * width);
    for (std::size_t i = 0; i < rgba.size(); ++i) rgba[i] = std::uint8_t(37 * i + width);
    std::vector<std::uint8_t> expected(3 * width + 8, 0xEE), got(3 * width + 8, 0xEE);
    rgba_row_to_rgb_plain(rgba.data(), expected.data(), width);
    copy(rgba.data(), got.data(), width);
    EXPECT_EQ(got, expected) << "width " << width;  // the 8 guard bytes too
    for (std::size_t px = 0; px < width; ++px) {    // and the plain copy is RGB without A
      ASSERT_EQ(expected[3 * px + 2], rgba[4 * px + 2]);
      ASSERT_EQ(expected[3 * px], rgba[4 * px]);
    }
  }
}

TEST(RgbaToRgb, WordsEqualPlain) { expect_same_as_plain(&rgba_row_to_rgb_words); }

TEST(RgbaToRgb, ShuffleEqualsPlain) {
  const RowCopy shuffle = rgba_row_to_rgb_shuffle();
  if (shuffle == nullptr) GTEST_SKIP() << "no SSSE3 on this CPU";
  expect_same_as_plain(shuffle);
}

TEST(RgbaToRgb, ChosenEqualsPlain) { expect_same_as_plain(&rgba_row_to_rgb); }

}  // namespace
}  // namespace dcabot::render::detail
