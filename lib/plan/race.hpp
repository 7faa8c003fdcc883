#pragma once
// The interception race of one kick (PLANNING.md §3.4): ball arrival times from lib/model
// (two-phase flat ball, fixed-loss chip hops) against every robot's bang-bang time with its
// reaction delay; each opponent's chance to cut the ball is a logistic of its best slack
// (ball time minus robot time, at the points where the ball is low enough to touch).
// Who races (ChaseRule): only the `chasers` opponents with the best slack run for the ball; the
// goalie covers the goal on shots; the others hold their slots and take the ball only near
// where they stand (or where their hull is on the path), as real and modelled defences do.
// One call is one planner "roll-out". Attacking frame: the opponent goal is at +x.
#include <algorithm>
#include <array>
#include <string>

#include "geom/field.hpp"
#include "model/ball_model.hpp"
#include "model/robot_model.hpp"
#include "plan/world.hpp"

namespace sslkit::plan {

// How the defence reacts after our kick, in the race and in the planner's opponent moves.
// The names of plan::DefenseSetup::Reaction::chase apply (lib/eval/model_defender.cpp plays
// them): "ball" = the 2 earliest interceptors chase, "receiver" = 1 (markers stay on their
// men), "hold" = none; the goalie covers shots on the goal line in every case.
struct ChaseRule {
  int chasers = 2;           // opponents (goalie excluded) that chase freely; < 0: all of them
  // [m] The others shift within this of where they stand when the ball comes (a slot moves
  // with the ball; a holder does not run across the field). Training seeds 1+2 (fast, 100
  // kicks x 5 built-in models each, s5-race note), planner goals of 1000: every opponent
  // chasing 74; 2 chasers with 0.3 / 0.5 / 0.8 m: 94 / 95 / 99 (the radius: within noise).
  double hold_radius = 0.5;
  // Chasers of a chase name above, -1 for an unknown name.
  static int chasers_of(const std::string& chase);
  // How many of `eligible` opponents chase (all of them when chasers < 0).
  int count(int eligible) const { return chasers < 0 ? eligible : std::min(eligible, chasers); }
};

struct RaceParams {
  BallParams ball;                                     // lib/model defaults (TIGERs 2025)
  MotionLimits own = MotionLimits::own();              // our receivers
  MotionLimits opp = MotionLimits::opponent();         // opponents (incl. reaction delay)
  double slack_scale = 0.15;     // [s] logistic scale of the race (PLANNING.md: 0.1-0.2 s)
  double reach = 0.09;           // [m] robot centre to ball contact
  int samples = 8;               // points along the ball path checked per opponent
  double shot_sigma = 0.035;     // [rad] kick direction noise (1 sigma) for shots
  double chip_elevation = 0.7853981633974483;  // [rad] 45 degrees
  double goalie_bonus = 0.1;     // [s] a keeper dives: counts as this much faster on the goal line
  // Chance to trap a chip that reaches the receiver (times chip_hop_receive if it still hops
  // there). Measured in lib/sim (s6-tackle note, seeds 1-2, fast): at 0.35 lobs were predicted
  // received 0.10-0.13 and reached our team first 0.32-0.38; at 1.0 predicted 0.64, actual 0.55.
  double chip_receive = 0.85;
  // Share of planned one-touch shots (redirects) that leave as planned: the receiver must stand
  // on the path aimed in time. Fitted on simulated batches held out from the evaluation seed
  // (lib/sim, seed 1, fast mode, built-in defences pooled, with cut_margin 0.15; s4-value note):
  // at 0.4, 83 redirects were predicted at 8.9 % goals and scored 13.3 %. (Session 3's 0.4 was
  // fitted on seed 2017, the evaluation seed.)
  double redirect_execution = 0.6;
  // [s] An opponent must be this much earlier than the ball at a point of its path to take it
  // (it reaches the path, then has to stop or deflect the ball with its hull or dribbler).
  // A robot whose hull already stands on the path blocks regardless. Fitted on seed 1 (s4-value):
  // at 0 direct shots were predicted 5 % and scored 9 %, follow-up shots 7-9 % vs 10-15 %,
  // pass receptions 0.59 vs 0.88; at 0.15: shots 12-14 % vs 13-14 %, follow-ups 13 % vs 12-13 %.
  double cut_margin = 0.15;
  // [s] Our receiver meets the ball on its path (receive skill), not only at the planned point:
  // it counts as this much earlier in its race (seed 1: receptions predicted 0.71, received 0.9).
  double receive_margin = 0.15;
  double chip_hop_receive = 0.2;  // chance to control a chip that still hops at the receiver
  ChaseRule chase;                // who runs for the ball (per opponent: OpponentConfig::race)
  // [s] In the planner's opponent moves (FreeKickDomain::react) the opponents that do not
  // chase keep running with their current velocity for up to this long: after a reception
  // they are still on their way to the slots of the new ball position (a wall or a blocker onto
  // the ball-goal line, zones shifting with the ball). 0: they stand where they are.
  // Training seed 2 (fast, 60 kicks x 5 built-in models, planner, s6-tackle note): 0 -> 0.5 s
  // 41 -> 48 goals of 300, the follow-up p(goal) predicted at 2.25-3 m 23 -> 15 % (scored 8-12 %).
  double holder_coast = 0.5;
};

struct Kick {
  Vec2 from = Vec2::Zero();
  Vec2 target = Vec2::Zero();  // receive point (pass/lob) or aim point on the goal line (shot)
  double speed = 0;            // 3-D kick speed [m/s]
  bool chip = false;
  double heading() const { return angle_of(target - from); }
};

struct RaceResult {
  double p_success = 0;  // received by the receiver, or goal
  double p_out = 0;      // out of play (or shot wide)
  double p_loose = 0;    // nobody controls it in time (pass: rolls on; shot: stops short)
  int n = 0;             // opponents considered
  std::array<double, kMaxRobots> p_intercept{};  // by opponent j (ordered race already applied)
  double p_intercepted = 0;                      // sum of p_intercept
  std::array<Vec2, kMaxRobots> where{};          // where opponent j would cut the ball
  std::array<double, kMaxRobots> when{};         // [s] after the kick
  double t_arrival = 0;   // [s] ball at the target (or stop time if it stops short)
  Vec2 arrival = Vec2::Zero();  // where the receiver takes it
  double best_slack = -1e9;     // best opponent slack [s] (> 0: an opponent is early)
  double receiver_slack = 0;    // ball time minus receiver time at the target [s]
};

// Kick speed that makes a flat ball arrive at `dist` with about `arrive_speed` (clamped).
double flat_speed_for(double dist, double arrive_speed, double max_speed, const BallParams& prm);
// 3-D chip speed whose first touchdown is at `dist` (45 degrees, no drag).
double chip_speed_for(double dist, double elevation);

// Pass or lob to our robot `receiver` (index into s.ours).
RaceResult pass_race(const FkState& s, const Kick& k, int receiver, const RaceParams& p, const Field& f);
// Shot at the goal at +x.
RaceResult shot_race(const FkState& s, const Kick& k, const RaceParams& p, const Field& f);

// Probability a shot from `from` scores, maximised over `targets` aim points (a heuristic).
double best_shot_probability(const FkState& s, const Vec2& from, double speed, int targets,
                             const RaceParams& p, const Field& f);

}  // namespace sslkit::plan
