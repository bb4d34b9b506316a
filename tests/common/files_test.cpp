// format_fixed and format_double against the C library's printf, which is
// exact for every double (glibc prints the shortest-exact and fixed forms).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <limits>
#include <string>
#include <vector>

#include "dcabot/common/files.hpp"

namespace dcabot {
namespace {

std::string printf_fixed(double value, int decimals) {
  std::vector<char> buffer(400);
  const int n = std::snprintf(buffer.data(), buffer.size(), "%.*f", decimals, value);
  return {buffer.data(), static_cast<std::size_t>(n)};
}

TEST(FormatFixed, EveryMagnitudeMatchesPrintf) {
  const double max = std::numeric_limits<double>::max();
  for (double v : {0.125, 3.0, -2.5, 1e59, 1e60, -1e61, 1e100, 1.5e200, 1e308, max, -max,
                   std::numeric_limits<double>::denorm_min(), 123456789.987654321})
    for (int decimals : {0, 3, 6})
      EXPECT_EQ(format_fixed(v, decimals), printf_fixed(v, decimals)) << v << " " << decimals;
}

TEST(FormatFixed, TheLargestDoubleHas309Digits) {
  const std::string text = format_fixed(std::numeric_limits<double>::max(), 2);
  EXPECT_EQ(text.size(), 309u + 3u);
  EXPECT_EQ(text.substr(0, 6), "179769");
  EXPECT_EQ(text.substr(text.size() - 3), ".00");
  EXPECT_EQ(text.find_first_not_of("0123456789."), std::string::npos);
}

TEST(FormatFixed, NonFiniteAndNegativeZero) {
  EXPECT_EQ(format_fixed(std::numeric_limits<double>::infinity(), 3), "inf");
  EXPECT_EQ(format_fixed(-std::numeric_limits<double>::infinity(), 3), "-inf");
  EXPECT_EQ(format_fixed(std::nan(""), 3), "nan");
  EXPECT_EQ(format_fixed(-0.0001, 3), "0.000");
  EXPECT_EQ(format_fixed(-0.0, 0), "0");
  EXPECT_EQ(format_fixed(0.5, -2), "0");  // negative decimals mean none (round half to even)
}

TEST(FormatDouble, ShortestTextReadsBackExactly) {
  EXPECT_EQ(format_double(0.1), "0.1");
  EXPECT_EQ(format_double(600), "600");
  EXPECT_EQ(format_double(1e-5), "1e-05");
  EXPECT_EQ(format_double(1e308), "1e+308");
  EXPECT_EQ(std::stod(format_double(0.3333333333333333)), 0.3333333333333333);
}

}  // namespace
}  // namespace dcabot
