#include "dcabot/p3dx/arcos_messages.hpp"

#include <algorithm>

namespace dcabot::p3dx {

Packet encode_sync2_reply(const Sync2Reply& reply) {
  ByteWriter w;
  w.cstr(reply.name);
  w.cstr(reply.robot_class);
  w.cstr(reply.subclass);
  return {cmd::sync2, w.take()};
}

std::optional<Sync2Reply> decode_sync2_reply(const Packet& packet) {
  if (packet.id != cmd::sync2) return std::nullopt;
  ByteReader r(packet.data);
  Sync2Reply reply{r.cstr(), r.cstr(), r.cstr()};
  if (!r.ok()) return std::nullopt;
  return reply;
}

Packet encode_sip(const Sip& sip) {
  ByteWriter w;
  w.u16(static_cast<unsigned>(sip.x_raw) & 0x7FFFU);
  w.u16(static_cast<unsigned>(sip.y_raw) & 0x7FFFU);
  w.i16(sip.th_raw);
  w.i16(sip.left_vel_raw);
  w.i16(sip.right_vel_raw);
  w.u8(static_cast<unsigned>(std::clamp(sip.battery_dv, 0, 255)));
  w.u16(sip.stall_bumpers);
  w.i16(sip.control);
  w.u16(sip.flags);
  w.u8(static_cast<unsigned>(sip.compass));
  const std::size_t room = (kMaxDataBytes - w.data().size() - 1) / 3;
  const std::size_t count = std::min(sip.sonar.size(), room);
  w.u8(static_cast<unsigned>(count));
  for (std::size_t i = 0; i < count; ++i) {
    w.u8(static_cast<unsigned>(sip.sonar[i].index));
    w.u16(static_cast<unsigned>(std::clamp(sip.sonar[i].range_raw, 0, 0xFFFF)));
  }
  if (w.data().size() + sip.optional_tail.size() <= kMaxDataBytes) w.bytes(sip.optional_tail);
  return {sip.moving ? sip_id::moving : sip_id::standard, w.take()};
}

std::optional<Sip> decode_sip(const Packet& packet) {
  if (packet.id != sip_id::standard && packet.id != sip_id::moving) return std::nullopt;
  ByteReader r(packet.data);
  Sip sip;
  sip.moving = packet.id == sip_id::moving;
  sip.x_raw = static_cast<int>(r.u16() & 0x7FFFU);
  sip.y_raw = static_cast<int>(r.u16() & 0x7FFFU);
  sip.th_raw = r.i16();
  sip.left_vel_raw = r.i16();
  sip.right_vel_raw = r.i16();
  sip.battery_dv = static_cast<int>(r.u8());
  sip.stall_bumpers = r.u16();
  sip.control = r.i16();
  sip.flags = r.u16();
  sip.compass = static_cast<int>(r.u8());
  const unsigned count = r.u8();
  if (!r.ok() || r.remaining() < 3U * count) return std::nullopt;
  for (unsigned i = 0; i < count; ++i) {
    const int index = static_cast<int>(r.u8());
    sip.sonar.push_back({index, static_cast<int>(r.u16())});
  }
  const std::size_t used = packet.data.size() - r.remaining();
  sip.optional_tail.assign(packet.data.begin() + static_cast<long>(used), packet.data.end());
  return sip;
}

namespace {
void put_zero_u16(ByteWriter& w, int count) {
  for (int i = 0; i < count; ++i) w.u16(0);
}
}  // namespace

// Field order as Aria's config packet reader expects it (see ARCOS.md step 3).
Packet encode_config_reply(const ConfigReply& c) {
  ByteWriter w;
  w.cstr(c.type);
  w.cstr(c.subtype);
  w.cstr(c.serial);
  w.u8(0);  // 4 motors
  w.u16(static_cast<unsigned>(c.rot_vel_top_degps));
  w.u16(static_cast<unsigned>(c.trans_vel_top_mmps));
  w.u16(static_cast<unsigned>(c.rot_accel_top));
  w.u16(static_cast<unsigned>(c.trans_accel_top));
  w.u16(static_cast<unsigned>(c.pwm_max));
  w.cstr(c.name);
  w.u8(static_cast<unsigned>(c.sip_cycle_ms));
  w.u8(static_cast<unsigned>(c.host_baud_code));
  w.u8(static_cast<unsigned>(c.aux_baud_code));
  w.u16(0);  // gripper
  w.u16(1);  // front sonar
  w.u8(1);   // rear sonar
  w.u16(0);  // low battery
  w.u16(0);  // rev count
  w.u16(static_cast<unsigned>(c.watchdog_ms));
  w.u8(0);             // normal motor packets
  put_zero_u16(w, 4);  // stall value/count, joystick velocities
  w.u16(static_cast<unsigned>(c.rot_vel_max_degps));
  w.u16(static_cast<unsigned>(c.trans_vel_max_mmps));
  w.u16(static_cast<unsigned>(c.rot_accel_degps2));
  w.u16(static_cast<unsigned>(c.rot_decel_degps2));
  put_zero_u16(w, 3);  // rot kp/kv/ki
  w.u16(static_cast<unsigned>(c.trans_accel_mmps2));
  w.u16(static_cast<unsigned>(c.trans_decel_mmps2));
  put_zero_u16(w, 3);                   // trans kp/kv/ki
  for (int i = 0; i < 6; ++i) w.u8(0);  // bumps, charger, sonar cycle, reset baud, gyro
  w.i16(0);                             // drift factor
  w.u8(0);                              // aux2 baud
  w.u8(0);                              // aux3 baud
  w.u16(static_cast<unsigned>(c.ticks_mm));
  w.u16(0);  // shutdown voltage
  w.cstr(c.firmware);
  return {sip_id::config, w.take()};
}

std::optional<ConfigReply> decode_config_reply(const Packet& packet) {
  if (packet.id != sip_id::config) return std::nullopt;
  ByteReader r(packet.data);
  ConfigReply c;
  c.type = r.cstr();
  c.subtype = r.cstr();
  c.serial = r.cstr();
  r.u8();
  c.rot_vel_top_degps = static_cast<int>(r.u16());
  c.trans_vel_top_mmps = static_cast<int>(r.u16());
  c.rot_accel_top = static_cast<int>(r.u16());
  c.trans_accel_top = static_cast<int>(r.u16());
  c.pwm_max = static_cast<int>(r.u16());
  c.name = r.cstr();
  c.sip_cycle_ms = static_cast<int>(r.u8());
  c.host_baud_code = static_cast<int>(r.u8());
  c.aux_baud_code = static_cast<int>(r.u8());
  if (!r.ok()) return std::nullopt;  // the fields dcabot needs end here
  // Later fields exist only on newer firmware: take them only if all are there.
  r.u16();
  r.u16();
  r.u8();
  r.u16();
  r.u16();
  const int watchdog_ms = static_cast<int>(r.u16());
  r.u8();
  for (int i = 0; i < 4; ++i) r.u16();
  const int rot_vel_max = static_cast<int>(r.u16());
  const int trans_vel_max = static_cast<int>(r.u16());
  int accels[4]{};  // rot accel, rot decel, trans accel, trans decel
  for (int i = 0; i < 10; ++i) {
    const int v = static_cast<int>(r.u16());
    if (i == 0 || i == 1) accels[i] = v;
    if (i == 5 || i == 6) accels[i - 3] = v;
  }
  for (int i = 0; i < 6; ++i) r.u8();
  r.u16();
  r.u8();
  r.u8();
  const int ticks_mm = static_cast<int>(r.u16());
  r.u16();
  std::string firmware = r.cstr();
  if (r.ok()) {
    c.watchdog_ms = watchdog_ms;
    c.rot_vel_max_degps = rot_vel_max;
    c.trans_vel_max_mmps = trans_vel_max;
    c.rot_accel_degps2 = accels[0];
    c.rot_decel_degps2 = accels[1];
    c.trans_accel_mmps2 = accels[2];
    c.trans_decel_mmps2 = accels[3];
    c.ticks_mm = ticks_mm;
    c.firmware = std::move(firmware);
  }
  return c;
}

Packet encode_laser(const LaserPacket& laser) {
  ByteWriter w;
  if (!laser.extended) {
    w.i16(laser.x_raw);
    w.i16(laser.y_raw);
    w.i16(laser.th_raw);
  }
  w.u16(static_cast<unsigned>(laser.total));
  w.u16(static_cast<unsigned>(laser.first_index));
  const std::size_t count = std::min<std::size_t>(laser.range_mm.size(), kLaserReadingsPerPacket);
  w.u8(static_cast<unsigned>(count));
  for (std::size_t i = 0; i < count; ++i) {
    w.u16(static_cast<unsigned>(std::clamp(laser.range_mm[i], 0, 0xFFFF)));
    if (laser.extended) {
      w.u8(i < laser.reflectance.size() ? static_cast<unsigned>(laser.reflectance[i]) : 0U);
      w.u16(0);  // reserved
    }
  }
  if (laser.extended) w.u16(0);  // trailing reserved
  return {laser.extended ? sip_id::laser_extended : sip_id::laser, w.take()};
}

std::optional<LaserPacket> decode_laser(const Packet& packet) {
  if (packet.id != sip_id::laser && packet.id != sip_id::laser_extended) return std::nullopt;
  ByteReader r(packet.data);
  LaserPacket laser;
  laser.extended = packet.id == sip_id::laser_extended;
  if (!laser.extended) {
    laser.x_raw = r.i16();
    laser.y_raw = r.i16();
    laser.th_raw = r.i16();
  }
  laser.total = static_cast<int>(r.u16());
  laser.first_index = static_cast<int>(r.u16());
  const unsigned count = r.u8();
  const unsigned each = laser.extended ? 5U : 2U;
  if (!r.ok() || count > kLaserReadingsPerPacket || r.remaining() < each * count)
    return std::nullopt;
  for (unsigned i = 0; i < count; ++i) {
    laser.range_mm.push_back(static_cast<int>(r.u16()));
    if (laser.extended) {
      laser.reflectance.push_back(static_cast<int>(r.u8()));
      r.u16();
    }
  }
  if (laser.first_index + static_cast<int>(count) > laser.total) return std::nullopt;
  return laser;
}

std::vector<Packet> encode_laser_scan(const std::vector<int>& range_mm, bool extended, int x_raw,
                                      int y_raw, int th_raw) {
  std::vector<Packet> packets;
  const int total = static_cast<int>(range_mm.size());
  for (int first = 0; first < total; first += kLaserReadingsPerPacket) {
    LaserPacket part{extended, x_raw, y_raw, th_raw, total, first, {}, {}};
    const int last = std::min(total, first + kLaserReadingsPerPacket);
    part.range_mm.assign(range_mm.begin() + first, range_mm.begin() + last);
    if (extended) part.reflectance.assign(part.range_mm.size(), 0);
    packets.push_back(encode_laser(part));
  }
  return packets;
}

}  // namespace dcabot::p3dx
