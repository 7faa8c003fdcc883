#include "io/udp.hpp"

#include <arpa/inet.h>
#include <fcntl.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

#include "core/error.hpp"

namespace sslkit {
namespace {

std::string err_text() { return std::strerror(errno); }

int make_socket(const Endpoint& ep) {
  int fd = ::socket(AF_INET, SOCK_DGRAM | SOCK_NONBLOCK | SOCK_CLOEXEC, 0);
  if (fd < 0) throw Error("cannot create a UDP socket: " + err_text(), ep.text);
  return fd;
}

void set_opt(int fd, int level, int name, const void* v, socklen_t len, const Endpoint& ep, const char* what) {
  if (::setsockopt(fd, level, name, v, len) != 0) {
    std::string e = err_text();
    ::close(fd);
    throw Error(std::string("cannot set ") + what + ": " + e, ep.text);
  }
}

}  // namespace

UdpReceiver::UdpReceiver(const Endpoint& ep) : ep_(ep), buf_(kMaxDatagram + 1, '\0') {
  if (!ep.is_network()) throw UsageError("not a UDP endpoint", ep.text);
  fd_ = make_socket(ep);
  int one = 1;
  set_opt(fd_, SOL_SOCKET, SO_REUSEADDR, &one, sizeof one, ep, "SO_REUSEADDR");
  set_opt(fd_, SOL_SOCKET, SO_REUSEPORT, &one, sizeof one, ep, "SO_REUSEPORT");
  // Vision from 4-8 cameras arrives in bursts; a larger buffer avoids drops.
  int rcvbuf = 4 << 20;
  ::setsockopt(fd_, SOL_SOCKET, SO_RCVBUF, &rcvbuf, sizeof rcvbuf);  // best effort: capped by rmem_max
  // Bind to the group address for multicast so that other groups on the same
  // port (224.5.23.1 vs 224.5.23.2) are not delivered to this socket.
  sockaddr_in sa = ep.sockaddr();
  if (::bind(fd_, reinterpret_cast<sockaddr*>(&sa), sizeof sa) != 0) {
    std::string e = err_text();
    ::close(fd_);
    fd_ = -1;
    throw Error("cannot bind UDP " + std::string(inet_ntoa(ep.addr)) + ":" + std::to_string(ep.port) + ": " + e,
                ep.text);
  }
  if (ep.multicast) {
    ip_mreq mreq{};
    mreq.imr_multiaddr = ep.addr;
    mreq.imr_interface = ep.iface_addr;
    if (::setsockopt(fd_, IPPROTO_IP, IP_ADD_MEMBERSHIP, &mreq, sizeof mreq) != 0) {
      std::string e = err_text();
      ::close(fd_);
      fd_ = -1;
      throw Error("cannot join multicast group " + ep.host + " on interface " + ep.iface + ": " + e, ep.text);
    }
  }
}

UdpReceiver::~UdpReceiver() {
  if (fd_ >= 0) ::close(fd_);
}

std::uint16_t UdpReceiver::bound_port() const {
  sockaddr_in sa{};
  socklen_t len = sizeof sa;
  ::getsockname(fd_, reinterpret_cast<sockaddr*>(&sa), &len);
  return ntohs(sa.sin_port);
}

bool UdpReceiver::receive(std::string& data, int timeout_ms, sockaddr_in* from) {
  for (;;) {
    sockaddr_in src{};
    socklen_t slen = sizeof src;
    // MSG_TRUNC: the return value is the real size, so an oversize datagram is seen.
    ssize_t n = ::recvfrom(fd_, buf_.data(), buf_.size(), MSG_TRUNC, reinterpret_cast<sockaddr*>(&src), &slen);
    if (n >= 0) {
      if (static_cast<std::size_t>(n) > kMaxDatagram) {
        ++truncated_;
        continue;  // cannot happen over IPv4; never hand out a cut datagram
      }
      data.assign(buf_.data(), static_cast<std::size_t>(n));
      if (from) *from = src;
      return true;
    }
    if (errno == EINTR) return false;
    if (errno != EAGAIN && errno != EWOULDBLOCK) throw Error("UDP receive failed: " + err_text(), ep_.text);
    if (timeout_ms == 0) return false;
    pollfd p{fd_, POLLIN, 0};
    int r = ::poll(&p, 1, timeout_ms);
    if (r < 0 && errno == EINTR) return false;
    if (r < 0) throw Error("poll failed: " + err_text(), ep_.text);
    if (r == 0) return false;
    timeout_ms = 0;  // readable now: one more try, no second wait
  }
}

UdpSender::UdpSender(const Endpoint& ep) : ep_(ep) {
  if (!ep.is_network()) throw UsageError("not a UDP endpoint", ep.text);
  fd_ = make_socket(ep);
  if (ep.multicast) {
    set_opt(fd_, IPPROTO_IP, IP_MULTICAST_IF, &ep.iface_addr, sizeof ep.iface_addr, ep, "IP_MULTICAST_IF");
    unsigned char ttl = static_cast<unsigned char>(ep.effective_ttl());
    set_opt(fd_, IPPROTO_IP, IP_MULTICAST_TTL, &ttl, sizeof ttl, ep, "IP_MULTICAST_TTL");
    unsigned char loop = 1;
    set_opt(fd_, IPPROTO_IP, IP_MULTICAST_LOOP, &loop, sizeof loop, ep, "IP_MULTICAST_LOOP");
  }
  // Bind to an ephemeral port now so local_port() is known before the first send.
  sockaddr_in any{};
  any.sin_family = AF_INET;
  any.sin_addr.s_addr = htonl(INADDR_ANY);
  ::bind(fd_, reinterpret_cast<sockaddr*>(&any), sizeof any);
}

UdpSender::~UdpSender() {
  if (fd_ >= 0) ::close(fd_);
}

std::uint16_t UdpSender::local_port() const {
  sockaddr_in sa{};
  socklen_t len = sizeof sa;
  ::getsockname(fd_, reinterpret_cast<sockaddr*>(&sa), &len);
  return ntohs(sa.sin_port);
}

bool UdpSender::send(std::string_view data) { return send_to(data, ep_.sockaddr()); }

bool UdpSender::send_to(std::string_view data, const sockaddr_in& to) {
  if (data.size() > kMaxDatagram)
    throw Error("datagram of " + std::to_string(data.size()) + " bytes exceeds the UDP limit of " +
                    std::to_string(kMaxDatagram),
                ep_.text);
  for (int attempt = 0;; ++attempt) {
    ssize_t n = ::sendto(fd_, data.data(), data.size(), 0, reinterpret_cast<const sockaddr*>(&to), sizeof to);
    if (n >= 0) return true;
    if (errno == EINTR) continue;
    if ((errno == EAGAIN || errno == EWOULDBLOCK || errno == ENOBUFS) && attempt < 1) {
      pollfd p{fd_, POLLOUT, 0};
      ::poll(&p, 1, 20);
      continue;
    }
    if (errno == EAGAIN || errno == EWOULDBLOCK || errno == ENOBUFS) return false;
    // ECONNREFUSED from an earlier ICMP on a unicast port nobody listens on: not fatal.
    if (errno == ECONNREFUSED) return false;
    throw Error("UDP send failed: " + err_text(), ep_.text);
  }
}

}  // namespace sslkit
