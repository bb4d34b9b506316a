#pragma once
// ARCOS packet framing shared by the client (p3dx device) and the server
// (dcabot serve): `FA FB N ID data CK_hi CK_lo`, N = bytes after N.
#include <cstddef>
#include <cstdint>
#include <functional>
#include <optional>
#include <span>
#include <string>

#include "dcabot/p3dx/bytes.hpp"

namespace dcabot::p3dx {

inline constexpr std::uint8_t kHeader0 = 0xFA;
inline constexpr std::uint8_t kHeader1 = 0xFB;
inline constexpr std::size_t kMaxPacketBytes = 200;  ///< whole packet, header included
inline constexpr std::size_t kMaxDataBytes = kMaxPacketBytes - 6;

/// Client command ids (ARCOS.md "Commands").
namespace cmd {
inline constexpr std::uint8_t sync0 = 0, pulse = 0, sync1 = 1, open = 1, sync2 = 2, close = 2;
inline constexpr std::uint8_t polling = 3, enable = 4, seta = 5, setv = 6, seto = 7, move = 8;
inline constexpr std::uint8_t rotate = 9, setrv = 10, vel = 11, head = 12, dhead = 13;
inline constexpr std::uint8_t config = 18, encoder = 19, rvel = 21, setra = 23, sonar = 28;
inline constexpr std::uint8_t stop = 29, laser_legacy = 31, vel2 = 32, laser_enable_old = 35;
inline constexpr std::uint8_t laser_start_old = 36, laser_end_old = 37, laser_incr_old = 38;
inline constexpr std::uint8_t tty2 = 42, getaux = 43, bumpstall = 44, hostbaud = 50, estop = 55;
inline constexpr std::uint8_t batteryinfo = 62;
inline constexpr std::uint8_t laser_enable = 230, laser_start = 231, laser_end = 232;
inline constexpr std::uint8_t laser_resolution = 233;
}  // namespace cmd

/// Robot-to-client packet ids.
namespace sip_id {
inline constexpr std::uint8_t standard = 0x32, moving = 0x33, config = 0x20, encoder = 0x90;
inline constexpr std::uint8_t laser = 0x60, laser_extended = 0x61;
}  // namespace sip_id

/// Argument type bytes.
inline constexpr std::uint8_t kArgPositive = 0x3B;
inline constexpr std::uint8_t kArgNegative = 0x1B;
inline constexpr std::uint8_t kArgString = 0x2B;

struct Packet {
  std::uint8_t id{0};
  Bytes data;  ///< between the id and the checksum
  bool operator==(const Packet&) const = default;
};

/// Sum of big-endian byte pairs mod 2^16; an odd last byte is XORed in.
std::uint16_t arcos_checksum(std::span<const std::uint8_t> id_and_data);

/// Whole packet bytes. Data longer than kMaxDataBytes is truncated (never sent oversize).
Bytes encode_packet(std::uint8_t id, std::span<const std::uint8_t> data = {});
inline Bytes encode_packet(const Packet& packet) { return encode_packet(packet.id, packet.data); }

/// A command with an integer argument (clamped to -32768..32767; 0x3B/0x1B rule).
Bytes encode_int_command(std::uint8_t id, int value);
/// A command with a string argument (0x2B, length byte, chars; at most 190 chars).
Bytes encode_string_command(std::uint8_t id, const std::string& text);
/// A command with raw bytes after the id (the legacy laser command 31 uses these).
Bytes encode_raw_command(std::uint8_t id, std::span<const std::uint8_t> raw);

/// Integer argument of a command packet, or nullopt if it carries none / is malformed.
std::optional<int> command_int(const Packet& packet);
/// String argument of a command packet.
std::optional<std::string> command_string(const Packet& packet);

/// VEL2's packed argument: high byte left, low byte right, each in units of
/// the model's Vel2Divisor (20 mm/s on every Pioneer in RobotModel's table).
int vel2_argument(int left_mmps, int right_mmps, int divisor_mmps = 20);
/// Inverse of vel2_argument: {left_mmps, right_mmps}.
std::pair<int, int> vel2_wheels_mmps(int argument, int divisor_mmps = 20);

/// Builders for every command the client sends.
namespace build {
Bytes sync0();
Bytes sync1();
Bytes sync2();
Bytes open();
Bytes close();
Bytes pulse();
Bytes enable(bool motors_on);
Bytes vel(int mmps);
Bytes rvel(int degps);
Bytes vel2(int left_mmps, int right_mmps, int divisor_mmps = 20);
Bytes sonar(bool on);
Bytes config();
Bytes estop();
Bytes stop();
Bytes setv(int max_mmps);
Bytes setrv(int max_degps);
Bytes seta(int mmps2);
Bytes hostbaud(int code);
/// Old simulator laser set: power (31 with bytes 11, 1), start/end angle, increment x100, enable.
Bytes laser_power_old();
Bytes laser_start_old(int deg);
Bytes laser_end_old(int deg);
Bytes laser_increment_old(int centideg);
Bytes laser_enable_old(int mode);
/// Newer set: enable (1 -> 0x60, 2 -> 0x61), field of view start/end, resolution x100.
Bytes laser_enable(int mode);
Bytes laser_fov_start(int deg);
Bytes laser_fov_end(int deg);
Bytes laser_resolution(int centideg);
}  // namespace build

/// Counters of what the decoder threw away.
struct DecodeStats {
  std::uint64_t packets{0};  ///< good packets delivered
  std::uint64_t bad_checksum{0};
  std::uint64_t bad_length{0};     ///< N outside 3..kMaxPacketBytes-3
  std::uint64_t unknown_id{0};     ///< well-framed, but an id this side does not know
  std::uint64_t garbage_bytes{0};  ///< bytes skipped while hunting for FA FB
};

/// Stream decoder: feed any bytes, pull whole packets. Resyncs on garbage,
/// skips bad checksums, wrong lengths and unknown ids; never throws on input.
class Decoder {
 public:
  using KnownId = std::function<bool(std::uint8_t id)>;
  explicit Decoder(KnownId known = {}) : known_(std::move(known)) {}
  void feed(std::span<const std::uint8_t> bytes);
  std::optional<Packet> next();
  const DecodeStats& stats() const { return stats_; }

 private:
  Bytes buffer_;
  std::size_t start_{0};
  KnownId known_;
  DecodeStats stats_;
  void compact();
};

/// Ids a client knows arriving from the robot; ids a robot knows from a client.
bool is_robot_packet_id(std::uint8_t id);
bool is_client_command_id(std::uint8_t id);
/// A client command's name after the handshake (0 PULSE, 1 OPEN, 2 CLOSE, 4 ENABLE, ...);
/// nullptr for an id no robot knows.
const char* command_name(std::uint8_t id);

}  // namespace dcabot::p3dx
