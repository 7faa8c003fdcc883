#pragma once
// Pluggable team controllers for the simulator: a function from the world (and
// the referee state) to robot commands for one team. The evaluator plugs its own
// (planner, fitted opponent defences); these are simple, cheap defaults that make
// every scenario meaningful: a scripted attacker (shoot or pass, receive, shoot,
// ball placement) and a standard defence (goalie, ball blocker, wall, markers).
//
// Controllers are called at the episode's control period (10 ms by default), not
// at every physics step, and must only command their own team's robots.
#include <array>
#include <cstdint>
#include <functional>

#include "model/ball_model.hpp"
#include "sim/referee.hpp"
#include "sim/world.hpp"

namespace sslkit::sim {

struct TeamCommands {
  std::array<SimCommand, kMaxRobotsPerTeam> cmd{};
  std::uint32_t set_mask = 0;  // bit id set: cmd[id] is new
  void set(std::uint32_t id, const SimCommand& c) {
    if (id >= kMaxRobotsPerTeam) return;
    cmd[id] = c;
    set_mask |= 1u << id;
  }
};

using Controller = std::function<void(const World&, const RefereeModel&, TeamColor, TeamCommands&)>;

// ---- building blocks (cheap: no allocation, no search)

// Global-velocity command driving r to `target` (stopping there) facing `orientation`,
// with a square-root braking profile within the robot's limits; max_speed caps it
// (1.5 m/s during STOP).
SimCommand move_to(const SimRobot& r, const Vec2& target, double orientation, double max_speed = 1e9);
// Gets behind the ball on the line from `aim` through the ball, then drives through
// it with the kicker armed (speed [m/s], elevation [rad]; 0 = flat).
SimCommand kick_towards(const SimRobot& r, const Vec2& ball, const Vec2& aim, double speed,
                        double elevation = 0);
// Free point on the segment from a to b: the smallest distance [m] from the segment to
// any robot of `team` (kInf if none).
double lane_clearance(const World& w, const Vec2& a, const Vec2& b, TeamColor team);

// ---- default controllers

struct AttackOptions {
  double shoot_clearance = 0.25;  // [m] shoot when the lane to the goal is this clear
  double pass_speed = 4.0;        // [m/s]
  double shot_speed = 6.5;        // [m/s] (capped by the rules anyway)
  bool allow_chip = true;         // chip over a blocker in front of the ball
};
Controller make_attacker(AttackOptions opt = {});

struct DefenceOptions {
  double blocker_distance = 0.6;  // [m] ball blocker distance from the ball (rules: >= 0.5 + radius)
  double chase_delay = 0.2;       // [s] reaction delay after the ball is in play
  bool mark = true;               // man-mark the nearest attackers with the rest
};
Controller make_defender(DefenceOptions opt = {});

// Robots stand still (the evaluator's "no opponent" baseline and tests).
Controller make_idle();

}  // namespace sslkit::sim
