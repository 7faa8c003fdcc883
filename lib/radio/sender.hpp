#pragma once
// The ssl-radio sender engine: keeps each robot's latest command and decides what to send when.
//
//   Sender s({.rate_hz = 60, .timeout_ns = 100'000'000, .yellow = false});
//   s.update(commands_msg, now);                 // an sslkit.RobotCommands from the stream
//   if (const Cycle* c = s.poll(now)) transport.send(*c);
//   ... wait until s.next_due_ns() or new input ...
//   transport.send(s.stop_cycle(now));           // on EOF / SIGINT / SIGTERM
//
// Pure logic: time is always passed in (monotonic ns), nothing here reads a clock or does I/O,
// so tests drive it with a fake clock and a fake transport.
//
// Timing rules:
//  * Every robot ever commanded is in every cycle (ids 0..15, the radio's address space).
//  * A cycle goes out every 1/rate_hz (default 60 Hz, at most 200 Hz), repeating the latest
//    commands: robots that miss a packet get the same command again a period later.
//  * Fresh commands go out at once instead of waiting up to a period (command in -> frame out
//    well under 1 ms), but never sooner than min_gap_ns after the previous cycle (default 5 ms,
//    the 200 Hz air budget of codec.hpp); the fixed-rate period restarts from that send.
//  * Repeats keep a fixed schedule (due += period), so a loop that wakes late does not drift;
//    after a stall of more than a period the schedule restarts from now.
//  * A robot whose latest command is older than timeout_ns (default 100 ms) gets zero velocity,
//    no kick, dribbler off and kFlagTimeout (charging stays as last commanded).
//  * stop_cycle(): zero everything, charge off, kFlagStop, for every robot seen.
#include <array>
#include <cstddef>
#include <cstdint>

#include "radio/codec.hpp"

namespace sslkit {
class RobotCommands;
class RobotCommand;
}  // namespace sslkit

namespace sslkit::radio {

constexpr std::size_t kMaxRobots = kMaxRobotId + 1;

enum class Kick : std::uint8_t { None, Flat, Chip };

// One robot's set-point in SI units, robot frame.
struct Setpoint {
  std::uint8_t id = 0;
  float vel_forward = 0;   // [m/s]
  float vel_left = 0;      // [m/s]
  float vel_angular = 0;   // [rad/s], counter-clockwise
  Kick kick = Kick::None;
  float kick_speed = 0;    // [m/s], 3-D ball speed
  bool kick_on_ball = true;  // true: fire when the IR barrier sees the ball; false: fire now
  bool charge = true;
  float dribbler = 0;      // fraction of full speed, 0..1
};

// Converts a stream command (proto defaults applied, NaN -> 0). Returns false if the id is > 15.
bool setpoint_from_proto(const sslkit::RobotCommand& in, Setpoint& out);

// One robot's entry in a cycle.
struct OutCommand {
  Setpoint sp;
  std::uint8_t flags = 0;  // kFlagFeedback | kFlagStop | kFlagTimeout
};

// Everything sent in one send cycle.
struct Cycle {
  std::uint32_t seq = 0;       // cycle counter; the radio carries the low 8 bits
  std::int64_t t_ns = 0;       // when the cycle was built [monotonic ns]
  bool yellow = false;
  bool stop = false;           // a stop cycle
  std::size_t count = 0;       // valid entries in robots[], ascending id
  std::array<OutCommand, kMaxRobots> robots{};
};

// Maps a setpoint to the radio's fixed-point command (saturating; see codec.hpp).
Command to_air(const OutCommand& c);
// Splits a cycle into radio packets (3 robots each). Returns the number of packets written to
// frames[] (each kCommandFrameSize bytes), at most kMaxPacketsPerCycle.
std::size_t encode_cycle(const Cycle& cycle, std::uint8_t (*frames)[kCommandFrameSize]);

struct SenderConfig {
  double rate_hz = 60;                    // repeat rate [Hz], 1..200
  std::int64_t timeout_ns = 100'000'000;  // command age after which velocity is zeroed [ns]
  std::int64_t min_gap_ns = 5'000'000;    // shortest spacing between cycles [ns]
  bool yellow = false;                    // the team we send for
  bool request_feedback = true;           // set kFlagFeedback on every robot
};

class Sender {
 public:
  explicit Sender(const SenderConfig& cfg);

  // Takes the commands of a stream message for our team (others are counted in
  // ignored_other_team()). Commands for ids > 15 are counted in ignored_bad_id().
  // Returns the number of commands taken.
  std::size_t update(const sslkit::RobotCommands& msg, std::int64_t now_ns);
  // Takes one set-point (id must be <= 15).
  bool update(const Setpoint& sp, std::int64_t now_ns);

  // When the next cycle is due [monotonic ns]; INT64_MAX while no robot is known.
  std::int64_t next_due_ns() const;
  // Builds the next cycle if one is due at now_ns, else returns nullptr.
  const Cycle* poll(std::int64_t now_ns);
  // Builds a stop cycle for every robot seen (also when none is due).
  const Cycle& stop_cycle(std::int64_t now_ns);

  std::size_t robots() const;           // robots seen so far
  bool pending() const { return fresh_; }  // commands taken that no cycle has carried yet
  std::uint64_t ignored_other_team() const { return ignored_team_; }
  std::uint64_t ignored_bad_id() const { return ignored_id_; }
  const SenderConfig& config() const { return cfg_; }
  std::int64_t period_ns() const { return period_ns_; }

 private:
  void build(std::int64_t now_ns, bool stop);

  SenderConfig cfg_;
  std::int64_t period_ns_;
  struct Slot {
    bool known = false;
    Setpoint sp;
    std::int64_t t_ns = 0;  // when the latest command arrived
  };
  std::array<Slot, kMaxRobots> slots_{};
  bool fresh_ = false;            // a command arrived since the last cycle
  bool sent_any_ = false;
  std::int64_t last_sent_ns_ = 0;
  std::int64_t due_ns_ = 0;       // next fixed-rate cycle
  std::uint32_t seq_ = 0;
  Cycle cycle_;
  std::uint64_t ignored_team_ = 0;
  std::uint64_t ignored_id_ = 0;
};

}  // namespace sslkit::radio
