// libFuzzer target: the strict YAML loader (an experiment file, and the same
// bytes as a scenario file) on any input either loads or throws InputError:
// no crash, no hang, no leak, no sanitizer report.
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "dcabot/config/load.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  try {
    (void)dcabot::config::parse_scenario(text, "fuzz.yaml");
  } catch (const dcabot::InputError&) {
  }
  try {
    (void)dcabot::config::parse_config(text, "fuzz.yaml", DCABOT_DATA_DIR);
  } catch (const dcabot::InputError&) {
  }
  return 0;
}
