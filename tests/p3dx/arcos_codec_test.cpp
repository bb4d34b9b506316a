// Framing and checksum against byte sequences worked out by hand from ARCOS.md.
#include "dcabot/p3dx/arcos_codec.hpp"

#include <gtest/gtest.h>

namespace dcabot::p3dx {
namespace {

TEST(ArcosCodec, WorkedExamplesFromTheProtocolNotes) {
  EXPECT_EQ(build::sync0(), (Bytes{0xFA, 0xFB, 0x03, 0x00, 0x00, 0x00}));
  EXPECT_EQ(build::pulse(), (Bytes{0xFA, 0xFB, 0x03, 0x00, 0x00, 0x00}));
  EXPECT_EQ(build::enable(true), (Bytes{0xFA, 0xFB, 0x06, 0x04, 0x3B, 0x01, 0x00, 0x05, 0x3B}));
  EXPECT_EQ(build::vel(-100), (Bytes{0xFA, 0xFB, 0x06, 0x0B, 0x1B, 0x64, 0x00, 0x6F, 0x1B}));
}

TEST(ArcosCodec, OddLengthChecksumXorsTheLastByte) {
  // SYNC2: body is the single byte 02 -> sum 0 ^ 02.
  EXPECT_EQ(build::sync2(), (Bytes{0xFA, 0xFB, 0x03, 0x02, 0x00, 0x02}));
  // POLLING "ab": 03 2B | 02 61 | 62 -> 0x032B + 0x0261 = 0x058C, ^ 0x62 = 0x05EE.
  EXPECT_EQ(encode_string_command(cmd::polling, "ab"),
            (Bytes{0xFA, 0xFB, 0x07, 0x03, 0x2B, 0x02, 0x61, 0x62, 0x05, 0xEE}));
}

TEST(ArcosCodec, ChecksumWrapsModulo65536) {
  const Bytes body{0xFF, 0xFF, 0xFF, 0x01};  // 0xFFFF + 0xFF01 = 0x1FF00
  EXPECT_EQ(arcos_checksum(body), 0xFF00);
}

TEST(ArcosCodec, IntegerArgumentsFollowTheSignRule) {
  // RVEL +30: 15 3B 1E 00 -> 0x153B + 0x1E00 = 0x333B.
  EXPECT_EQ(build::rvel(30), (Bytes{0xFA, 0xFB, 0x06, 0x15, 0x3B, 0x1E, 0x00, 0x33, 0x3B}));
  // ENABLE 0: 04 3B 00 00 -> 0x043B.
  EXPECT_EQ(build::enable(false), (Bytes{0xFA, 0xFB, 0x06, 0x04, 0x3B, 0x00, 0x00, 0x04, 0x3B}));
  const auto decoded = command_int(Packet{cmd::vel, {0x1B, 0x64, 0x00}});
  ASSERT_TRUE(decoded.has_value());
  EXPECT_EQ(*decoded, -100);
  EXPECT_FALSE(command_int(Packet{cmd::vel, {0x2B, 0x64}}).has_value());
}

TEST(ArcosCodec, Vel2PacksWheelsAsOneSignedWord) {
  // left -100 mm/s = -5 units = 0xFB, right 200 = 10 = 0x0A: word 0xFB0A = -1270 as int16,
  // so 1B F6 04; checksum 0x201B + 0xF604 = 0x1161F -> 0x161F.
  EXPECT_EQ(build::vel2(-100, 200), (Bytes{0xFA, 0xFB, 0x06, 0x20, 0x1B, 0xF6, 0x04, 0x16, 0x1F}));
  EXPECT_EQ(vel2_wheels_mmps(-1270), (std::pair{-100, 200}));
  EXPECT_EQ(vel2_wheels_mmps(vel2_argument(120, -40)), (std::pair{120, -40}));
}

TEST(ArcosCodec, Vel2UsesTheModelsDivisor) {
  // Divisor 10: left -100 mm/s = -10 = 0xF6, right 200 = 20 = 0x14; word 0xF614 = -2540.
  EXPECT_EQ(vel2_argument(-100, 200, 10), -2540);
  EXPECT_EQ(vel2_wheels_mmps(-2540, 10), (std::pair{-100, 200}));
  // The same word read with the default 20 mm/s is twice as fast.
  EXPECT_EQ(vel2_wheels_mmps(-2540), (std::pair{-200, 400}));
}

TEST(ArcosCodec, CommandNamesAfterTheHandshake) {
  EXPECT_STREQ(command_name(cmd::pulse), "PULSE");
  EXPECT_STREQ(command_name(cmd::close), "CLOSE");
  EXPECT_STREQ(command_name(cmd::enable), "ENABLE");
  EXPECT_STREQ(command_name(cmd::laser_enable_old), "SIM_LASER_ENABLE");
  EXPECT_EQ(command_name(0x99), nullptr);
  EXPECT_FALSE(is_client_command_id(0x99));
  EXPECT_TRUE(is_client_command_id(cmd::laser_resolution));
}

TEST(ArcosCodec, DecoderReturnsPacketsSplitAcrossFeeds) {
  Decoder decoder(is_robot_packet_id);
  const Bytes pkt = encode_packet(0x32, Bytes{1, 2, 3});
  decoder.feed(std::span(pkt).first(4));
  EXPECT_FALSE(decoder.next().has_value());
  decoder.feed(std::span(pkt).subspan(4));
  const auto got = decoder.next();
  ASSERT_TRUE(got.has_value());
  EXPECT_EQ(*got, (Packet{0x32, {1, 2, 3}}));
}

TEST(ArcosCodec, DecoderResyncsAndCountsWhatItSkips) {
  Decoder decoder(is_client_command_id);
  Bytes stream{0x00, 0x13, 0xFA};  // 3 garbage bytes
  Bytes corrupt = build::vel(250);
  corrupt[5] ^= 0x01;  // bad checksum
  stream.insert(stream.end(), corrupt.begin(), corrupt.end());
  stream.insert(stream.end(), {0xFA, 0xFB, 0x02});      // length below 3
  const Bytes unknown = encode_packet(0x77, Bytes{1});  // id no client sends
  stream.insert(stream.end(), unknown.begin(), unknown.end());
  const Bytes good = build::rvel(-15);
  stream.insert(stream.end(), good.begin(), good.end());
  decoder.feed(stream);
  const auto got = decoder.next();
  ASSERT_TRUE(got.has_value());
  EXPECT_EQ(got->id, cmd::rvel);
  EXPECT_EQ(command_int(*got), -15);
  EXPECT_FALSE(decoder.next().has_value());
  EXPECT_EQ(decoder.stats().bad_checksum, 1U);
  EXPECT_EQ(decoder.stats().bad_length, 1U);
  EXPECT_EQ(decoder.stats().unknown_id, 1U);
  EXPECT_EQ(decoder.stats().packets, 1U);
  EXPECT_GE(decoder.stats().garbage_bytes, 3U);
}

TEST(ArcosCodec, OversizeDataIsNeverSent) {
  const Bytes big(500, 0x11);
  const Bytes pkt = encode_packet(0x32, big);
  EXPECT_EQ(pkt.size(), kMaxPacketBytes);
  EXPECT_EQ(pkt[2], kMaxPacketBytes - 3);
}

}  // namespace
}  // namespace dcabot::p3dx
