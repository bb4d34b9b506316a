// LMS200 CRC on telegrams worked by hand, telegram framing and scan parsing.
#include "dcabot/p3dx/lms200.hpp"

#include <gtest/gtest.h>

namespace dcabot::p3dx::lms {
namespace {

TEST(Lms200, CrcOfTheStatusRequestWorkedByHand) {
  // crc: 02 -> 0002; 00 -> 0004^0200 = 0204; 01 -> 0408^0001 = 0409;
  // 00 -> 0812^0100 = 0912; 31 -> 1224^0031 = 1215.
  const Bytes status{0x02, 0x00, 0x01, 0x00, 0x31};
  EXPECT_EQ(crc16(status), 0x1215);
  EXPECT_EQ(encode({kHostAddress, {0x31}}), (Bytes{0x02, 0x00, 0x01, 0x00, 0x31, 0x15, 0x12}));
}

TEST(Lms200, ConfigureTelegrams) {
  // The well-known start-continuous and 38400 telegrams.
  EXPECT_EQ(continuous_start(), (Bytes{0x02, 0x00, 0x02, 0x00, 0x20, 0x24, 0x34, 0x08}));
  EXPECT_EQ(set_baud(38400), (Bytes{0x02, 0x00, 0x02, 0x00, 0x20, 0x40, 0x50, 0x08}));
  EXPECT_TRUE(set_baud(12345).empty());
  const Bytes variant = set_variant(180, 100);
  ASSERT_EQ(variant.size(), 4U + 5 + 2);
  EXPECT_EQ((Bytes(variant.begin() + 4, variant.begin() + 9)),
            (Bytes{0x3B, 0xB4, 0x00, 0x64, 0x00}));
  const Bytes block(32, 0x00);
  const Bytes units = set_units_mm(block);
  EXPECT_EQ(units[4], 0x77);
  EXPECT_EQ(units[5 + kUnitsByte], 0x01);
}

TEST(Lms200, DecoderParsesAScanAfterGarbageAndABadCrc) {
  // count 3 with units bits 01 (mm): word 0x4003; third value carries flag bit 13.
  const Bytes payload{0xB0, 0x03, 0x40, 0xE8, 0x03, 0xFF, 0x1F, 0x64, 0x20};
  Bytes frame = encode({kReplyAddress, payload});
  Bytes stream{0x55, 0x02, 0x13};
  Bytes broken = frame;
  broken.at(broken.size() - 1) ^= 0xFF;  // at(): GCC 12 -O3 misreads back() on a copy as empty
  stream.insert(stream.end(), broken.begin(), broken.end());
  stream.insert(stream.end(), frame.begin(), frame.end());
  Decoder decoder;
  decoder.feed(stream);
  const auto telegram = decoder.next();
  ASSERT_TRUE(telegram.has_value());
  EXPECT_EQ(decoder.stats().bad_crc, 1U);
  const auto scan = parse_scan(telegram->payload);
  ASSERT_TRUE(scan.has_value());
  EXPECT_EQ(scan->units_code, 1);
  EXPECT_EQ(scan->range_raw, (std::vector<int>{1000, 8191, 100}));
  EXPECT_DOUBLE_EQ(scan->range_m(0), 1.0);
  EXPECT_FALSE(decoder.next().has_value());
  EXPECT_FALSE(parse_scan(Bytes{0xB0, 0x05, 0x00, 0x01}).has_value());
}

}  // namespace
}  // namespace dcabot::p3dx::lms
