#pragma once
// One free kick of the batch in the physics simulator (lib/sim): our team (blue,
// attacking +x) takes a direct free kick from the sampled restart, the opponent
// defends with its DefenseModel (model_defender.hpp), lib/sim's referee model
// ends the episode, and the result is classified into the report's outcomes:
//   goal            a valid goal
//   saved           the defence won the ball (or deflected it out) after a shot
//   intercepted     the defence won the ball before any shot
//   out             the ball left the field (no defender touch after a shot)
//   timeout         nothing decisive before the referee's episode timeout
//   rule_violation  double touch, invalid (chipped) goal, or any kick of ours
//                   faster than the rule set's ball speed limit (kick speeds are
//                   NOT capped by the simulator: breaking the limit is ours to avoid)
// A shot is a kick of ours whose straight line crosses the goal line between the
// posts (+5 cm); its origin is the kick position.
#include <functional>
#include <memory>
#include <string>

#include "eval/runner.hpp"
#include "plan/world.hpp"
#include "sim/controllers.hpp"
#include "sim/episode.hpp"

namespace sslkit::eval {

// Makes our team's controller for one kick of `policy`; `world` is already set
// up (robots placed, ball at the restart).
using AttackerFactory =
    std::function<sim::Controller(const KickSetup& kick, const sim::World& world)>;

// One kick's attacker plus an optional observer called after every physics step
// (the full chain's camera model watches the world through it; eval/full_chain.hpp).
struct AttackerRun {
  sim::Controller control;
  std::function<void(const sim::World&)> observe;  // may be empty
};
using AttackerRunFactory = std::function<AttackerRun(const KickSetup& kick, const sim::World& world)>;

struct KickSimSettings {
  bool full_chain = false;       // camera model -> fusion -> planner -> radio codec -> physics (needs attacker_run)
  double stop_duration = 2.0;    // [s] STOP before the free-kick command (set-up time)
  double play_time = 6.0;        // [s] after the free-kick deadline before a timeout
  double control_period = 1.0 / 60;  // [s] both teams decide at the vision rate
  // Our team's controller per policy. Empty: only "primitive" is available
  // (lib/sim's scripted attacker: shoot if the lane is clear, else pass, receive, shoot).
  AttackerFactory attacker;
  // When set, used instead of `attacker` (the full chain sets it).
  AttackerRunFactory attacker_run;
};

// The outcome split from a finished episode and the kicks recorded during it.
struct KickTrace {
  bool shot = false;                 // a shot has been taken
  bool since_shot_defender_touch = false;
  bool too_fast = false;             // a kick of ours broke the speed limit
  Vec2 shot_origin = Vec2::Zero();
};
KickResult classify(sim::Outcome o, const KickTrace& trace);

// Watches world events after each step and fills the trace (our team = blue).
void trace_step(const sim::World& w, double max_ball_speed, KickTrace& trace);

// Diagnostic kick trace (issue 9 calibration of the planner's race): after kick_trace_open(FILE)
// (`ssl-evaluate run --trace FILE`), or when the environment variable SSLKIT_KICK_TRACE names a file
// (appended to; for runs through other tools), every kick writes one JSON line (opponent, policy,
// index, outcome, and the ball events of the kick: kicks, touches, captures, releases, goal,
// out, with every robot's position, velocity and orientation at our kicks and at every capture),
// and the planner appends its decisions (lib/eval/planner_attacker.cpp). Lines of several threads
// never interleave; their order is not deterministic (join them by opponent, policy, index).
bool kick_trace_enabled();
void kick_trace_write(const std::string& line);
// Opens FILE for the trace (written atomically: it appears at kick_trace_commit). Call both
// before and after the batch, not while kicks are played.
void kick_trace_open(const std::string& path);
void kick_trace_commit();

// The factory the runner uses for --fast (truth) mode.
SimulatorFactory make_kick_simulator(const BatchConfig& config, KickSimSettings settings);

// A kick's scene as its play starts, without playing it: both teams placed, the ball at the
// restart (attack frame, blue = ours); what the planner sees at its first decision.
plan::FkState kick_scene(const BatchConfig& config, const KickSetup& kick);

// The primitive routine (SRC's baseline): lib/sim's scripted attacker.
sim::Controller primitive_attacker();

}  // namespace sslkit::eval
