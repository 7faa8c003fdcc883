#pragma once
// Where ssl-radio's cycles go, and where robot feedback comes from.
//
//   serial:DEVICE[?baud=N]   radio packets (codec.hpp), 0x00+COBS+0x00 framed, to a base station;
//                            feedback packets back
//   grsim://HOST:PORT        grSim_Packet to HOST:PORT (grSim default 20011); Robots_Status back on
//                            UDP 30011 (blue) / 30012 (yellow), or ?status=PORT
//   simctl://HOST:PORT       SSL simulation protocol RobotControl to HOST:PORT (10301 blue,
//                            10302 yellow); RobotControlResponse back on the same socket
//   - or FILE                readable text records, one line per robot per cycle (dry runs, tests)
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "radio/codec.hpp"
#include "radio/sender.hpp"

namespace sslkit {
class ByteSink;
class SerialPort;
class RobotFeedback;
}  // namespace sslkit
class grSim_Packet;
class RobotControl;

namespace sslkit::radio {

class Transport {
 public:
  virtual ~Transport() = default;
  // Sends one cycle. Never blocks for long: a transport that cannot take the data now drops
  // the cycle and counts it in tx_dropped() (the next cycle repeats everything anyway).
  virtual void send(const Cycle& c) = 0;
  // A descriptor to poll() for feedback, or -1.
  virtual int poll_fd() const { return -1; }
  // Reads the feedback waiting now, without blocking, appending to out.
  virtual void receive(std::vector<sslkit::RobotFeedback>& /*out*/) {}
  // True when feedback carries the command sequence number (latency and drops per cycle).
  virtual bool feedback_has_seq() const { return false; }
  // Finishes the output (flush; commit a file).
  virtual void finish() {}
  virtual std::string describe() const = 0;
  std::uint64_t tx_dropped() const { return tx_dropped_; }
  std::uint64_t rx_errors() const { return rx_errors_; }

 protected:
  std::uint64_t tx_dropped_ = 0;
  std::uint64_t rx_errors_ = 0;  // malformed feedback (CRC, framing, protobuf)
};

// Options that come from the command line rather than the URI.
struct TransportOptions {
  bool yellow = false;
  float chip_angle_deg = 45.0f;      // chip kicks: elevation of the ball velocity [deg]
  float dribbler_full_rpm = 1000.0f; // simctl: dribbler 1.0 = this many rpm
  int status_port = 0;               // grsim: Robots_Status port; 0 = 30011 blue / 30012 yellow
};

// Opens the transport named by uri (see the top of this file). Throws UsageError for a
// malformed URI, Error when the device or socket cannot be opened.
std::unique_ptr<Transport> open_transport(const std::string& uri, const TransportOptions& opts);

// ---- text records --------------------------------------------------------------------------

// One line per robot per cycle, the values as the robot receives them (after the radio's
// fixed-point rounding and saturation), e.g.
//   cycle=3 t=0.033333 team=blue id=4 vf=1.000 vl=-0.250 va=0.500 kick=chip:3.50@barrier
//     dribbler=0.52 charge=1 flags=feedback
// (one line). t is seconds since the first cycle; flags: feedback, timeout, stop.
std::string format_record(const Cycle& c, const OutCommand& o, std::int64_t t0_ns);

class TextTransport : public Transport {
 public:
  explicit TextTransport(std::unique_ptr<sslkit::ByteSink> sink);
  ~TextTransport() override;
  void send(const Cycle& c) override;
  void finish() override;
  std::string describe() const override;

 private:
  std::unique_ptr<sslkit::ByteSink> sink_;
  bool have_t0_ = false;
  std::int64_t t0_ = 0;
};

// ---- serial base station -----------------------------------------------------------------

// Converts a decoded radio feedback packet to the stream message (SI units).
void feedback_to_proto(const Feedback& fb, sslkit::RobotFeedback& out);

class SerialTransport : public Transport {
 public:
  // An open port (lib/io: raw mode, non-blocking).
  explicit SerialTransport(std::unique_ptr<sslkit::SerialPort> port);
  // Takes ownership of fd (a tty or pty) and configures it as a serial port.
  SerialTransport(int fd, std::string name);
  ~SerialTransport() override;
  void send(const Cycle& c) override;
  int poll_fd() const override { return fd_; }
  void receive(std::vector<sslkit::RobotFeedback>& out) override;
  bool feedback_has_seq() const override { return true; }
  std::string describe() const override { return name_; }
  // The bytes of one cycle as written to the link (exposed for benchmarks and tests).
  static std::size_t frame_cycle(const Cycle& c, std::uint8_t* out, std::size_t cap);

 private:
  std::unique_ptr<sslkit::SerialPort> port_;
  int fd_;
  std::string name_;
  CobsReceiver rx_;
};

// ---- simulators --------------------------------------------------------------------------

// grSim_Packet for one cycle: velocities in the robot frame, kick split by the chip angle into
// kickspeedx (horizontal) and kickspeedz (vertical); flat kicks have kickspeedz = 0. Trigger
// "on barrier" and "now" both map to a kick speed (grSim kicks when the ball touches the
// kicker); dribbler on when > 0.
void make_grsim_packet(const Cycle& c, const TransportOptions& opts, double timestamp_s,
                       ::grSim_Packet& out);
// RobotControl for one cycle: local_velocity, kick_speed with kick_angle (0 flat, chip angle for
// chips), dribbler_speed in rpm.
void make_robot_control(const Cycle& c, const TransportOptions& opts, ::RobotControl& out);
// The SimulatorError entries of a RobotControlResponse datagram as "CODE: message" (the
// feedback itself is decoded by lib/io's decode_datagram). False if it does not parse.
bool simulator_errors(const void* data, std::size_t n, std::vector<std::string>& errors);

}  // namespace sslkit::radio
