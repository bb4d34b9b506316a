#pragma once
// A SICK LMS200 on its own serial port: switch to the configured baud rate,
// 180 deg / 1 deg, continuous output; non-blocking reads of 0xB0 scans.
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "dcabot/p3dx/lms200.hpp"
#include "dcabot/p3dx/transport.hpp"

namespace dcabot::p3dx {

class Lms200Reader {
 public:
  Lms200Reader(std::unique_ptr<ByteStream> link, int baud);
  ~Lms200Reader();
  /// Drains what has arrived; returns the newest complete scan, if any (metres).
  std::optional<std::vector<float>> poll();

 private:
  std::unique_ptr<ByteStream> link_;
  lms::Decoder decoder_;
};

}  // namespace dcabot::p3dx
