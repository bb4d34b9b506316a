// libFuzzer: the server-side ARCOS decoder and command argument parsers.
#include <cstddef>
#include <cstdint>

#include "dcabot/p3dx/arcos_codec.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace dcabot::p3dx;
  Decoder decoder(is_client_command_id);
  for (std::size_t i = 0; i < size; i += 7) {
    const std::size_t n = size - i < 7 ? size - i : 7;
    decoder.feed({data + i, n});
    while (auto p = decoder.next()) {
      if (auto v = command_int(*p)) (void)vel2_wheels_mmps(*v);
      (void)command_string(*p);
    }
  }
  return 0;
}
