#include "lms200_reader.hpp"

#include <thread>

namespace dcabot::p3dx {

Lms200Reader::Lms200Reader(std::unique_ptr<ByteStream> link, int baud) : link_(std::move(link)) {
  const Bytes switch_baud = lms::set_baud(baud);
  if (!switch_baud.empty()) {
    link_->write(switch_baud);
    // The scanner acknowledges at the old rate, then changes; give it time.
    std::this_thread::sleep_for(std::chrono::milliseconds(200));
    link_->set_baud(baud);
  }
  link_->write(lms::set_variant(180, 100));
  // Units stay at the factory default (mm); see lms::set_units_mm to change them.
  link_->write(lms::continuous_start());
}

Lms200Reader::~Lms200Reader() {
  try {
    link_->write(lms::continuous_stop());
  } catch (const LinkError&) {
  }
}

std::optional<std::vector<float>> Lms200Reader::poll() {
  std::uint8_t buffer[1024];
  for (;;) {
    const std::size_t n = link_->read(buffer, 0.0);
    if (n == 0) break;
    decoder_.feed(std::span(buffer, n));
  }
  std::optional<std::vector<float>> newest;
  while (auto telegram = decoder_.next()) {
    auto scan = lms::parse_scan(telegram->payload);
    if (!scan) continue;  // acknowledgements and status replies
    std::vector<float> range_m(scan->range_raw.size());
    for (std::size_t i = 0; i < range_m.size(); ++i)
      range_m[i] = static_cast<float>(scan->range_m(i));
    newest = std::move(range_m);
  }
  return newest;
}

}  // namespace dcabot::p3dx
