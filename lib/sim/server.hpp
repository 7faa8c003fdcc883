#pragma once
// A live simulator on loopback that speaks grSim's UDP protocols, so a pipeline
// runs unchanged against it or against grSim (PROTOCOLS.md §5, §6):
//   vision out      SSL_WrapperPacket to 224.5.23.2:10020 (multicast on 127.0.0.1, TTL 0) or unicast
//   referee out     Referee to 224.5.23.1:10003 (STOP, then FORCE_START: free play)
//   grSim in        grSim_Packet (commands, replacement) on 127.0.0.1:20011;
//                   Robots_Status back to the sender's address, port 30011 (blue) / 30012 (yellow)
//   simulation in   SimulatorCommand on :10300 (teleport, speed) -> SimulatorResponse;
//                   RobotControl on :10301 (blue) / :10302 (yellow) -> RobotControlResponse (feedback)
// The world steps at 1 ms; --speed scales simulated time against the wall clock.
#include <atomic>
#include <cstdint>
#include <string>

#include "sim/camera.hpp"
#include "sim/world.hpp"

namespace sslkit::sim {

struct ServerOptions {
  std::string vision = "udp://224.5.23.2:10020";   // vision out
  std::string referee = "udp://224.5.23.1:10003";  // referee out ("" = none)
  std::string grsim = "udp://127.0.0.1:20011";     // grSim commands in (bind address)
  std::string control = "udp://127.0.0.1:10300";   // simulation protocol: control
  std::string blue = "udp://127.0.0.1:10301";      // simulation protocol: blue robots
  std::string yellow = "udp://127.0.0.1:10302";    // simulation protocol: yellow robots
  std::uint16_t status_port_blue = 30011, status_port_yellow = 30012;  // Robots_Status replies
  double speed = 1.0;     // simulated seconds per wall second; 0 = as fast as possible
  double duration = 0;    // [s] simulated time to run; 0 = until stop() / a signal
  std::string rules = "div-a";
  int robots_per_team = 0;  // 0 = the rule set's number
  std::uint64_t seed = 1;
  CameraConfig camera;
  double geometry_period = 3.0;  // [s]
};

struct ServerStats {
  std::uint64_t steps = 0, vision_sent = 0, referee_sent = 0;
  std::uint64_t grsim_packets = 0, control_packets = 0, robot_control_packets = 0, bad_packets = 0;
};

class Server {
 public:
  // Opens every socket (Error naming the endpoint if one cannot be bound).
  explicit Server(const ServerOptions& opt);
  ~Server();
  Server(const Server&) = delete;
  Server& operator=(const Server&) = delete;

  // Runs until the duration has elapsed, stop() is called or a signal asks to stop.
  void run();
  void stop() { stop_ = true; }
  ServerStats stats() const;
  const World& world() const;

 private:
  struct Impl;
  Impl* impl_;
  std::atomic<bool> stop_{false};
};

}  // namespace sslkit::sim
