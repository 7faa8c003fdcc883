#include "io/serial.hpp"

#include <fcntl.h>
#include <poll.h>
#include <termios.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

#include "core/error.hpp"
#include "core/time.hpp"

namespace sslkit {
namespace {

speed_t speed_of(int baud) {
  switch (baud) {
    case 1200: return B1200;
    case 2400: return B2400;
    case 4800: return B4800;
    case 9600: return B9600;
    case 19200: return B19200;
    case 38400: return B38400;
    case 57600: return B57600;
    case 115200: return B115200;
    case 230400: return B230400;
    case 460800: return B460800;
    case 500000: return B500000;
    case 576000: return B576000;
    case 921600: return B921600;
    case 1000000: return B1000000;
    case 1152000: return B1152000;
    case 1500000: return B1500000;
    case 2000000: return B2000000;
    case 2500000: return B2500000;
    case 3000000: return B3000000;
    case 3500000: return B3500000;
    case 4000000: return B4000000;
    default: throw UsageError("unsupported baud rate " + std::to_string(baud));
  }
}

}  // namespace

SerialPort::SerialPort(const Endpoint& ep) : name_(ep.path) {
  if (ep.kind != EndpointKind::kSerial) throw UsageError("not a serial endpoint", ep.text);
  fd_ = ::open(ep.path.c_str(), O_RDWR | O_NOCTTY | O_NONBLOCK | O_CLOEXEC);
  if (fd_ < 0) throw Error("cannot open serial device: " + std::string(std::strerror(errno)), ep.path);
  try {
    configure(ep.baud);
  } catch (...) {
    ::close(fd_);
    fd_ = -1;
    throw;
  }
}

SerialPort::SerialPort(int fd, std::string name, int baud) : fd_(fd), name_(std::move(name)) {
  int fl = ::fcntl(fd_, F_GETFL);
  if (fl >= 0) ::fcntl(fd_, F_SETFL, fl | O_NONBLOCK);
  configure(baud);
}

SerialPort::~SerialPort() {
  if (fd_ >= 0) ::close(fd_);
}

void SerialPort::configure(int baud) {
  termios tio{};
  if (::tcgetattr(fd_, &tio) != 0)
    throw Error("not a serial device (tcgetattr: " + std::string(std::strerror(errno)) + ")", name_);
  ::cfmakeraw(&tio);  // no echo, no canonical mode, no signals, 8 data bits
  tio.c_cflag |= CLOCAL | CREAD;  // ignore modem lines, enable the receiver
  tio.c_cflag &= ~static_cast<tcflag_t>(CSTOPB | PARENB | CRTSCTS);  // 8N1, no hardware flow control
  tio.c_iflag &= ~static_cast<tcflag_t>(IXON | IXOFF | IXANY);        // no software flow control
  tio.c_cc[VMIN] = 0;  // reads return what is there; waiting is done with poll
  tio.c_cc[VTIME] = 0;
  speed_t sp = speed_of(baud);
  ::cfsetispeed(&tio, sp);
  ::cfsetospeed(&tio, sp);
  if (::tcsetattr(fd_, TCSANOW, &tio) != 0)
    throw Error("cannot configure the serial device: " + std::string(std::strerror(errno)), name_);
}

std::size_t SerialPort::read(void* buf, std::size_t n, int timeout_ms) {
  for (;;) {
    ssize_t r = ::read(fd_, buf, n);
    if (r > 0) return static_cast<std::size_t>(r);
    if (r == 0) {
      // EOF on a tty means hang-up (device unplugged, pty closed).
      if (timeout_ms == 0) return 0;
    } else if (errno == EINTR) {
      return 0;
    } else if (errno == EIO) {
      throw Error("serial device hung up (I/O error)", name_);
    } else if (errno != EAGAIN && errno != EWOULDBLOCK) {
      throw Error("serial read failed: " + std::string(std::strerror(errno)), name_);
    }
    if (timeout_ms == 0) return 0;
    pollfd p{fd_, POLLIN, 0};
    int pr = ::poll(&p, 1, timeout_ms);
    if (pr <= 0) return 0;
    if (p.revents & (POLLHUP | POLLERR) && !(p.revents & POLLIN)) throw Error("serial device hung up", name_);
    timeout_ms = 0;
  }
}

void SerialPort::write(const void* data, std::size_t n, int timeout_ms) {
  const auto* p = static_cast<const char*>(data);
  std::int64_t deadline = monotonic_ns() + static_cast<std::int64_t>(timeout_ms) * 1000000;
  while (n > 0) {
    ssize_t w = ::write(fd_, p, n);
    if (w > 0) {
      p += w;
      n -= static_cast<std::size_t>(w);
      continue;
    }
    if (w < 0 && errno != EAGAIN && errno != EWOULDBLOCK && errno != EINTR)
      throw Error("serial write failed: " + std::string(std::strerror(errno)), name_);
    std::int64_t left_ms = (deadline - monotonic_ns()) / 1000000;
    if (left_ms <= 0) throw Error("serial write timed out (device not draining)", name_);
    pollfd pf{fd_, POLLOUT, 0};
    ::poll(&pf, 1, static_cast<int>(left_ms));
  }
}

}  // namespace sslkit
