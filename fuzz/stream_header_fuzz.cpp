// libFuzzer target: the recorded stream (stream.bin) reader. An input whose
// first byte is odd is a header text and records, framed here with correct
// checksums so the fuzzer reaches the header's and the records' checks; an
// even one is the file's raw bytes (framing, checksums, cut files). Either
// the stream reads or it is refused with InputError.
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>

#include "blocks.hpp"
#include "dcabot/common/error.hpp"
#include "dcabot/common/files.hpp"
#include "dcabot/experiment/cycle_stream.hpp"
#include "part_file.hpp"

namespace {

namespace ex = dcabot::experiment;

const std::filesystem::path& scratch() {
  static const std::filesystem::path file =
      std::filesystem::temp_directory_path() / ("dcabot_stream_fuzz_" + std::to_string(getpid()));
  return file;
}

/// header text '\0' records: framed as a recorder would, in blocks of three.
void write_framed(std::string_view body) {
  const auto cut = body.find('\0');
  const std::string_view header = body.substr(0, cut);
  std::string_view records = cut == std::string_view::npos ? "" : body.substr(cut + 1);
  ex::PartFile part(scratch());
  ex::BlockWriter blocks(part, std::string_view("DCASTRM\n", 8), ex::kStreamVersion, header);
  for (int n = 1; records.size() >= ex::kStreamRecordBytes; ++n) {
    blocks.add(records.substr(0, ex::kStreamRecordBytes));
    records.remove_prefix(ex::kStreamRecordBytes);
    if (n % 3 == 0) blocks.flush();
  }
  blocks.finish("collisions: 0\n");
  part.commit();
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  const std::string_view body(reinterpret_cast<const char*>(data) + 1, size - 1);
  const bool framed = (data[0] & 1) != 0, partial = (data[0] & 2) != 0;
  if (framed)
    write_framed(body);
  else
    dcabot::write_file_atomic(scratch(), std::string(body));
  try {
    ex::CycleStreamReader reader(scratch(), partial);
    ex::StreamRecord record;
    while (reader.next(record)) {
    }
  } catch (const dcabot::InputError&) {
  }
  std::filesystem::remove(scratch());
  return 0;
}
