#pragma once
// A game-controller model for one free kick (one "episode"):
//   STOP -> [BALL_PLACEMENT_X -> STOP] -> DIRECT_FREE_X (INDIRECT_FREE_X under 2017
//   rules if asked) -> ball in play after it moved ball_in_play_distance (0.05 m) or
//   after the rule set's free-kick time -> end: goal, ball out, possession lost,
//   double touch, timeout (or a failed placement).
// It watches a World's events after each step and produces real Referee messages
// (command_counter, command/packet timestamps, team info, game events) like the GC.
#include <cstdint>
#include <string>
#include <vector>

#include "geom/rules.hpp"
#include "sim/world.hpp"

class Referee;
class GameEvent;

namespace sslkit::sim {

enum class Outcome : std::uint8_t {
  kNone,             // still running
  kGoal,             // the kicking team scored
  kOwnGoal,          // the defending team scored (the ball went into the kickers' goal)
  kInvalidGoal,      // into the goal, but not valid (chip over 0.15 m, indirect free kick)
  kBallOut,          // left the field
  kPossessionLost,   // the defending team controls the ball
  kDoubleTouch,      // the kicker touched it twice
  kTimeout,          // nothing decisive within the episode time
  kPlacementFailed,  // the ball was not placed in time
};
const char* outcome_name(Outcome o);  // "goal", "own_goal", "invalid_goal", "out", ...

enum class RefPhase : std::uint8_t { kIdle, kStop, kPlacement, kStopAfterPlacement, kFreeKick, kRunning, kEnded };

struct RefereeConfig {
  RuleSet rules = RuleSet::division_a();
  TeamColor kicking_team = TeamColor::kBlue;
  bool indirect = false;             // INDIRECT_FREE_* (only meaningful for 2017 rules)
  bool placement = false;            // place the ball at placement_target first
  Vec2 placement_target = Vec2::Zero();  // [m]
  double stop_duration = 2.0;        // [s] STOP before the free kick / placement
  double stop_after_placement = 2.0; // [s] rules: play resumes >= 2 s after placement
  double episode_timeout = 10.0;     // [s] after the free-kick command
  double deflection_grace = 0.5;     // [s] a defender deflection ends the episode after this
  double message_period = 0.1;       // [s] periodic referee messages (plus one per new command)
  std::string blue_name = "blue", yellow_name = "yellow";
  std::uint32_t blue_goalkeeper = 0, yellow_goalkeeper = 0;
  bool blue_on_positive_half = false;
  double stage_time = 300.0;         // [s] stage length (NORMAL_FIRST_HALF)
  double stage_elapsed = 60.0;       // [s] already elapsed when the episode starts
  std::string source_identifier = "sslkit-sim";
  // Unix time [ns] of world time 0: every timestamp in the messages is epoch + world time.
  std::int64_t epoch_ns = 0;
  // Not a free kick: STOP, then FORCE_START and normal play that never ends by itself
  // (scenario logs with free play). Game events (goals, ball out) are still reported.
  bool force_start = false;
};

class RefereeModel {
 public:
  explicit RefereeModel(RefereeConfig cfg);

  const RefereeConfig& config() const { return cfg_; }
  // Issues STOP at the world's current time.
  void start(const World& w);
  // Call after every World::step(): consumes its events and advances the phase.
  void update(const World& w);

  RefPhase phase() const { return phase_; }
  bool ball_in_play() const { return phase_ == RefPhase::kRunning; }
  bool ended() const { return phase_ == RefPhase::kEnded; }
  Outcome outcome() const { return outcome_; }
  double end_time() const { return end_t_; }
  double command_time() const { return cmd_t_; }       // of the current command [s]
  double free_kick_time() const { return fk_t_; }      // when the free-kick command came [s]
  double in_play_time() const { return in_play_t_; }   // [s], 0 before
  Vec2 kick_position() const { return fk_ball_; }
  int command() const { return command_; }              // Referee::Command value
  std::uint32_t command_counter() const { return counter_; }
  std::uint32_t score(TeamColor t) const { return score_[static_cast<int>(t)]; }
  // The goal (+1 right, -1 left) that team t defends.
  int own_goal_side(TeamColor t) const;
  // Robot index of the first attacker that touched the ball after the command (-1: none).
  int kicker() const { return kicker_; }

  // A referee message is due at time t (periodic, or a new command). Fills *msg.
  bool poll(double t, Referee* msg);
  void fill(double t, Referee* msg) const;

 private:
  void issue(int command, double t, int next_command = -1);
  void end(Outcome o, double t);
  void add_event(GameEvent&& e);
  int free_kick_command() const;
  int placement_command() const;
  std::uint64_t unix_us(double t) const;  // world time -> Unix us

  RefereeConfig cfg_;
  RefPhase phase_ = RefPhase::kIdle;
  Outcome outcome_ = Outcome::kNone;
  int command_ = 0;  // HALT
  int next_command_ = -1;
  std::uint32_t counter_ = 0;
  double cmd_t_ = 0, fk_t_ = 0, in_play_t_ = 0, end_t_ = 0, placement_t_ = 0, phase_t_ = 0;
  double stage_start_ = 0;
  double last_msg_t_ = -1e300;
  bool cmd_changed_ = false;
  Vec2 fk_ball_ = Vec2::Zero();
  int kicker_ = -1;
  bool other_touched_ = false;      // a robot other than the kicker touched the ball since the kick
  double defender_touch_t_ = -1;    // last defender deflection [s], -1 none
  std::uint32_t score_[2] = {0, 0};
  std::uint32_t event_seq_ = 0;
  std::vector<std::string> events_;  // serialized GameEvents since the last running state
};

}  // namespace sslkit::sim
