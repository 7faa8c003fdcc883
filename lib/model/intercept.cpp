#include "model/intercept.hpp"

#include <algorithm>
#include <cmath>

namespace sslkit {

namespace {

// Robot time to touch the ball at trajectory time t (kInf while the ball is too high).
double robot_time_at(const BallTrajectory& ball, double t, const Vec2& p0, const Vec2& v0,
                     const MotionLimits& l, double reach, Vec2* point) {
  BallKinematics k = ball.state_at(t);
  if (ball.is_chip() && !ball.chip().touchable_at(t)) return kInf;
  Vec2 b = k.pos.head<2>();
  *point = b;
  Vec2 rel = b - p0;
  double d = rel.norm();
  if (d <= reach) return std::max(0.0, l.reaction_delay);
  Vec2 target = b - rel / d * reach;
  return time_to_reach(p0, v0, target, l);
}

}  // namespace

Interception earliest_interception(const BallTrajectory& ball, const Vec2& robot_pos,
                                   const Vec2& robot_vel, const MotionLimits& limits,
                                   const InterceptOptions& opt) {
  Interception out;
  double dt = opt.dt > 0 ? opt.dt : 0.02;
  double t_end = std::max(opt.t_min, opt.t_max);
  double prev = opt.t_min;
  Vec2 point;
  for (double t = opt.t_min;; t = std::min(t + dt, t_end)) {
    double rt = robot_time_at(ball, t, robot_pos, robot_vel, limits, opt.reach, &point);
    if (rt <= t) {
      // Refine between the last infeasible and this feasible sample.
      double lo = prev, hi = t;
      if (t > opt.t_min) {
        for (int i = 0; i < 12; ++i) {
          double mid = 0.5 * (lo + hi);
          Vec2 pm;
          double rm = robot_time_at(ball, mid, robot_pos, robot_vel, limits, opt.reach, &pm);
          if (rm <= mid)
            hi = mid;
          else
            lo = mid;
        }
      }
      out.t = hi;
      out.robot_time = robot_time_at(ball, hi, robot_pos, robot_vel, limits, opt.reach, &out.point);
      return out;
    }
    if (t >= t_end) break;
    prev = t;
  }
  return out;
}

}  // namespace sslkit
