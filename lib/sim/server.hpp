#pragma once
// A live simulator on loopback that speaks grSim's UDP protocols, so a pipeline
// runs unchanged against it or against grSim (PROTOCOLS.md §5, §6):
//   vision out      SSL_WrapperPacket to 224.5.23.2:10020 (multicast on 127.0.0.1, TTL 0) or unicast
//   referee out     Referee to 224.5.23.1:10003 (STOP, then FORCE_START: free play; or with
//                   free_kick set, one free kick: STOP -> DIRECT_FREE -> in play -> end, the
//                   opponents driven by make_defender(), the kickers only by the network)
//   grSim in        grSim_Packet (commands, replacement) on 127.0.0.1:20011;
//                   Robots_Status back to the sender's address, port 30011 (blue) / 30012 (yellow)
//   simulation in   SimulatorCommand on :10300 (teleport, speed) -> SimulatorResponse;
//                   RobotControl on :10301 (blue) / :10302 (yellow) -> RobotControlResponse (feedback)
// The world steps at 1 ms; --speed scales simulated time against the wall clock.
#include <atomic>
#include <cstdint>
#include <string>

#include "sim/camera.hpp"
#include "sim/referee.hpp"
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
  // One free kick instead of free play: "" (free play), "blue" or "yellow" (the kicking team).
  std::string free_kick;
  Vec2 free_kick_ball = Vec2(1.0, 1.0);  // [m] ball spot of the free kick
  double free_kick_timeout = 10.0;       // [s] after the free-kick command (RefereeConfig::episode_timeout)
};

// The end of a free kick (free_kick mode); outcome kNone while running.
struct FreeKickResult {
  Outcome outcome = Outcome::kNone;
  double duration = 0;      // [s] simulated, from the first STOP
  double time_to_kick = 0;  // [s] free-kick command to ball in play (0: never in play)
  int kicker_id = -1;       // robot id of the first kicker to touch the ball (-1: none)
  double kickers_moved = 0; // [m] largest distance any kicking-team robot moved from its start
  std::uint32_t score_blue = 0, score_yellow = 0;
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
  // free_kick mode: the result once run() returned (outcome kTimeout if the duration cap hit first).
  FreeKickResult free_kick_result() const;

 private:
  struct Impl;
  Impl* impl_;
  std::atomic<bool> stop_{false};
};

}  // namespace sslkit::sim
