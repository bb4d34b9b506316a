#include "part_file.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <stdexcept>
#include <system_error>

namespace dcabot::experiment {
namespace fs = std::filesystem;

namespace {
constexpr std::size_t kBufferBytes = 1 << 20;  // flush early rather than hold more
}

fs::path part_path(const fs::path& path) { return path.string() + ".part"; }

PartFile::PartFile(fs::path path) : path_(std::move(path)), part_(part_path(path_)) {
  fd_ = ::open(part_.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd_ < 0)
    throw std::runtime_error("cannot write " + part_.string() + ": " + std::strerror(errno));
  buffer_.reserve(kBufferBytes);
}

PartFile::~PartFile() {
  if (fd_ >= 0) ::close(fd_);
}

void PartFile::append(std::string_view bytes) {
  if (fd_ < 0) throw std::logic_error(path_.string() + ": appended to after commit");
  buffer_ += bytes;
  size_ += bytes.size();
  if (buffer_.size() >= kBufferBytes) flush();
}

void PartFile::write_all(std::string_view bytes) {
  while (!bytes.empty()) {
    const ssize_t n = ::write(fd_, bytes.data(), bytes.size());
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0)
      throw std::runtime_error("write failed: " + part_.string() + ": " + std::strerror(errno));
    bytes.remove_prefix(static_cast<std::size_t>(n));
  }
}

void PartFile::flush() {
  if (fd_ < 0 || buffer_.empty()) return;
  write_all(buffer_);
  buffer_.clear();
}

void PartFile::commit() {
  if (fd_ < 0) return;
  flush();
  const int fd = fd_;
  fd_ = -1;
  if (::close(fd) != 0)
    throw std::runtime_error("write failed: " + part_.string() + ": " + std::strerror(errno));
  std::error_code ec;
  fs::rename(part_, path_, ec);
  if (ec) throw std::runtime_error("cannot rename " + part_.string() + ": " + ec.message());
}

}  // namespace dcabot::experiment
