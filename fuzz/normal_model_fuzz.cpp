// libFuzzer target: a model of normal (robot.pamp.model) on any input either
// loads into a model that predicts one finite reading per output for any
// pose, or is refused with InputError: no crash, no sanitizer report.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <string>

#include "dcabot/classify/normal_model.hpp"
#include "dcabot/common/error.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    const auto model = dcabot::classify::NormalModel::from_text(text, "fuzz.yml");
    const auto reading = model.predict(1.5, 1.5, 45);
    if (reading.size() != static_cast<std::size_t>(model.features().outputs())) __builtin_trap();
    for (double v : reading)
      if (!(v >= 0 && v <= 1)) __builtin_trap();
  } catch (const dcabot::InputError&) {
  }
  return 0;
}
