#pragma once
// Interception race (PLANNING.md §3.4): the earliest time a robot can be at the
// ball while the ball is low enough to touch (< max_touch_height), with the
// bang-bang model and its reaction delay. Used by planner roll-outs and the
// evaluator; the cost is about (t_max / dt) time_to_reach calls.
#include "model/ball_model.hpp"
#include "model/robot_model.hpp"

namespace sslkit {

struct Interception {
  double t = kInf;                // ball and robot meet [s, trajectory time]; kInf: never
  Vec2 point = Vec2::Zero();      // where [m]
  double robot_time = kInf;       // robot's own earliest arrival at `point` [s]
  bool possible() const { return t < kInf; }
};

struct InterceptOptions {
  double reach = 0.09;    // [m] robot centre to ball contact (robot radius)
  double t_max = 5.0;     // [s] search horizon
  double dt = 0.02;       // [s] coarse sampling step, refined by bisection
  double t_min = 0.0;     // [s] ignore earlier times (e.g. ball still at the kicker)
};

Interception earliest_interception(const BallTrajectory& ball, const Vec2& robot_pos,
                                   const Vec2& robot_vel, const MotionLimits& limits,
                                   const InterceptOptions& opt = {});

}  // namespace sslkit
