#include "io/endpoint.hpp"

#include <arpa/inet.h>
#include <netdb.h>
#include <sys/socket.h>

#include <charconv>
#include <cstring>

#include "core/error.hpp"

namespace sslkit {
namespace {

[[noreturn]] void bad(std::string_view text, std::string_view option, const std::string& why) {
  std::string where = option.empty() ? std::string(text) : std::string(option) + " " + std::string(text);
  throw UsageError("bad endpoint: " + why, where);
}

bool parse_int(std::string_view s, long long lo, long long hi, long long& out) {
  if (s.empty()) return false;
  auto [p, ec] = std::from_chars(s.data(), s.data() + s.size(), out);
  return ec == std::errc() && p == s.data() + s.size() && out >= lo && out <= hi;
}

bool resolve_ipv4(const std::string& host, in_addr& out) {
  if (::inet_pton(AF_INET, host.c_str(), &out) == 1) return true;
  addrinfo hints{};
  hints.ai_family = AF_INET;
  hints.ai_socktype = SOCK_DGRAM;
  addrinfo* res = nullptr;
  if (::getaddrinfo(host.c_str(), nullptr, &hints, &res) != 0 || !res) return false;
  out = reinterpret_cast<sockaddr_in*>(res->ai_addr)->sin_addr;
  ::freeaddrinfo(res);
  return true;
}

// "HOST:PORT" (PORT optional when default_port != 0).
void parse_host_port(std::string_view hp, std::string_view text, std::string_view option, int default_port,
                     Endpoint& ep) {
  auto colon = hp.rfind(':');
  std::string_view host = colon == std::string_view::npos ? hp : hp.substr(0, colon);
  if (host.empty()) bad(text, option, "missing host (expected HOST:PORT, e.g. 224.5.23.2:10006)");
  if (colon == std::string_view::npos) {
    if (default_port == 0) bad(text, option, "missing port (expected HOST:PORT, e.g. 224.5.23.2:10006)");
    ep.port = static_cast<std::uint16_t>(default_port);
  } else {
    long long port = 0;
    // Port 0 lets the kernel choose (tests, ephemeral receivers).
    if (!parse_int(hp.substr(colon + 1), 0, 65535, port))
      bad(text, option, "port '" + std::string(hp.substr(colon + 1)) + "' is not a number in 0..65535");
    ep.port = static_cast<std::uint16_t>(port);
  }
  ep.host = std::string(host);
  if (!resolve_ipv4(ep.host, ep.addr)) bad(text, option, "cannot resolve host '" + ep.host + "' to an IPv4 address");
  ep.multicast = (ntohl(ep.addr.s_addr) >> 28) == 0xe;  // 224.0.0.0/4
}

}  // namespace

bool is_standard_baud(int baud) {
  // The rates termios can set (Linux B* constants).
  static constexpr int kRates[] = {1200,   2400,   4800,    9600,    19200,   38400,   57600,   115200,
                                   230400, 460800, 500000,  576000,  921600,  1000000, 1152000, 1500000,
                                   2000000, 2500000, 3000000, 3500000, 4000000};
  for (int r : kRates)
    if (r == baud) return true;
  return false;
}

sockaddr_in Endpoint::sockaddr() const {
  sockaddr_in sa{};
  sa.sin_family = AF_INET;
  sa.sin_port = htons(port);
  sa.sin_addr = addr;
  return sa;
}

int Endpoint::effective_ttl() const {
  if (ttl >= 0) return ttl;
  return (ntohl(iface_addr.s_addr) >> 24) == 127 ? 0 : 1;
}

const char* endpoint_kind_name(EndpointKind k) {
  switch (k) {
    case EndpointKind::kStdio: return "stdio";
    case EndpointKind::kFile: return "file";
    case EndpointKind::kUdp: return "udp";
    case EndpointKind::kSerial: return "serial";
    case EndpointKind::kGrsim: return "grsim";
    case EndpointKind::kSimctl: return "simctl";
  }
  return "?";
}

Endpoint parse_endpoint(std::string_view text, std::string_view option) {
  Endpoint ep;
  ep.text = std::string(text);
  ::inet_pton(AF_INET, ep.iface.c_str(), &ep.iface_addr);
  if (text.empty()) bad(text, option, "empty (expected -, a file, udp://HOST:PORT, serial:DEVICE, grsim://HOST:PORT)");
  if (text == "-") return ep;

  std::string_view rest;
  std::string_view scheme;
  if (auto p = text.find("://"); p != std::string_view::npos) {
    scheme = text.substr(0, p);
    rest = text.substr(p + 3);
  } else if (text.substr(0, 7) == "serial:") {
    scheme = "serial";
    rest = text.substr(7);
  } else {
    ep.kind = EndpointKind::kFile;
    ep.path = std::string(text);
    return ep;
  }

  std::string_view query;
  if (auto q = rest.find('?'); q != std::string_view::npos) {
    query = rest.substr(q + 1);
    rest = rest.substr(0, q);
  }
  // Parameters, each allowed only where it means something.
  auto each_param = [&](auto&& fn) {
    while (!query.empty()) {
      auto amp = query.find('&');
      std::string_view kv = query.substr(0, amp);
      query = amp == std::string_view::npos ? std::string_view{} : query.substr(amp + 1);
      auto eq = kv.find('=');
      if (eq == std::string_view::npos) bad(text, option, "parameter '" + std::string(kv) + "' has no value");
      fn(kv.substr(0, eq), kv.substr(eq + 1));
    }
  };

  if (scheme == "udp") {
    ep.kind = EndpointKind::kUdp;
    parse_host_port(rest, text, option, 0, ep);
    each_param([&](std::string_view k, std::string_view v) {
      if (k == "iface") {
        ep.iface = std::string(v);
        if (::inet_pton(AF_INET, ep.iface.c_str(), &ep.iface_addr) != 1)
          bad(text, option, "iface '" + ep.iface + "' is not an IPv4 address (give the interface's address)");
        ep.iface_given = true;
      } else if (k == "ttl") {
        long long ttl = 0;
        if (!parse_int(v, 0, 255, ttl)) bad(text, option, "ttl must be 0..255");
        ep.ttl = static_cast<int>(ttl);
      } else {
        bad(text, option, "unknown parameter '" + std::string(k) + "' (udp takes iface=ADDR and ttl=N)");
      }
    });
    return ep;
  }
  if (scheme == "serial") {
    ep.kind = EndpointKind::kSerial;
    if (rest.empty()) bad(text, option, "missing device (expected serial:/dev/ttyACM0[?baud=N])");
    ep.path = std::string(rest);
    each_param([&](std::string_view k, std::string_view v) {
      long long baud = 0;
      if (k != "baud") bad(text, option, "unknown parameter '" + std::string(k) + "' (serial takes baud=N)");
      if (!parse_int(v, 1, 10000000, baud)) bad(text, option, "baud '" + std::string(v) + "' is not a positive number");
      ep.baud = static_cast<int>(baud);
      if (!is_standard_baud(ep.baud))
        bad(text, option, "baud " + std::string(v) + " is not a standard rate (e.g. 9600, 115200, 230400, 921600, 1000000)");
    });
    return ep;
  }
  if (scheme == "grsim" || scheme == "simctl") {
    ep.kind = scheme == "grsim" ? EndpointKind::kGrsim : EndpointKind::kSimctl;
    parse_host_port(rest, text, option, scheme == "grsim" ? 20011 : 10300, ep);
    if (!query.empty()) bad(text, option, std::string(scheme) + ":// takes no parameters");
    return ep;
  }
  bad(text, option,
      "unknown scheme '" + std::string(scheme) + "://' (expected udp://, serial:, grsim://, simctl://, a file or -)");
}

}  // namespace sslkit
