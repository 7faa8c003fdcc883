#pragma once
#include <array>
// The closed loop of ssl-plan-freekick, callable in process (the evaluator runs thousands of
// kicks through it): (world state, referee state, time) -> commands for all our robots, plus a
// sslkit.Plan record per decision.
//
// Phases: idle -> prepare (STOP / placement before OUR free kick: choose the routine, move to
// the routine's start points at the STOP speed) -> execute (our DIRECT/INDIRECT free kick:
// refine every frame, teammates run the routine, the place kicker takes the planned first
// action) -> play (ball in play: receive, follow-up action) -> done (goal, loss, out, timeout or
// a new referee command). At THEIR free kick (or the STOP before it): defend with the opponent
// configuration's defence set-up.
#include <optional>
#include <string>
#include <vector>

#include "plan/defense.hpp"
#include "plan/freekick_planner.hpp"
#include "plan/skills.hpp"
#include "ssl_gc_referee_message.pb.h"
#include "sslkit.pb.h"

namespace sslkit::plan {

struct ControllerOptions {
  Team team = BLUE;
  RuleSet rules = RuleSet::division_a();
  PlannerOptions planner;              // seed, search options, race parameters
  std::uint64_t choice_nodes = 40000;  // budget of the full routine choice (during STOP)
  std::uint64_t refine_nodes = 2500;   // budget per frame of the refinement (deterministic)
  int refine_top = 3;                  // routines refined per frame (when not lock_routine)
  bool lock_routine = true;            // refine only the routine of the last full choice
  double play_timeout = 6.0;           // [s] after the kick: the play is over
  bool timing = false;                 // report wall-clock think time (breaks byte-identity)
  // The controller has no dribbling skill: a Dribble branch would be a plan the robots never
  // follow (measured: 52 of 271 received passes chose Dribble, the holder stood still, 0 goals).
  // false removes Dribble from the search (planner.search.dribble_dirs = 0).
  bool plan_dribbles = false;
  // Our robots' motion is planned from the velocity we commanded them last (when it is at most
  // commanded_velocity_age old) instead of the world state's: a tracker's velocity lags the
  // robot by a few frames, and bang-bang from a lagging velocity accelerates a receiver at a
  // fraction of its limit (session 8, full chain: 0 of 16 chips received; with it 6 of 16, and
  // 17 -> 27 % goals on training seed 3). Off for a world state that is the simulator's truth.
  bool commanded_velocity = true;
  double commanded_velocity_age = 0.1;  // [s]
  SkillParams skills;
};

class Controller {
 public:
  Controller(const RoutineBook& book, const OpponentConfig& opp, ControllerOptions opt);

  struct Output {
    RobotCommands commands;  // one command per robot of ours, by id
    std::vector<Plan> plans; // decisions made this frame (usually none)
  };
  // One frame. `referee` may be null (no referee seen yet: robots stay still). `t` is the
  // frame time [s, Unix]; referee timestamps are compared with it.
  Output step(const WorldState& world, const Referee* referee, double t);

  const char* phase() const;
  const Decision& decision() const { return decision_; }
  const std::string& result() const { return result_; }  // outcome of the last play ("" while running)

 private:
  enum class Phase { kIdle, kPrepare, kExecute, kPlay, kDone, kDefend };
  struct View {  // the world in the attacking frame
    FkState s;
    std::vector<std::uint32_t> our_ids, their_ids;
    int goalie = -1;      // index into ours
    Vec3 ball3 = Vec3::Zero(), ball_vel3 = Vec3::Zero();
    bool has_ball = false;
  };
  View view(const WorldState& world, const Referee* ref) const;
  // full: choice over all routines; final_kick: the choice budget within the refined routines.
  void decide(const View& v, bool full, bool final_kick = false);
  Plan make_plan(const View& v, const char* phase) const;
  void act_prepare(const View& v, Output& out);
  void act_execute(const View& v, Output& out);
  void act_play(const View& v, Output& out);
  void act_defend(const View& v, Output& out, bool stop);
  void act_idle(const View& v, Output& out, bool stop);
  void command(const View& v, int i, const SkillCommand& c, Output& out) const;
  std::vector<Obstacle> obstacles(const View& v, int self, bool ball_keep_out) const;
  void finish(const View& v, const std::string& result, Output& out);

  const RoutineBook& book_;
  OpponentConfig opp_;
  ControllerOptions opt_;
  FreeKickPlanner planner_;
  Phase phase_ = Phase::kIdle;
  Decision decision_;
  bool have_decision_ = false;
  std::vector<int> top_;           // book indices refined per frame
  int kicker_id_ = -1;             // place kicker robot id
  int receiver_id_ = -1;           // planned receiver robot id
  std::uint32_t counter_ = 0;      // referee command counter of the current set piece
  bool counter_valid_ = false;
  double t_command_ = 0;           // [s] when our free kick was given
  double t_kick_ = 0;              // [s] when the ball got in play
  // The velocity each of our robots (by id) was commanded last, in the attacking frame, and when
  // (frame time; 0 = never: a command at frame time 0 is not used, which only the simulator's
  // very first step can give).
  double now_ = 0;
  mutable std::array<Vec2, 16> cmd_vel_{};
  mutable std::array<double, 16> cmd_t_{};
  Vec2 ball_at_command_ = Vec2::Zero();
  int holder_id_ = -1;             // teammate that received, during play
  Decision follow_;                // decision of the holder after a reception
  bool have_follow_ = false;
  bool locked_ = false;            // the place kicker committed to the planned kick
  bool executed_ = false;          // the full choice after the free-kick command was made
  std::string result_;
  std::string last_key_;
  double think_ = 0;               // [s] wall time of the last decision (reported with timing)           // routine + first action of the last emitted plan
};

}  // namespace sslkit::plan
