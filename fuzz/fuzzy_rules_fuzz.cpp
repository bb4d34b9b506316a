// libFuzzer target: a fuzzy rule base (classifier.fuzzy.rules, FuzzyLite
// Language) on any input either loads into a model whose anomaly is a finite
// number for any signals, or is refused with InputError.
#include <fl/Headers.h>

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "dcabot/classify/fuzzy.hpp"
#include "dcabot/common/error.hpp"

// fuzzylite 6.0 leaks on its error paths (the proposition it was building
// when a rule does not parse, a defuzzifier it replaces, ...): library bugs
// of paths dcabot only takes to refuse the file. LeakSanitizer ignores leaks
// allocated inside libfuzzylite; dcabot owns the engine it returns at once.
extern "C" const char* __lsan_default_suppressions();
extern "C" const char* __lsan_default_suppressions() { return "leak:libfuzzylite.so\n"; }

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  fl::fuzzylite::setLogging(false);  // fuzzylite logs each rule it drops; dcabot refuses them
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  try {
    const auto model = dcabot::classify::FuzzyModel::from_text(text, "fuzz.fll");
    for (const dcabot::dca::Signals s :
         {dcabot::dca::Signals{0, 0, 0}, {50, 20, 80}, {100, 100, 100}})
      if (!std::isfinite(model.anomaly(s))) __builtin_trap();
  } catch (const dcabot::InputError&) {
  }
  return 0;
}
