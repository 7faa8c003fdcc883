#pragma once
// One endpoint syntax for every tool (DESIGN.md "Endpoints"):
//   -                          stdin / stdout
//   PATH                       a file (.log, .log.gz, .jsonl, .pb, ...)
//   udp://HOST:PORT[?iface=ADDR&ttl=N]
//                              unicast, or multicast when HOST is in 224.0.0.0/4; multicast
//                              is joined/sent on iface (default 127.0.0.1, loopback) so a
//                              default never reaches a real network
//   serial:DEVICE[?baud=N]     a serial port in raw mode (default 115200 baud)
//   grsim://HOST[:PORT]        grSim's command port (default 20011)
//   simctl://HOST[:PORT]       the SSL simulation protocol's control port (default 10300)
//
//   sslkit::Endpoint ep = sslkit::parse_endpoint(opt.in, "--in");   // UsageError if malformed
#include <netinet/in.h>

#include <cstdint>
#include <string>
#include <string_view>

namespace sslkit {

enum class EndpointKind { kStdio, kFile, kUdp, kSerial, kGrsim, kSimctl };

struct Endpoint {
  EndpointKind kind = EndpointKind::kStdio;
  std::string text;       // as given, for messages
  std::string path;       // file path or serial device
  std::string host;       // udp/grsim/simctl host as given
  std::uint16_t port = 0;
  in_addr addr{};         // resolved IPv4 address of host
  bool multicast = false; // addr in 224.0.0.0/4
  std::string iface = "127.0.0.1";  // multicast interface address
  in_addr iface_addr{};
  bool iface_given = false;
  int ttl = -1;           // multicast TTL; -1 = default (0 on loopback, 1 otherwise)
  int baud = 115200;      // serial

  bool is_network() const {
    return kind == EndpointKind::kUdp || kind == EndpointKind::kGrsim || kind == EndpointKind::kSimctl;
  }
  sockaddr_in sockaddr() const;  // addr:port
  // The multicast TTL to use: 0 when the interface is loopback (nothing leaves the
  // host), 1 otherwise (one hop: the field network), unless ?ttl= says.
  int effective_ttl() const;
};

// Parses an endpoint. `option` names the command-line option for the error's WHERE.
// Throws UsageError with a message saying what is wrong and what is expected.
Endpoint parse_endpoint(std::string_view text, std::string_view option = {});

const char* endpoint_kind_name(EndpointKind k);
// Baud rates a serial endpoint accepts (those termios can set).
bool is_standard_baud(int baud);

}  // namespace sslkit
