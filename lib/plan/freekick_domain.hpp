#pragma once
// The SRC free-kick hierarchy as a MAXQ-OP domain (SRC paper Fig. 4, PLANNING.md §1.3-1.5):
//
//   FreeKick (root) -> Routine(k)                              which of the 60 routines
//   Routine(k) -> Lob(r, v), Pass(r, v), Dribble(dir), Shoot(target, v), Position(k)
//   Position(k) -> Formation(k) -> moveTo(pose of the slowest teammate)
//   Lob, Pass, Shoot -> kickTo(direction, speed, flat|chip) -> turn, kick
//   Dribble -> moveTo(pose) -> dash
//
// Transition model (the paper's): teammates follow the routine (bang-bang runs to their role
// targets after their delays); opponents move at random (uniform in a disc per timed step;
// they keep the 0.5 m distance before the kick), and "kick" by intercepting, which ends the
// play. A kick's terminal outcomes come from the interception race (race.hpp, lib/model):
// received by r / intercepted / out of play / loose, or goal / saved / wide for a shot.
// Rewards: -1 per primitive, outcome rewards per kick (pass through +, interception -, goal
// dominates); weights in Rewards. Rule violations (rules_check.hpp) make a subtask inactive,
// so its value is -inf and it is never chosen.
#include <array>
#include <optional>
#include <string>
#include <vector>

#include "plan/maxq.hpp"
#include "plan/opponent.hpp"
#include "plan/race.hpp"
#include "plan/routines.hpp"
#include "plan/rules_check.hpp"

namespace sslkit::plan {

enum FkTask : int {
  kFreeKick = 0,
  kRoutine,
  kPass,
  kLob,
  kDribble,
  kShoot,
  kPosition,
  kFormation,
  kKickTo,
  kMoveTo,
  kKick,
  kTurn,
  kDash,
  kFkTaskCount
};
const char* fk_task_name(int task);

struct SearchOptions {
  std::vector<double> pass_arrive_speeds{1.2, 2.5};  // [m/s] ball speed at the receiver
  std::vector<double> shoot_speeds{6.5, 8.0};        // [m/s] candidates above the rule cap are illegal
  int shoot_targets = 3;            // aim points across the goal mouth
  int dribble_dirs = 3;             // towards the goal and +-45 degrees
  double dribble_step = 0.5;        // [m]
  int followup_receivers = 2;       // pass candidates after a reception (closest to goal first)
  int opp_samples = 1;              // random opponent displacements per timed primitive
  // [m/s] Radius rate of the random opponent motion (the paper's transition model). 0: the
  // opponents hold their set-up while we form (what the defences do). With one random step per
  // timed primitive, maximised over ~60 routines and their actions, the search picked lucky
  // samples: at 0.8, value 0.53 per kick at the command vs 0.16 scored; at 0, 24 % vs 16 % goals
  // (training seed 2, fast, 300 kicks; s7-choice note).
  double opp_random_speed = 0.0;
  double max_shot_distance = 7.0;   // [m] no shot candidates from farther
  double turn_rate = 6.0;           // [rad/s] the holder turning with the ball
  double turn_settle = 0.1;         // [s] added to every turn
  double aim_tolerance = 0.05;      // [rad]
  int depth_routine = 2;            // D[Routine]: kicker action, receiver action, then heuristic
  double formation_wait = 0.25;     // [s] waiting for less than this is not offered (formation stands)
  bool match_zone = true;           // only routines of the kick's zone (false: all, for benchmarks)
  // One-touch redirects: Pass(receiver, goal aim point) -- the receiver stands on the ball
  // path facing the goal and kicks the arriving ball on at once (no reception, no turn).
  bool redirect = true;
  double redirect_arrive_speed = 3.0;  // [m/s] ball speed at the redirecting receiver
  double redirect_max_angle = 1.75;    // [rad] largest turn of the ball's direction (~100 deg)
  double redirect_shot_margin = 0.3;   // [m/s] shot speed under the rule cap (the robot may move)
  // No waiting for the formation after this long [s after the command]: a runner blocked by
  // a defender never "arrives", and waiting for it only lets the defence settle.
  double formation_deadline = 3.0;
  // A received ball is held while the holder turns to aim. tackle = true: opponents that reach
  // it within that time take it. Off by default: a ball on the dribbler cannot be taken in
  // lib/sim (a held ball has no contacts), and with the controller keeping its dribbler on
  // (s6-tackle note, seed 1, 533 receptions) none was taken before our kick; what the chasers
  // do is stand at the ball in the shot's path (react() during the turn, then the shot race).
  // (The s3-value losses "during the turn" were the controller giving up with a defender next
  // to the held ball and switching the dribbler off.)
  bool tackle = false;
  double tackle_reach = 0.12;       // [m] opponent centre to ball distance that wins it
  double hold_kick_time = 0.1;      // [s] from aimed to the ball leaving (settling, firing)
};

// One routine resolved for the current kick: which robot plays which role, where it goes.
struct RoutineContext {
  int routine = -1;                          // index in the book
  std::array<int, kMaxRobots> role{};        // role index per our robot, -1 none
  std::array<Vec2, kMaxRobots> target{};     // per our robot (its position if no role)
  std::array<Vec2, kMaxRobots> start{};      // STOP position per our robot
  std::array<double, kMaxRobots> delay{};
  std::vector<int> receivers;                // our robot indices that may receive
  double ready_time = 0;                     // [s] after the command until the formation stands
};

class FreeKickDomain : public Domain<FkState> {
 public:
  FreeKickDomain(const RoutineBook& book, const OpponentConfig& opp, const RuleSet& rules,
                 SearchOptions opt = {}, RaceParams race = {}, RuleOptions rule_options = {});

  // Resolves the candidate routines for a kick from s0: zone match, allow/deny, and (if given)
  // only those in `only` (book indices). Robots are assigned to roles by distance; our goalie
  // (index `goalie`, -1 none) and the place kicker get no role.
  void prepare(const FkState& s0, int goalie, const std::vector<int>* only = nullptr);
  const std::vector<RoutineContext>& contexts() const { return ctx_; }
  const RoutineBook& book() const { return book_; }
  const RuleChecker& rules() const { return rules_; }
  const SearchOptions& options() const { return opt_; }
  const OpponentConfig& opponent() const { return opp_; }
  RaceParams& race_params() { return race_; }

  // Domain interface.
  int num_tasks() const override { return kFkTaskCount; }
  bool is_primitive(TaskId t) const override { return t >= kKick; }
  void children(const Action& a, const FkState& s, std::vector<Action>& out) const override;
  bool active(const Action& a, const FkState& s) const override;
  bool terminal(const Action& a, const FkState& s) const override;
  double reward(const Action& a, const FkState& s) const override;
  double heuristic(const Action& a, const FkState& s) const override;
  void terminal_states(const Action& a, const FkState& s, Rng& rng, std::vector<Outcome<FkState>>& out) const override;
  std::uint64_t abstract_key(const Action& a, const FkState& s) const override;
  // Once the budget is spent: no races, a routine not searched is worth nothing yet.
  double fallback(const Action& a, const FkState& s) const override {
    (void)s;
    return a.task == kRoutine ? 0.0 : (a.task >= kKick ? opp_.rewards.step : 0.0);
  }

  // The kick a Pass/Lob/Shoot (or its kickTo/kick) would make from s.
  Kick kick_of(const Action& a, const FkState& s) const;
  // The race of that kick from s (after turning to aim, if needed).
  RaceResult race_of(const Action& a, const FkState& s) const;
  // A Pass that is a one-touch redirect, and its aim point on the goal line.
  static bool is_redirect(const Action& a) { return (a.task == kPass || owner_of(a.param) == kPass) && (local_of(a.param) % 16) >= 8; }
  Vec2 redirect_target(const Action& a) const;
  double redirect_speed() const;
  // Human-readable name of a subtask instance in state s, e.g. "Pass(near-post,2.5)".
  std::string name(const Action& a, const FkState& s) const;
  // Why an action is not active in s ("" if it is); for tests and logs.
  std::string why_inactive(const Action& a, const FkState& s) const;

  // The defence set-up (Formation::key) that formation_routines are looked up with, fixed for a
  // restart: the controller observes it once, when the restart is first seen, as the tables were
  // learned on the set-up at the start of a kick (re-observed at the command, after our robots
  // moved to their STOP positions and markers followed, it changed the routine of 124 of 500
  // kicks; seed 2017, 100 per opponent). Unset: observed at every choice.
  void set_formation(std::optional<std::string> key) { formation_ = std::move(key); }
  std::uint64_t rollouts() const { return rollouts_; }
  void reset_rollouts() { rollouts_ = 0; }
  MaxqConfig planner_config(std::uint64_t seed, std::uint64_t max_nodes) const;

  // Parameter packing: owner task (4 bits), routine context (10 bits), local (16 bits).
  static std::int32_t pack(int owner, int ctx, int local) { return (owner << 26) | (ctx << 16) | local; }
  static int owner_of(std::int32_t p) { return (p >> 26) & 15; }
  static int ctx_of(std::int32_t p) { return (p >> 16) & 1023; }
  static int local_of(std::int32_t p) { return p & 0xFFFF; }

 private:
  const Routine& routine_of(int ctx) const { return book_.routines[static_cast<std::size_t>(ctx_[static_cast<std::size_t>(ctx)].routine)]; }
  void advance(FkState& s, int ctx, double dt, Rng* rng) const;
  double turn_time(const FkState& s, double heading) const;
  double shoot_speed(int idx) const;
  double pass_speed(const Action& a, const FkState& s) const;
  Vec2 receive_point(int ctx, int r, const FkState& s) const;
  Vec2 aim_point(int ti) const;
  // Opponents after a pass of `dt` seconds to `to`: the nearest RaceParams::chase.chasers run
  // at it (after their reaction delay), the goalie shifts to cover a shot from there.
  void react(FkState& s, const Vec2& to, double dt, double delay) const;
  void react(FkState& s, const Vec2& to, double dt) const { react(s, to, dt, race_.opp.reaction_delay); }
  // Chance that nobody takes the held ball at s.ball within `hold` seconds (opponents
  // already reacting).
  double hold_clear(const FkState& s, double hold) const;
  void race_outcomes(const Action& a, const FkState& s, Rng& rng, bool with_rewards, bool keep_kicked,
                     std::vector<Outcome<FkState>>& out) const;
  Violation violation(const Action& a, const FkState& s) const;
  double expected_reward(const RaceResult& r, bool shot) const;
  int slowest_teammate(int ctx, const FkState& s, double* remaining) const;

  const RoutineBook& book_;
  OpponentConfig opp_;
  RuleChecker rules_;
  SearchOptions opt_;
  RaceParams race_;
  std::vector<RoutineContext> ctx_;
  std::optional<std::string> formation_;
  mutable std::uint64_t rollouts_ = 0;
  // Memo of the last races (Pass and its kickTo ask for the same race from the same state).
  struct Memo {
    std::uint64_t key = 0;
    RaceResult r;
    FkState aimed;
  };
  mutable std::array<Memo, 64> memo_{};
};

// Hash of the parts of a state a race depends on (ball, robots, holder, time, aim).
std::uint64_t race_state_hash(const FkState& s);

}  // namespace sslkit::plan
