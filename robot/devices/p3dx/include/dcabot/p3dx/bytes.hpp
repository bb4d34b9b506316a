#pragma once
// Little-endian byte writer and a bounds-checked reader for packet payloads.
// The reader never throws: reading past the end sets ok() to false and yields 0.
#include <cstddef>
#include <cstdint>
#include <span>
#include <string>
#include <vector>

namespace dcabot::p3dx {

using Bytes = std::vector<std::uint8_t>;

class ByteWriter {
 public:
  void u8(unsigned value) { out_.push_back(static_cast<std::uint8_t>(value & 0xFFU)); }
  void u16(unsigned value) {
    u8(value);
    u8(value >> 8U);
  }
  void i16(int value) { u16(static_cast<unsigned>(value) & 0xFFFFU); }
  void u32(std::uint32_t value) {
    u16(value & 0xFFFFU);
    u16(value >> 16U);
  }
  /// NUL-terminated string, as ARCOS packs names.
  void cstr(const std::string& text) {
    for (char c : text) u8(static_cast<unsigned char>(c));
    u8(0);
  }
  void bytes(std::span<const std::uint8_t> data) {
    out_.insert(out_.end(), data.begin(), data.end());
  }
  const Bytes& data() const { return out_; }
  Bytes take() { return std::move(out_); }

 private:
  Bytes out_;
};

class ByteReader {
 public:
  explicit ByteReader(std::span<const std::uint8_t> data) : data_(data) {}
  unsigned u8() {
    if (pos_ >= data_.size()) {
      ok_ = false;
      return 0;
    }
    return data_[pos_++];
  }
  unsigned u16() {
    unsigned lo = u8();
    unsigned hi = u8();
    return lo | (hi << 8U);
  }
  int i16() {
    unsigned raw = u16();
    return raw >= 0x8000U ? static_cast<int>(raw) - 0x10000 : static_cast<int>(raw);
  }
  std::uint32_t u32() {
    std::uint32_t lo = u16();
    std::uint32_t hi = u16();
    return lo | (hi << 16U);
  }
  /// Up to the next NUL (consumed); a string running off the end clears ok().
  std::string cstr() {
    std::string text;
    while (pos_ < data_.size() && data_[pos_] != 0)
      text.push_back(static_cast<char>(data_[pos_++]));
    if (pos_ >= data_.size()) {
      ok_ = false;
      return text;
    }
    ++pos_;
    return text;
  }
  std::size_t remaining() const { return data_.size() - pos_; }
  bool ok() const { return ok_; }

 private:
  std::span<const std::uint8_t> data_;
  std::size_t pos_{0};
  bool ok_{true};
};

}  // namespace dcabot::p3dx
