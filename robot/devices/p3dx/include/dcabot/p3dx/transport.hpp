#pragma once
// A tiny byte-stream interface with read timeouts, and its POSIX backends:
// serial (termios, 8N1), TCP client, TCP listener, and socketpairs for tests.
#include <chrono>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <optional>
#include <span>
#include <stdexcept>
#include <string>
#include <utility>

namespace dcabot::p3dx {

/// The link failed or was closed by the other end.
class LinkError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// The other end closed the link (end of stream).
class LinkClosed : public LinkError {
 public:
  LinkClosed() : LinkError("link closed by the other end") {}
};

class ByteStream {
 public:
  virtual ~ByteStream() = default;
  /// Writes everything or throws LinkError.
  virtual void write(std::span<const std::uint8_t> bytes) = 0;
  /// Waits up to timeout_s for bytes; returns how many were read (0 on timeout).
  /// Throws LinkError when the other end has closed.
  virtual std::size_t read(std::span<std::uint8_t> out, double timeout_s) = 0;
  /// Change the line rate (serial only; a no-op elsewhere).
  virtual void set_baud(int /*baud*/) {}
  /// Waits until everything written has left this end (serial: tcdrain). Throws LinkError.
  virtual void drain() {}
  /// The last write: afterwards nothing more can be written. Makes sure what was
  /// written reaches the other end before the link goes: a serial line drains; a
  /// socket half-closes (FIN after the data) and reads and drops what the other
  /// end still sends until it closes too, or drain_s passes. Never throws.
  /// Returns true if the other end is known to have it all (serial: drained;
  /// socket: it closed after reading up to our FIN).
  virtual bool close_output(double /*drain_s*/) { return false; }
};

/// Owns a file descriptor (socket, pipe or tty).
class FdStream : public ByteStream {
 public:
  FdStream(int fd, bool is_tty);
  ~FdStream() override;
  FdStream(const FdStream&) = delete;
  FdStream& operator=(const FdStream&) = delete;
  void write(std::span<const std::uint8_t> bytes) override;
  std::size_t read(std::span<std::uint8_t> out, double timeout_s) override;
  void set_baud(int baud) override;
  void drain() override;
  bool close_output(double drain_s) override;
  int fd() const { return fd_; }

 private:
  int fd_;
  bool is_tty_;
};

/// A serial port at `baud` 8N1, raw mode, no flow control. Throws LinkError.
std::unique_ptr<ByteStream> open_serial(const std::string& path, int baud);
/// A TCP connection to host:port. Throws LinkError.
std::unique_ptr<ByteStream> connect_tcp(const std::string& host, int port, double timeout_s);
/// `tcp://host:port` or a device path.
std::unique_ptr<ByteStream> open_link(const std::string& port, int baud);
/// Splits `tcp://host:port`; nullopt if `port` is not of that form.
std::optional<std::pair<std::string, int>> parse_tcp_url(const std::string& port);
/// Two connected ends (AF_UNIX socketpair), for tests.
std::pair<std::unique_ptr<FdStream>, std::unique_ptr<FdStream>> stream_pair();

/// Listening TCP socket on host:port (port 0 = pick a free one).
class TcpListener {
 public:
  TcpListener(const std::string& host, int port);
  ~TcpListener();
  TcpListener(const TcpListener&) = delete;
  TcpListener& operator=(const TcpListener&) = delete;
  int port() const { return port_; }
  /// Waits up to timeout_s for a connection. When accept fails for want of
  /// descriptors or memory (EMFILE, ENFILE, ENOBUFS, ENOMEM) the listener backs
  /// off (50 ms, doubling to 1 s): until then accept only waits out timeout_s,
  /// so a caller's loop sleeps instead of spinning on a ready listener.
  std::unique_ptr<FdStream> accept(double timeout_s);
  /// accept() calls that failed for want of resources.
  std::uint64_t accept_failures() const { return accept_failures_; }

 private:
  int fd_{-1};
  int port_{0};
  std::chrono::steady_clock::time_point retry_at_{};
  double backoff_s_{0};
  std::uint64_t accept_failures_{0};
};

}  // namespace dcabot::p3dx
