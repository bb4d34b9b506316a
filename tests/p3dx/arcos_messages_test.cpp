// SIP, SYNC2, CONFIG and laser packets: hand-built bytes and round trips.
#include "dcabot/p3dx/arcos_messages.hpp"

#include <gtest/gtest.h>

namespace dcabot::p3dx {
namespace {

// A SIP laid out field by field from ARCOS.md; checksum 0xD66B summed by hand.
// Raw units (robot_model_test converts them per model).
const Bytes kHandSip{0xFA, 0xFB, 28,   0x32, 0xE8, 0x03,  // x 1000 units
                     0x23, 0x81,        // y 0x8123: bit 15 unused -> 0x0123 = 291 units
                     0x00, 0xFC,        // th -1024 = -90 deg
                     0x2C, 0x01,        // left +300 units
                     0xD4, 0xFE,        // right -300 units
                     0x7D,              // battery 12.5 V
                     0x01, 0x01,        // both wheels stalled
                     0x00, 0x00,        // control
                     0x1F, 0x00,        // motors on, 4 sonar arrays
                     0x00,              // compass
                     0x02,              // two sonar readings
                     0x03, 0xDC, 0x05,  // #3: 1500 mm
                     0x04, 0xFA, 0x00,  // #4: 250 mm
                     0xD6, 0x6B};

TEST(ArcosMessages, ParsesAHandBuiltSip) {
  Decoder decoder(is_robot_packet_id);
  decoder.feed(kHandSip);
  const auto packet = decoder.next();
  ASSERT_TRUE(packet.has_value());
  const auto sip = decode_sip(*packet);
  ASSERT_TRUE(sip.has_value());
  EXPECT_FALSE(sip->moving);
  EXPECT_EQ(sip->x_raw, 1000);
  EXPECT_EQ(sip->y_raw, 291);
  EXPECT_EQ(sip->th_raw, -1024);
  EXPECT_EQ(sip->left_vel_raw, 300);
  EXPECT_EQ(sip->right_vel_raw, -300);
  EXPECT_EQ(sip->battery_dv, 125);
  EXPECT_EQ(sip->stall_bumpers, kStallLeft | kStallRight);
  EXPECT_EQ(sip->flags & kFlagMotorsOn, kFlagMotorsOn);
  ASSERT_EQ(sip->sonar.size(), 2U);
  EXPECT_EQ(sip->sonar[0], (SonarReading{3, 1500}));
  EXPECT_EQ(sip->sonar[1], (SonarReading{4, 250}));
  EXPECT_TRUE(sip->optional_tail.empty());
}

TEST(ArcosMessages, SipRoundTripsAndRejectsTruncation) {
  Sip sip;
  sip.moving = true;
  sip.x_raw = 0x7FFF;
  sip.y_raw = 5;
  sip.th_raw = 2047;
  sip.left_vel_raw = -2200;
  sip.right_vel_raw = 2200;
  sip.flags = kFlagMotorsOn | kFlagEstop;
  sip.sonar = {{0, 100}, {15, 5000}};
  sip.optional_tail = {9, 8, 7};
  const Packet packet = encode_sip(sip);
  EXPECT_EQ(packet.id, sip_id::moving);
  EXPECT_EQ(decode_sip(packet), sip);
  Packet truncated = packet;
  truncated.data.resize(20);  // claims 2 readings, holds none
  EXPECT_FALSE(decode_sip(truncated).has_value());
}

TEST(ArcosMessages, Sync2ReplyIsThreeNulTerminatedStrings) {
  const Packet packet = encode_sync2_reply({"R", "Pioneer", "p3dx-sh"});
  const Bytes expected{'R', 0,   'P', 'i', 'o', 'n', 'e', 'e', 'r',
                       0,   'p', '3', 'd', 'x', '-', 's', 'h', 0};
  EXPECT_EQ(packet.id, 2);
  EXPECT_EQ(packet.data, expected);
  EXPECT_EQ(decode_sync2_reply(packet), (Sync2Reply{"R", "Pioneer", "p3dx-sh"}));
  EXPECT_FALSE(decode_sync2_reply(Packet{2, {'R', 0, 'P'}}).has_value());
}

TEST(ArcosMessages, ConfigReplyStartsWithTypeSubtypeSerial) {
  ConfigReply reply;
  reply.serial = "SIM";
  reply.trans_vel_top_mmps = 0x0898;
  const Packet packet = encode_config_reply(reply);
  ASSERT_EQ(packet.id, 0x20);
  // "Pioneer\0p3dx-sh\0SIM\0", one byte, then rot vel top LE, trans vel top LE.
  const std::size_t after_strings = 8 + 8 + 4;
  EXPECT_EQ(packet.data[after_strings - 4], 'S');
  EXPECT_EQ(packet.data[after_strings + 3], 0x98);
  EXPECT_EQ(packet.data[after_strings + 4], 0x08);
  const auto decoded = decode_config_reply(packet);
  ASSERT_TRUE(decoded.has_value());
  EXPECT_EQ(*decoded, reply);
  EXPECT_TRUE(is_simulator(*decoded));
  reply.serial = "RX12";
  EXPECT_FALSE(is_simulator(*decode_config_reply(encode_config_reply(reply))));
}

TEST(ArcosMessages, LaserPacketsSplitAtThirtyTwoReadings) {
  std::vector<int> ranges(181);
  for (int i = 0; i < 181; ++i) ranges[static_cast<std::size_t>(i)] = 1000 + i;
  const auto packets = encode_laser_scan(ranges, false, 10, -20, 512);
  ASSERT_EQ(packets.size(), 6U);  // 5 x 32 + 21
  const auto last = decode_laser(packets.back());
  ASSERT_TRUE(last.has_value());
  EXPECT_EQ(last->total, 181);
  EXPECT_EQ(last->first_index, 160);
  EXPECT_EQ(last->range_mm.size(), 21U);
  EXPECT_EQ(last->range_mm.front(), 1160);
  EXPECT_EQ(last->y_raw, -20);
  // 0x60 layout: x, y, th, total, first, count, then ranges.
  const Bytes& d = packets[1].data;
  EXPECT_EQ(d[6], 181);
  EXPECT_EQ(d[8], 32);
  EXPECT_EQ(d[10], 32);
  EXPECT_EQ(d[11] | (d[12] << 8), 1032);
  const auto extended = encode_laser_scan(ranges, true, 0, 0, 0);
  const auto first = decode_laser(extended.front());
  ASSERT_TRUE(first.has_value());
  EXPECT_TRUE(first->extended);
  EXPECT_EQ(extended.front().data.size(), 2U + 2 + 1 + 32 * 5 + 2);
  EXPECT_EQ(first->range_mm[31], 1031);
}

}  // namespace
}  // namespace dcabot::p3dx
