#include "dcabot/p3dx/arcos_codec.hpp"

#include <algorithm>

namespace dcabot::p3dx {

std::uint16_t arcos_checksum(std::span<const std::uint8_t> id_and_data) {
  unsigned sum = 0;
  std::size_t i = 0;
  for (; i + 1 < id_and_data.size(); i += 2) {
    sum += (static_cast<unsigned>(id_and_data[i]) << 8U) | id_and_data[i + 1];
    sum &= 0xFFFFU;
  }
  if (i < id_and_data.size()) sum ^= id_and_data[i];
  return static_cast<std::uint16_t>(sum);
}

Bytes encode_packet(std::uint8_t id, std::span<const std::uint8_t> data) {
  const std::size_t n_data = std::min(data.size(), kMaxDataBytes);
  Bytes out;
  out.reserve(n_data + 6);
  out.push_back(kHeader0);
  out.push_back(kHeader1);
  out.push_back(static_cast<std::uint8_t>(n_data + 3));
  out.push_back(id);
  out.insert(out.end(), data.begin(), data.begin() + static_cast<std::ptrdiff_t>(n_data));
  const std::uint16_t ck = arcos_checksum(std::span(out).subspan(3));
  out.push_back(static_cast<std::uint8_t>(ck >> 8U));
  out.push_back(static_cast<std::uint8_t>(ck & 0xFFU));
  return out;
}

Bytes encode_int_command(std::uint8_t id, int value) {
  value = std::clamp(value, -32768, 32767);
  ByteWriter w;
  w.u8(value >= 0 ? kArgPositive : kArgNegative);
  w.u16(static_cast<unsigned>(value >= 0 ? value : -value));
  return encode_packet(id, w.data());
}

Bytes encode_string_command(std::uint8_t id, const std::string& text) {
  const std::string clipped = text.substr(0, kMaxDataBytes - 2);
  ByteWriter w;
  w.u8(kArgString);
  w.u8(static_cast<unsigned>(clipped.size()));
  for (char c : clipped) w.u8(static_cast<unsigned char>(c));
  return encode_packet(id, w.data());
}

Bytes encode_raw_command(std::uint8_t id, std::span<const std::uint8_t> raw) {
  return encode_packet(id, raw);
}

std::optional<int> command_int(const Packet& packet) {
  if (packet.data.size() < 3) return std::nullopt;
  const int magnitude = packet.data[1] | (packet.data[2] << 8);
  if (packet.data[0] == kArgPositive) return magnitude;
  if (packet.data[0] == kArgNegative) return -magnitude;
  return std::nullopt;
}

std::optional<std::string> command_string(const Packet& packet) {
  if (packet.data.size() < 2 || packet.data[0] != kArgString) return std::nullopt;
  const std::size_t len = packet.data[1];
  if (packet.data.size() < 2 + len) return std::nullopt;
  return std::string(packet.data.begin() + 2, packet.data.begin() + 2 + static_cast<long>(len));
}

int vel2_argument(int left_mmps, int right_mmps, int divisor_mmps) {
  const int left = std::clamp(left_mmps / divisor_mmps, -128, 127);
  const int right = std::clamp(right_mmps / divisor_mmps, -128, 127);
  const unsigned packed =
      ((static_cast<unsigned>(left) & 0xFFU) << 8U) | (static_cast<unsigned>(right) & 0xFFU);
  // The 16-bit word is sent as a signed int, so a negative left wheel makes it negative.
  return packed >= 0x8000U ? static_cast<int>(packed) - 0x10000 : static_cast<int>(packed);
}

std::pair<int, int> vel2_wheels_mmps(int argument, int divisor_mmps) {
  const unsigned packed = static_cast<unsigned>(argument) & 0xFFFFU;
  auto as_signed = [](unsigned byte) {
    return byte >= 0x80U ? static_cast<int>(byte) - 0x100 : static_cast<int>(byte);
  };
  return {as_signed(packed >> 8U) * divisor_mmps, as_signed(packed & 0xFFU) * divisor_mmps};
}

namespace build {
Bytes sync0() { return encode_packet(cmd::sync0); }
Bytes sync1() { return encode_packet(cmd::sync1); }
Bytes sync2() { return encode_packet(cmd::sync2); }
Bytes open() { return encode_packet(cmd::open); }
Bytes close() { return encode_packet(cmd::close); }
Bytes pulse() { return encode_packet(cmd::pulse); }
Bytes enable(bool motors_on) { return encode_int_command(cmd::enable, motors_on ? 1 : 0); }
Bytes vel(int mmps) { return encode_int_command(cmd::vel, mmps); }
Bytes rvel(int degps) { return encode_int_command(cmd::rvel, degps); }
Bytes vel2(int left_mmps, int right_mmps, int divisor_mmps) {
  return encode_int_command(cmd::vel2, vel2_argument(left_mmps, right_mmps, divisor_mmps));
}
Bytes sonar(bool on) { return encode_int_command(cmd::sonar, on ? 1 : 0); }
Bytes config() { return encode_int_command(cmd::config, 1); }
Bytes estop() { return encode_packet(cmd::estop); }
Bytes stop() { return encode_packet(cmd::stop); }
Bytes setv(int max_mmps) { return encode_int_command(cmd::setv, max_mmps); }
Bytes setrv(int max_degps) { return encode_int_command(cmd::setrv, max_degps); }
Bytes seta(int mmps2) { return encode_int_command(cmd::seta, mmps2); }
Bytes hostbaud(int code) { return encode_int_command(cmd::hostbaud, code); }
Bytes laser_power_old() {
  const std::uint8_t raw[] = {11, 1};
  return encode_raw_command(cmd::laser_legacy, raw);
}
Bytes laser_start_old(int deg) { return encode_int_command(cmd::laser_start_old, deg); }
Bytes laser_end_old(int deg) { return encode_int_command(cmd::laser_end_old, deg); }
Bytes laser_increment_old(int centideg) {
  return encode_int_command(cmd::laser_incr_old, centideg);
}
Bytes laser_enable_old(int mode) { return encode_int_command(cmd::laser_enable_old, mode); }
Bytes laser_enable(int mode) { return encode_int_command(cmd::laser_enable, mode); }
Bytes laser_fov_start(int deg) { return encode_int_command(cmd::laser_start, deg); }
Bytes laser_fov_end(int deg) { return encode_int_command(cmd::laser_end, deg); }
Bytes laser_resolution(int centideg) { return encode_int_command(cmd::laser_resolution, centideg); }
}  // namespace build

void Decoder::feed(std::span<const std::uint8_t> bytes) {
  compact();
  buffer_.insert(buffer_.end(), bytes.begin(), bytes.end());
}

void Decoder::compact() {
  if (start_ == 0) return;
  buffer_.erase(buffer_.begin(), buffer_.begin() + static_cast<std::ptrdiff_t>(start_));
  start_ = 0;
}

std::optional<Packet> Decoder::next() {
  for (;;) {
    // Hunt for the FA FB header.
    while (start_ + 1 < buffer_.size() &&
           !(buffer_[start_] == kHeader0 && buffer_[start_ + 1] == kHeader1)) {
      ++start_;
      ++stats_.garbage_bytes;
    }
    if (start_ + 3 > buffer_.size()) return std::nullopt;
    const std::size_t n = buffer_[start_ + 2];
    if (n < 3 || n + 3 > kMaxPacketBytes) {
      ++stats_.bad_length;
      start_ += 2;  // skip this header; the next FA FB may be real
      continue;
    }
    if (start_ + 3 + n > buffer_.size()) return std::nullopt;
    const auto body = std::span<const std::uint8_t>(buffer_).subspan(start_ + 3, n - 2);
    const unsigned ck =
        (static_cast<unsigned>(buffer_[start_ + 1 + n]) << 8U) | buffer_[start_ + 2 + n];
    if (arcos_checksum(body) != ck) {
      ++stats_.bad_checksum;
      start_ += 2;  // the length byte may have been garbage: rescan from inside
      continue;
    }
    Packet packet{body[0], Bytes(body.begin() + 1, body.end())};
    start_ += 3 + n;
    if (known_ && !known_(packet.id)) {
      ++stats_.unknown_id;
      continue;
    }
    ++stats_.packets;
    return packet;
  }
}

bool is_robot_packet_id(std::uint8_t id) {
  switch (id) {
    case 0:
    case 1:
    case 2:  // sync echoes and the SYNC2 reply
    case sip_id::standard:
    case sip_id::moving:
    case sip_id::config:
    case sip_id::encoder:
    case sip_id::laser:
    case sip_id::laser_extended:
      return true;
    default:
      return false;
  }
}

const char* command_name(std::uint8_t id) {
  switch (id) {
    case cmd::pulse:
      return "PULSE";
    case cmd::open:
      return "OPEN";
    case cmd::close:
      return "CLOSE";
    case cmd::polling:
      return "POLLING";
    case cmd::enable:
      return "ENABLE";
    case cmd::seta:
      return "SETA";
    case cmd::setv:
      return "SETV";
    case cmd::seto:
      return "SETO";
    case cmd::move:
      return "MOVE";
    case cmd::rotate:
      return "ROTATE";
    case cmd::setrv:
      return "SETRV";
    case cmd::vel:
      return "VEL";
    case cmd::head:
      return "HEAD";
    case cmd::dhead:
      return "DHEAD";
    case cmd::config:
      return "CONFIG";
    case cmd::encoder:
      return "ENCODER";
    case cmd::rvel:
      return "RVEL";
    case cmd::setra:
      return "SETRA";
    case cmd::sonar:
      return "SONAR";
    case cmd::stop:
      return "STOP";
    case cmd::laser_legacy:
      return "SIM_LASER_POWER";
    case cmd::vel2:
      return "VEL2";
    case cmd::laser_enable_old:
      return "SIM_LASER_ENABLE";
    case cmd::laser_start_old:
      return "SIM_LASER_START";
    case cmd::laser_end_old:
      return "SIM_LASER_END";
    case cmd::laser_incr_old:
      return "SIM_LASER_INCREMENT";
    case cmd::tty2:
      return "TTY2";
    case cmd::getaux:
      return "GETAUX";
    case cmd::bumpstall:
      return "BUMPSTALL";
    case cmd::hostbaud:
      return "HOSTBAUD";
    case cmd::estop:
      return "ESTOP";
    case cmd::batteryinfo:
      return "BATTERYINFO";
    case cmd::laser_enable:
      return "LASER_ENABLE";
    case cmd::laser_start:
      return "LASER_FOV_START";
    case cmd::laser_end:
      return "LASER_FOV_END";
    case cmd::laser_resolution:
      return "LASER_RESOLUTION";
    default:
      return nullptr;
  }
}

bool is_client_command_id(std::uint8_t id) { return command_name(id) != nullptr; }

}  // namespace dcabot::p3dx
