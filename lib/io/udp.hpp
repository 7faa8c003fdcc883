#pragma once
// UDP for the SSL multicast streams and simulator ports, loopback by default.
//
//   sslkit::UdpReceiver rx(sslkit::parse_endpoint("udp://224.5.23.2:10006"));
//   std::string dgram;
//   if (rx.receive(dgram, /*timeout_ms=*/100)) ...
//
//   sslkit::UdpSender tx(sslkit::parse_endpoint("grsim://127.0.0.1:20011"));
//   tx.send(bytes);
//
// Multicast is joined and sent on the endpoint's iface (default 127.0.0.1) with
// TTL 0 on loopback, so nothing reaches a real network unless the URI says so.
#include <netinet/in.h>

#include <cstdint>
#include <string>
#include <string_view>

#include "io/endpoint.hpp"

namespace sslkit {

inline constexpr std::size_t kMaxDatagram = 65507;  // largest IPv4 UDP payload

class UdpReceiver {
 public:
  // Binds (SO_REUSEADDR + SO_REUSEPORT, so several tools can listen to one group)
  // and joins the multicast group on ep.iface. Throws Error naming the endpoint.
  explicit UdpReceiver(const Endpoint& ep);
  ~UdpReceiver();
  UdpReceiver(const UdpReceiver&) = delete;
  UdpReceiver& operator=(const UdpReceiver&) = delete;

  // Waits up to timeout_ms (-1 forever, 0 poll) for one datagram. false on timeout
  // or when interrupted by a signal (check stop_requested()).
  bool receive(std::string& data, int timeout_ms, sockaddr_in* from = nullptr);
  int fd() const { return fd_; }
  std::uint16_t bound_port() const;  // the actual port (useful with port 0)
  const Endpoint& endpoint() const { return ep_; }
  // Datagrams larger than kMaxDatagram-size buffers cannot be; counted for safety.
  std::uint64_t truncated() const { return truncated_; }

 private:
  Endpoint ep_;
  int fd_ = -1;
  std::string buf_;
  std::uint64_t truncated_ = 0;
};

class UdpSender {
 public:
  // Unicast, or multicast with IP_MULTICAST_IF = ep.iface, IP_MULTICAST_TTL =
  // ep.effective_ttl() and IP_MULTICAST_LOOP on (local listeners see it).
  explicit UdpSender(const Endpoint& ep);
  ~UdpSender();
  UdpSender(const UdpSender&) = delete;
  UdpSender& operator=(const UdpSender&) = delete;

  // Sends one datagram to the endpoint. Error when larger than kMaxDatagram or
  // when the kernel refuses; a full socket buffer waits briefly, then drops with
  // a returned false (real-time data: late is as bad as lost).
  bool send(std::string_view data);
  bool send_to(std::string_view data, const sockaddr_in& to);
  int fd() const { return fd_; }
  std::uint16_t local_port() const;  // for replies (grSim answers the sender's address)
  const Endpoint& endpoint() const { return ep_; }

 private:
  Endpoint ep_;
  int fd_ = -1;
};

}  // namespace sslkit
