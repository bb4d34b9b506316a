#pragma once
// SICK LMS200 telegrams on a serial port: STX, address, uint16 LE length of
// command + data, command, data, CRC-16 LE over everything before it.
#include <cstdint>
#include <optional>
#include <span>
#include <vector>

#include "dcabot/p3dx/bytes.hpp"

namespace dcabot::p3dx::lms {

inline constexpr std::uint8_t kStx = 0x02;
inline constexpr std::uint8_t kHostAddress = 0x00;   ///< telegrams to the scanner
inline constexpr std::uint8_t kReplyAddress = 0x80;  ///< telegrams from the scanner
inline constexpr std::uint8_t kAck = 0x06;
inline constexpr std::uint8_t kNack = 0x15;
inline constexpr std::uint8_t kScanReply = 0xB0;

/// SICK's CRC-16 (polynomial 0x8005, shift-and-XOR form of the LMS manual).
std::uint16_t crc16(std::span<const std::uint8_t> bytes);

struct Telegram {
  std::uint8_t address{kHostAddress};
  Bytes payload;  ///< command byte then data
  bool operator==(const Telegram&) const = default;
};
Bytes encode(const Telegram& telegram);

/// Telegrams the host sends.
Bytes set_baud(int baud);  ///< 0x20 0x40/0x41/0x42; other rates: empty
Bytes set_variant(int fov_deg, int resolution_centideg);  ///< 0x3B: 180/100 or 100/25..100
Bytes continuous_start();                                 ///< 0x20 0x24
Bytes continuous_stop();                                  ///< 0x20 0x25 (request mode)
Bytes install_mode();    ///< 0x20 0x00 "SICK_LMS": needed before 0x77
Bytes request_config();  ///< 0x74
/// 0x77 with a configuration block read back by 0x74 (reply 0xF4), units set to mm.
Bytes set_units_mm(std::span<const std::uint8_t> config_block);
inline constexpr std::size_t kUnitsByte = 6;  ///< index of the units byte in the block

struct DecodeStats {
  std::uint64_t telegrams{0};
  std::uint64_t bad_crc{0};
  std::uint64_t garbage_bytes{0};
};

/// Resyncing stream decoder for scanner replies (address 0x80); never throws.
class Decoder {
 public:
  void feed(std::span<const std::uint8_t> bytes);
  std::optional<Telegram> next();
  const DecodeStats& stats() const { return stats_; }

 private:
  Bytes buffer_;
  DecodeStats stats_;
};

struct Scan {
  std::vector<int> range_raw;  ///< in the units of units_code (mm once configured)
  int units_code{0};           ///< bits 14-15 of the count word: 0 cm, 1 mm, 2 dm
  /// Range in metres of reading i.
  double range_m(std::size_t i) const;
};
/// Parse a 0xB0 payload (command byte included); nullopt if short or inconsistent.
std::optional<Scan> parse_scan(std::span<const std::uint8_t> payload);

}  // namespace dcabot::p3dx::lms
