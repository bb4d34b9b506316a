#include "dcabot/p3dx/transport.hpp"

#include <arpa/inet.h>
#include <fcntl.h>
#include <netdb.h>
#include <netinet/in.h>
#include <netinet/tcp.h>
#include <poll.h>
#include <sys/socket.h>
#include <termios.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstring>

namespace dcabot::p3dx {
namespace {

[[noreturn]] void fail(const std::string& what) {
  throw LinkError(what + ": " + std::strerror(errno));
}

int timeout_ms(double timeout_s) {
  return timeout_s <= 0 ? 0 : static_cast<int>(std::ceil(timeout_s * 1000.0));
}

speed_t speed_for(int baud) {
  switch (baud) {
    case 9600:
      return B9600;
    case 19200:
      return B19200;
    case 38400:
      return B38400;
    case 57600:
      return B57600;
    case 115200:
      return B115200;
    default:
      throw LinkError("unsupported baud rate " + std::to_string(baud));
  }
}

}  // namespace

FdStream::FdStream(int fd, bool is_tty) : fd_(fd), is_tty_(is_tty) {}

FdStream::~FdStream() {
  if (fd_ >= 0) ::close(fd_);
}

void FdStream::write(std::span<const std::uint8_t> bytes) {
  std::size_t done = 0;
  while (done < bytes.size()) {
    // MSG_NOSIGNAL: a vanished peer must raise LinkError, not SIGPIPE.
    const ssize_t n = is_tty_ ? ::write(fd_, bytes.data() + done, bytes.size() - done)
                              : ::send(fd_, bytes.data() + done, bytes.size() - done, MSG_NOSIGNAL);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0 && (errno == EAGAIN || errno == EWOULDBLOCK)) {
      pollfd p{fd_, POLLOUT, 0};
      if (::poll(&p, 1, 1000) <= 0) throw LinkError("write timed out");
      continue;
    }
    if (n <= 0) fail("write");
    done += static_cast<std::size_t>(n);
  }
}

std::size_t FdStream::read(std::span<std::uint8_t> out, double timeout_s) {
  pollfd p{fd_, POLLIN, 0};
  const int ready = ::poll(&p, 1, timeout_ms(timeout_s));
  if (ready < 0 && errno == EINTR) return 0;
  if (ready < 0) fail("poll");
  if (ready == 0) return 0;
  const ssize_t n = ::read(fd_, out.data(), out.size());
  if (n < 0 && (errno == EINTR || errno == EAGAIN)) return 0;
  if (n < 0) fail("read");
  if (n == 0) throw LinkClosed();
  return static_cast<std::size_t>(n);
}

void FdStream::set_baud(int baud) {
  if (!is_tty_) return;
  termios tio{};
  if (::tcgetattr(fd_, &tio) != 0) fail("tcgetattr");
  ::cfsetispeed(&tio, speed_for(baud));
  ::cfsetospeed(&tio, speed_for(baud));
  if (::tcsetattr(fd_, TCSADRAIN, &tio) != 0) fail("tcsetattr");
}

void FdStream::drain() {
  if (is_tty_ && ::tcdrain(fd_) != 0) fail("tcdrain");
}

bool FdStream::close_output(double drain_s) {
  if (is_tty_) return ::tcdrain(fd_) == 0;
  // close() with unread input would send a reset, and a peer that sees the
  // reset first may drop commands it has not read yet; so: FIN after the data,
  // then keep reading until the peer closes (it has read everything) or drain_s.
  if (::shutdown(fd_, SHUT_WR) != 0) return false;
  const auto deadline = std::chrono::steady_clock::now() +
                        std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                            std::chrono::duration<double>(drain_s));
  std::uint8_t sink[1024];
  for (;;) {
    const double left_s =
        std::chrono::duration<double>(deadline - std::chrono::steady_clock::now()).count();
    if (left_s <= 0) return false;
    pollfd p{fd_, POLLIN, 0};
    const int ready = ::poll(&p, 1, timeout_ms(left_s));
    if (ready < 0 && errno == EINTR) continue;
    if (ready <= 0) return false;
    const ssize_t n = ::read(fd_, sink, sizeof sink);
    if (n == 0) return true;
    if (n < 0 && errno != EINTR && errno != EAGAIN) return false;
  }
}

std::unique_ptr<ByteStream> open_serial(const std::string& path, int baud) {
  const int fd = ::open(path.c_str(), O_RDWR | O_NOCTTY | O_NONBLOCK | O_CLOEXEC);
  if (fd < 0) fail("open " + path);
  auto stream = std::make_unique<FdStream>(fd, true);
  termios tio{};
  if (::tcgetattr(fd, &tio) != 0) fail("tcgetattr " + path);
  ::cfmakeraw(&tio);
  tio.c_cflag |= CLOCAL | CREAD;
  tio.c_cflag &= ~static_cast<tcflag_t>(CSTOPB | PARENB | CRTSCTS);
  tio.c_cc[VMIN] = 0;
  tio.c_cc[VTIME] = 0;
  ::cfsetispeed(&tio, speed_for(baud));
  ::cfsetospeed(&tio, speed_for(baud));
  if (::tcsetattr(fd, TCSANOW, &tio) != 0) fail("tcsetattr " + path);
  ::tcflush(fd, TCIOFLUSH);
  return stream;
}

std::optional<std::pair<std::string, int>> parse_tcp_url(const std::string& port) {
  const std::string prefix = "tcp://";
  if (port.rfind(prefix, 0) != 0) return std::nullopt;
  const std::string rest = port.substr(prefix.size());
  const auto colon = rest.rfind(':');
  if (colon == std::string::npos || colon == 0 || colon + 1 == rest.size()) return std::nullopt;
  int number = 0;
  for (char c : rest.substr(colon + 1)) {
    if (c < '0' || c > '9' || number > 65535) return std::nullopt;
    number = number * 10 + (c - '0');
  }
  if (number < 1 || number > 65535) return std::nullopt;
  return std::pair{rest.substr(0, colon), number};
}

std::unique_ptr<ByteStream> connect_tcp(const std::string& host, int port, double timeout_s) {
  addrinfo hints{};
  hints.ai_family = AF_INET;
  hints.ai_socktype = SOCK_STREAM;
  addrinfo* found = nullptr;
  if (::getaddrinfo(host.c_str(), std::to_string(port).c_str(), &hints, &found) != 0 || !found)
    throw LinkError("cannot resolve " + host);
  const int fd = ::socket(AF_INET, SOCK_STREAM | SOCK_CLOEXEC | SOCK_NONBLOCK, 0);
  if (fd < 0) {
    ::freeaddrinfo(found);
    fail("socket");
  }
  auto stream = std::make_unique<FdStream>(fd, false);
  const int rc = ::connect(fd, found->ai_addr, found->ai_addrlen);
  ::freeaddrinfo(found);
  if (rc != 0 && errno != EINPROGRESS) fail("connect " + host + ":" + std::to_string(port));
  pollfd p{fd, POLLOUT, 0};
  if (::poll(&p, 1, timeout_ms(timeout_s)) <= 0) throw LinkError("connect timed out");
  int err = 0;
  socklen_t len = sizeof err;
  ::getsockopt(fd, SOL_SOCKET, SO_ERROR, &err, &len);
  if (err != 0) {
    errno = err;
    fail("connect " + host + ":" + std::to_string(port));
  }
  const int one = 1;
  ::setsockopt(fd, IPPROTO_TCP, TCP_NODELAY, &one, sizeof one);
  return stream;
}

std::unique_ptr<ByteStream> open_link(const std::string& port, int baud) {
  if (auto tcp = parse_tcp_url(port)) return connect_tcp(tcp->first, tcp->second, 5.0);
  return open_serial(port, baud);
}

std::pair<std::unique_ptr<FdStream>, std::unique_ptr<FdStream>> stream_pair() {
  int fds[2];
  if (::socketpair(AF_UNIX, SOCK_STREAM | SOCK_CLOEXEC, 0, fds) != 0) fail("socketpair");
  return {std::make_unique<FdStream>(fds[0], false), std::make_unique<FdStream>(fds[1], false)};
}

TcpListener::TcpListener(const std::string& host, int port) {
  fd_ = ::socket(AF_INET, SOCK_STREAM | SOCK_CLOEXEC, 0);
  if (fd_ < 0) fail("socket");
  const int one = 1;
  ::setsockopt(fd_, SOL_SOCKET, SO_REUSEADDR, &one, sizeof one);
  sockaddr_in addr{};
  addr.sin_family = AF_INET;
  addr.sin_port = htons(static_cast<std::uint16_t>(port));
  if (::inet_pton(AF_INET, host.c_str(), &addr.sin_addr) != 1) {
    ::close(fd_);
    throw LinkError("not an IPv4 address: " + host);
  }
  auto* generic = reinterpret_cast<sockaddr*>(&addr);
  if (::bind(fd_, generic, sizeof addr) != 0 || ::listen(fd_, 4) != 0) {
    const std::string what = "listen on " + host + ":" + std::to_string(port);
    const int saved = errno;
    ::close(fd_);
    errno = saved;
    fail(what);
  }
  socklen_t len = sizeof addr;
  ::getsockname(fd_, generic, &len);
  port_ = ntohs(addr.sin_port);
}

TcpListener::~TcpListener() {
  if (fd_ >= 0) ::close(fd_);
}

std::unique_ptr<FdStream> TcpListener::accept(double timeout_s) {
  using Clock = std::chrono::steady_clock;
  if (const auto now = Clock::now(); now < retry_at_) {  // backing off: wait, never spin
    const double left_s = std::chrono::duration<double>(retry_at_ - now).count();
    ::poll(nullptr, 0, timeout_ms(std::min(timeout_s, left_s)));
    return nullptr;
  }
  pollfd p{fd_, POLLIN, 0};
  if (::poll(&p, 1, timeout_ms(timeout_s)) <= 0) return nullptr;
  // Non-blocking: a peer that stops reading makes write() fail after 1 s
  // instead of freezing the serve loop (and with it the simulated robot).
  const int fd = ::accept4(fd_, nullptr, nullptr, SOCK_CLOEXEC | SOCK_NONBLOCK);
  if (fd < 0) {
    if (errno == EMFILE || errno == ENFILE || errno == ENOBUFS || errno == ENOMEM) {
      ++accept_failures_;
      backoff_s_ = std::min(backoff_s_ > 0 ? 2 * backoff_s_ : 0.05, 1.0);
      retry_at_ = Clock::now() + std::chrono::duration_cast<Clock::duration>(
                                     std::chrono::duration<double>(backoff_s_));
    }
    return nullptr;
  }
  backoff_s_ = 0;
  const int one = 1;
  ::setsockopt(fd, IPPROTO_TCP, TCP_NODELAY, &one, sizeof one);
  return std::make_unique<FdStream>(fd, false);
}

}  // namespace dcabot::p3dx
