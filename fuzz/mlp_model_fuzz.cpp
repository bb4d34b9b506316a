// libFuzzer target: an MLP model file (classifier.mlp.model) on any input
// either loads into a network that answers a finite number for any row, or
// is refused with InputError: no crash, no sanitizer report, no NaN verdict.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "dcabot/classify/mlp.hpp"
#include "dcabot/common/error.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    const auto model = dcabot::classify::MlpModel::from_text(text, "fuzz.yml");
    const std::vector<float> row(static_cast<std::size_t>(3 * (model.history() + 1)), 0.5F);
    if (!std::isfinite(model.output(row))) __builtin_trap();
  } catch (const dcabot::InputError&) {
  }
  return 0;
}
