#pragma once
// A file that grows while a run goes: bytes go to NAME.part through a buffer,
// flush() hands them to the operating system (a killed process loses nothing
// flushed), commit() closes the file and renames NAME.part to NAME. A file
// never committed stays NAME.part, so a whole NAME is always a finished one.
#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>

namespace dcabot::experiment {

/// The temporary name of `path` while it is written: NAME.part.
std::filesystem::path part_path(const std::filesystem::path& path);

class PartFile {
 public:
  /// Creates (or truncates) NAME.part; std::runtime_error if it cannot.
  explicit PartFile(std::filesystem::path path);
  /// Closes NAME.part without renaming it (an unfinished file keeps its name).
  ~PartFile();
  PartFile(const PartFile&) = delete;
  PartFile& operator=(const PartFile&) = delete;

  void append(std::string_view bytes);
  /// Writes the buffered bytes to the file (std::runtime_error on failure).
  void flush();
  /// flush(), close and rename NAME.part to NAME. Nothing may be appended after it.
  void commit();
  /// Closes and removes NAME.part (a file that must not outlive a failed run). Never throws.
  void discard() noexcept;
  /// Bytes appended so far.
  std::uint64_t size() const { return size_; }
  const std::filesystem::path& path() const { return path_; }

 private:
  void write_all(std::string_view bytes);

  std::filesystem::path path_;
  std::filesystem::path part_;
  int fd_{-1};
  std::string buffer_;
  std::uint64_t size_{0};
};

}  // namespace dcabot::experiment
