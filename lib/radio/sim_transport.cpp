// UDP transports to grSim and to simulation-protocol simulators, and open_transport().
#include <cerrno>
#include <cstring>
#include <sys/socket.h>

#include "core/diag.hpp"
#include "core/error.hpp"
#include "core/time.hpp"
#include "grSim_Packet.pb.h"
#include "io/bytes.hpp"
#include "io/endpoint.hpp"
#include "io/serial.hpp"
#include "io/source.hpp"
#include "io/udp.hpp"
#include "radio/transport.hpp"
#include "ssl_simulation_robot_control.pb.h"
#include "sslkit.pb.h"

namespace sslkit::radio {
namespace {

// Simulator errors repeat every cycle; print each distinct one a few times only.
class ErrorLog {
 public:
  void add(const std::string& where, const std::string& e) {
    if (seen_.size() > 64) return;
    for (auto& [text, n] : seen_)
      if (text == e) {
        if (++n == 3) sslkit::warn("simulator error: " + e + " (further repeats not shown)", where);
        return;
      }
    seen_.emplace_back(e, 1);
    sslkit::warn("simulator error: " + e, where);
  }

 private:
  std::vector<std::pair<std::string, int>> seen_;
};

int team(const TransportOptions& o) { return o.yellow ? ::YELLOW : ::BLUE; }

class GrsimTransport : public Transport {
 public:
  GrsimTransport(const Endpoint& ep, const TransportOptions& opts)
      : opts_(opts), tx_(ep), rx_(status_endpoint(ep, opts)) {}

  void send(const Cycle& c) override {
    make_grsim_packet(c, opts_, ns_to_s(now_ns()), packet_);
    packet_.SerializeToString(&bytes_);
    if (!tx_.send(bytes_)) ++tx_dropped_;
  }
  int poll_fd() const override { return rx_.fd(); }
  void receive(std::vector<sslkit::RobotFeedback>& out) override {
    while (rx_.receive(dgram_, 0)) {
      if (!decode_datagram(DatagramKind::kGrsimStatus, dgram_, env_, nullptr, team(opts_))) {
        ++rx_errors_;
        continue;
      }
      for (auto& f : *env_.mutable_feedback()->mutable_feedback()) out.push_back(std::move(f));
    }
  }
  std::string describe() const override { return tx_.endpoint().text; }

 private:
  // grSim sends Robots_Status to the command sender's address, port 30011 (blue) / 30012
  // (yellow). Listen on loopback when commanding a local grSim, on all interfaces otherwise.
  static Endpoint status_endpoint(const Endpoint& ep, const TransportOptions& opts) {
    const int port = opts.status_port > 0 ? opts.status_port : (opts.yellow ? 30012 : 30011);
    const bool local = (ntohl(ep.addr.s_addr) >> 24) == 127;
    return parse_endpoint("udp://" + std::string(local ? "127.0.0.1" : "0.0.0.0") + ":" +
                              std::to_string(port),
                          "grSim status");
  }

  TransportOptions opts_;
  UdpSender tx_;
  UdpReceiver rx_;
  ::grSim_Packet packet_;
  std::string bytes_, dgram_;
  sslkit::Envelope env_;
};

class SimctlTransport : public Transport {
 public:
  SimctlTransport(const Endpoint& ep, const TransportOptions& opts) : opts_(opts), tx_(ep) {
    dgram_.resize(kMaxDatagram);
  }

  void send(const Cycle& c) override {
    make_robot_control(c, opts_, control_);
    control_.SerializeToString(&bytes_);
    if (!tx_.send(bytes_)) ++tx_dropped_;
  }
  // The simulator answers each RobotControl with a RobotControlResponse to our socket.
  int poll_fd() const override { return tx_.fd(); }
  void receive(std::vector<sslkit::RobotFeedback>& out) override {
    for (;;) {
      const ssize_t n = ::recv(tx_.fd(), dgram_.data(), dgram_.size(), MSG_DONTWAIT);
      if (n < 0 && errno == EINTR) continue;
      if (n < 0) return;  // EAGAIN, or ECONNREFUSED from an ICMP: no simulator (yet)
      const std::string_view bytes(dgram_.data(), static_cast<std::size_t>(n));
      if (!decode_datagram(DatagramKind::kSimFeedback, bytes, env_, nullptr, team(opts_))) {
        ++rx_errors_;
        continue;
      }
      for (auto& f : *env_.mutable_feedback()->mutable_feedback()) out.push_back(std::move(f));
      errors_.clear();
      simulator_errors(bytes.data(), bytes.size(), errors_);
      for (const auto& e : errors_) log_.add(describe(), e);
    }
  }
  std::string describe() const override { return tx_.endpoint().text; }

 private:
  TransportOptions opts_;
  UdpSender tx_;
  ::RobotControl control_;
  std::string bytes_, dgram_;
  std::vector<std::string> errors_;
  ErrorLog log_;
  sslkit::Envelope env_;
};

}  // namespace

std::unique_ptr<Transport> open_transport(const std::string& uri, const TransportOptions& opts) {
  Endpoint ep = parse_endpoint(uri, "--out");
  switch (ep.kind) {
    case EndpointKind::kStdio:
    case EndpointKind::kFile:
      return std::make_unique<TextTransport>(open_output_file(ep.kind == EndpointKind::kStdio ? "-" : ep.path));
    case EndpointKind::kSerial: {
      auto port = std::make_unique<SerialPort>(ep);
      return std::make_unique<SerialTransport>(std::move(port));
    }
    case EndpointKind::kGrsim:
      return std::make_unique<GrsimTransport>(ep, opts);
    case EndpointKind::kSimctl:
      if (ep.port == 10300) {
        // 10300 is the simulator's control port; robot commands go to the team's port.
        ep.port = opts.yellow ? 10302 : 10301;
        ep.text = "simctl://" + ep.host + ":" + std::to_string(ep.port);
      } else if ((ep.port == 10301 && opts.yellow) || (ep.port == 10302 && !opts.yellow)) {
        sslkit::warn(std::string("port ") + std::to_string(ep.port) + " is the " +
                         (ep.port == 10301 ? "blue" : "yellow") + " team's, but --team is " +
                         (opts.yellow ? "yellow" : "blue"),
                     uri);
      }
      return std::make_unique<SimctlTransport>(ep, opts);
    case EndpointKind::kUdp:
      throw UsageError("ssl-radio sends to serial:, grsim://, simctl://, - or a file, not udp://", uri);
  }
  throw UsageError("unsupported output", uri);
}

}  // namespace sslkit::radio
