#pragma once
// Bang-bang (trapezoidal) robot motion with bounded acceleration, braking and
// speed, shared by planner roll-outs (interception races) and the simulator's
// controllers (PLANNING.md §3.4). Closed form per axis; the 2-D version splits
// the limits between the axes with an angle alpha found by bisection so both
// axes arrive together (the usual SSL approach). No allocation; ~1 us per query.
#include <array>

#include "geom/vec.hpp"

namespace sslkit {

struct MotionLimits {
  double acc = 3.0;             // [m/s^2] max acceleration (speeding up)
  double brake = 3.0;           // [m/s^2] max deceleration (slowing down)
  double vel = 2.0;             // [m/s] max speed
  double reaction_delay = 0.0;  // [s] before the robot reacts it keeps its velocity

  // PLANNING.md §3.4 defaults: own robots (TIGERs default 2 m/s, 3 / 6 m/s^2) and
  // assumed opponents (UBC: 3 m/s, 4 m/s^2, with a reaction delay).
  static MotionLimits own() { return {3.0, 6.0, 2.0, 0.0}; }
  static MotionLimits opponent() { return {4.0, 4.0, 3.0, 0.2}; }
};

// 1-D bang-bang trajectory from (x0, v0) to rest at x1, time-optimal under the limits.
class BangBang1D {
 public:
  BangBang1D() = default;
  BangBang1D(double x0, double v0, double x1, double acc, double brake, double vmax);
  BangBang1D(double x0, double v0, double x1, const MotionLimits& l)
      : BangBang1D(x0, v0, x1, l.acc, l.brake, l.vel) {}

  double duration() const { return total_; }
  double pos_at(double t) const;
  double vel_at(double t) const;
  double acc_at(double t) const;

 private:
  struct Phase {
    double t = 0;  // duration [s]
    double a = 0;  // constant acceleration [m/s^2]
    double x = 0, v = 0;  // state at the phase start
  };
  void push(double t, double a);
  std::array<Phase, 4> ph_{};
  int n_ = 0;
  double x0_ = 0, v0_ = 0, total_ = 0;
};

// BangBang1D(x0, v0, x1, ...).duration() without building the profile (for searches).
double bang_bang_time_1d(double x0, double v0, double x1, double acc, double brake, double vmax);

// Earliest time to be at x1 when passing through is allowed (any final velocity).
double pass_time_1d(double x0, double v0, double x1, double acc, double brake, double vmax);

// 2-D bang-bang to rest at a target, with the reaction delay applied first.
class BangBang2D {
 public:
  BangBang2D() = default;
  BangBang2D(const Vec2& p0, const Vec2& v0, const Vec2& target, const MotionLimits& l);

  double duration() const { return delay_ + std::max(x_.duration(), y_.duration()); }
  Vec2 pos_at(double t) const;
  Vec2 vel_at(double t) const;

 private:
  Vec2 p0_ = Vec2::Zero(), v0_ = Vec2::Zero();
  double delay_ = 0;
  BangBang1D x_, y_;
};

// Time for a robot at p0 with velocity v0 to reach `target` moving at any final
// speed (interception: passing through counts), including the reaction delay.
double time_to_reach(const Vec2& p0, const Vec2& v0, const Vec2& target, const MotionLimits& l);
// Time to reach `target` and stop there, including the reaction delay.
double time_to_stop_at(const Vec2& p0, const Vec2& v0, const Vec2& target, const MotionLimits& l);

}  // namespace sslkit
