// libFuzzer: the client-side ARCOS decoder and every robot message parser.
#include <cstddef>
#include <cstdint>

#include "dcabot/p3dx/arcos_messages.hpp"
#include "dcabot/p3dx/lms200.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace dcabot::p3dx;
  Decoder decoder(is_robot_packet_id);
  // Feed in two pieces so packets split across reads are exercised too.
  const std::size_t half = size / 2;
  decoder.feed({data, half});
  while (auto p = decoder.next()) {
    (void)decode_sip(*p);
    (void)decode_sync2_reply(*p);
    (void)decode_config_reply(*p);
    (void)decode_laser(*p);
  }
  decoder.feed({data + half, size - half});
  while (auto p = decoder.next()) {
    if (auto sip = decode_sip(*p)) (void)encode_sip(*sip);
    (void)decode_config_reply(*p);
    (void)decode_laser(*p);
  }
  lms::Decoder scanner;
  scanner.feed({data, size});
  while (auto t = scanner.next()) (void)lms::parse_scan(t->payload);
  return 0;
}
