// libFuzzer target: run.done's reader (experiment/record/run_done_file.hpp,
// common/schema_mapping.hpp). Either the text reads or it is refused with
// InputError; what reads is written again, and that text must read back to
// the same struct and be written the same (the writer's text is a fixed point).
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>
#include <string_view>

#include "dcabot/common/error.hpp"
#include "dcabot/record/run_done_file.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  namespace ex = dcabot::experiment;
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  ex::RunDone done;
  try {
    done = ex::parse_run_done(text, "run.done");
  } catch (const dcabot::InputError&) {
    return 0;
  }
  const std::string written = ex::run_done_text(done);
  const ex::RunDone again = ex::parse_run_done(written, "written");  // must not throw
  if (ex::run_done_text(again) != written) std::abort();
  return 0;
}
