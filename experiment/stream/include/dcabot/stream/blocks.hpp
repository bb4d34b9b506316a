#pragma once
// The framing shared by the recorded streams (stream.bin, sensors.bin; see
// experiment/stream/STREAM-FORMAT.md): a checked file header, then the records in
// blocks, each with its own FNV-1a 64 checksum, then an end block. A run
// writes a block at least once a second, so a reader can cut a recording that
// was interrupted at its last whole block, and a damaged block is named by its
// byte offset.
//
//   file header: magic (8 bytes) | u32 version | u32 H | H bytes of text |
//                u64 FNV-1a 64 of all the bytes before it
//   block:       u32 count (1..kMaxBlockRecords) | u64 index of its first record |
//                u32 P | P bytes of records | u64 FNV-1a 64 of the block's bytes before it
//   end block:   the same with count 0, index = the number of records, and the
//                trailer text as its P bytes
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>
#include <string_view>

#include "dcabot/stream/part_file.hpp"

namespace dcabot::experiment {

inline constexpr std::uint32_t kMaxBlockRecords = 1u << 16;
inline constexpr std::uint32_t kMaxBlockBytes = 64u << 20;
inline constexpr std::uint32_t kMaxHeaderBytes = 1u << 20;

/// The checked file header's bytes.
std::string block_file_header(std::string_view magic, std::uint32_t version, std::string_view text);

/// Collects records into blocks and appends them to a PartFile.
class BlockWriter {
 public:
  /// Appends the file header to `file`.
  BlockWriter(PartFile& file, std::string_view magic, std::uint32_t version,
              std::string_view header_text);
  void add(std::string_view record);
  /// Closes the current block (if it holds records) and flushes the file.
  void flush();
  /// flush(), then the end block with `trailer`.
  void finish(std::string_view trailer);
  std::uint64_t records() const { return next_index_ + count_; }

 private:
  void end_block();

  PartFile& file_;
  std::string payload_;
  std::uint32_t count_{0};
  std::uint64_t next_index_{0};
};

/// One block read back: its records' bytes and where it starts.
struct Block {
  std::uint32_t count{0};
  std::uint64_t first_index{0};
  std::uint64_t offset{0};  ///< byte offset of the block in the file
  std::string payload;
};

/// Reads a blocked file one block at a time (memory of one block). Every
/// problem is an InputError naming the file and the byte offset.
class BlockReader {
 public:
  /// `partial`: a file that ends without its end block (an interrupted
  /// recording) ends at its last whole block instead of being refused.
  BlockReader(const std::filesystem::path& file, std::string_view magic, std::uint32_t version,
              bool partial);
  const std::string& header_text() const { return header_; }
  /// The next block of records; false after the last one.
  bool next(Block& block);
  /// True once the end block was read (the recording was finished).
  bool complete() const { return complete_; }
  const std::string& trailer() const { return trailer_; }
  std::uint64_t records() const { return records_; }
  /// Byte offset of the end of the last whole block read.
  std::uint64_t offset() const { return offset_; }
  const std::string& name() const { return name_; }
  [[noreturn]] void fail(std::uint64_t offset, const std::string& why) const;

 private:
  /// Reads n bytes; false when the file ends first.
  bool read(char* out, std::size_t n);
  bool cut(std::uint64_t at);

  std::string name_;
  std::ifstream in_;
  bool partial_;
  std::string header_;
  std::string trailer_;
  bool complete_{false};
  bool ended_{false};
  std::uint64_t records_{0};
  std::uint64_t offset_{0};
};

}  // namespace dcabot::experiment
