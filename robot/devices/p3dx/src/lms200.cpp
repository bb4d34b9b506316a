#include "dcabot/p3dx/lms200.hpp"

#include <algorithm>

namespace dcabot::p3dx::lms {

std::uint16_t crc16(std::span<const std::uint8_t> bytes) {
  unsigned crc = 0;
  unsigned previous = 0;
  for (std::uint8_t byte : bytes) {
    if (crc & 0x8000U) {
      crc = ((crc & 0x7FFFU) << 1U) ^ 0x8005U;
    } else {
      crc <<= 1U;
    }
    crc = (crc ^ (byte | (previous << 8U))) & 0xFFFFU;
    previous = byte;
  }
  return static_cast<std::uint16_t>(crc);
}

Bytes encode(const Telegram& telegram) {
  ByteWriter w;
  w.u8(kStx);
  w.u8(telegram.address);
  w.u16(static_cast<unsigned>(telegram.payload.size()));
  w.bytes(telegram.payload);
  w.u16(crc16(w.data()));
  return w.take();
}

Bytes set_baud(int baud) {
  switch (baud) {
    case 38400:
      return encode({kHostAddress, {0x20, 0x40}});
    case 19200:
      return encode({kHostAddress, {0x20, 0x41}});
    case 9600:
      return encode({kHostAddress, {0x20, 0x42}});
    default:
      return {};
  }
}

Bytes set_variant(int fov_deg, int resolution_centideg) {
  ByteWriter w;
  w.u8(0x3B);
  w.u16(static_cast<unsigned>(fov_deg));
  w.u16(static_cast<unsigned>(resolution_centideg));
  return encode({kHostAddress, w.take()});
}

Bytes continuous_start() { return encode({kHostAddress, {0x20, 0x24}}); }
Bytes continuous_stop() { return encode({kHostAddress, {0x20, 0x25}}); }

Bytes install_mode() {
  Bytes payload{0x20, 0x00};
  for (char c : std::string_view("SICK_LMS")) payload.push_back(static_cast<std::uint8_t>(c));
  return encode({kHostAddress, payload});
}

Bytes request_config() { return encode({kHostAddress, {0x74}}); }

Bytes set_units_mm(std::span<const std::uint8_t> config_block) {
  Bytes payload{0x77};
  payload.insert(payload.end(), config_block.begin(), config_block.end());
  if (config_block.size() > kUnitsByte) payload[1 + kUnitsByte] = 0x01;
  return encode({kHostAddress, payload});
}

void Decoder::feed(std::span<const std::uint8_t> bytes) {
  buffer_.insert(buffer_.end(), bytes.begin(), bytes.end());
}

std::optional<Telegram> Decoder::next() {
  constexpr std::size_t kMaxPayload = 1000;  // 0xB0 with 401 readings is ~805 bytes
  std::size_t start = 0;
  std::optional<Telegram> found;
  while (start + 4 <= buffer_.size()) {
    if (buffer_[start] != kStx || buffer_[start + 1] != kReplyAddress) {
      ++start;
      ++stats_.garbage_bytes;
      continue;
    }
    const std::size_t len = buffer_[start + 2] | (buffer_[start + 3] << 8U);
    if (len == 0 || len > kMaxPayload) {
      ++start;
      ++stats_.garbage_bytes;
      continue;
    }
    if (start + 4 + len + 2 > buffer_.size()) break;
    const auto frame = std::span<const std::uint8_t>(buffer_).subspan(start, 4 + len);
    const unsigned crc = buffer_[start + 4 + len] | (buffer_[start + 5 + len] << 8U);
    if (crc16(frame) != crc) {
      ++stats_.bad_crc;
      ++start;
      continue;
    }
    found = Telegram{kReplyAddress, Bytes(frame.begin() + 4, frame.end())};
    start += 4 + len + 2;
    ++stats_.telegrams;
    break;
  }
  buffer_.erase(buffer_.begin(), buffer_.begin() + static_cast<std::ptrdiff_t>(start));
  return found;
}

double Scan::range_m(std::size_t i) const {
  const double unit_m = units_code == 1 ? 0.001 : units_code == 2 ? 0.1 : 0.01;
  return range_raw.at(i) * unit_m;
}

std::optional<Scan> parse_scan(std::span<const std::uint8_t> payload) {
  if (payload.size() < 3 || payload[0] != kScanReply) return std::nullopt;
  const unsigned word = payload[1] | (payload[2] << 8U);
  const std::size_t count = word & 0x3FFU;
  if (payload.size() < 3 + 2 * count) return std::nullopt;
  Scan scan;
  scan.units_code = static_cast<int>((word >> 14U) & 0x3U);
  for (std::size_t i = 0; i < count; ++i) {
    // Bits 13-15 of each value are flags (dazzle, field hits); bits 0-12 are the range.
    const unsigned value = payload[3 + 2 * i] | (payload[4 + 2 * i] << 8U);
    scan.range_raw.push_back(static_cast<int>(value & 0x1FFFU));
  }
  return scan;
}

}  // namespace dcabot::p3dx::lms
