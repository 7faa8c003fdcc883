#pragma once
// Trajectory prediction for the planner: the ball's state at t + dt, where and
// when it stops, and when it is low enough to be touched (below the model's
// max_touch_height, 0.15 m), all analytic via lib/model (O(1) per query); and
// robot extrapolation. Works from a fusion snapshot or from a WorldState
// message read off the stream.
#include <optional>

#include "model/ball_model.hpp"
#include "vision/ball_fusion.hpp"

namespace sslkit {
class WorldState;
class RobotState;
}

namespace sslkit::vision {

class BallPrediction {
 public:
  BallPrediction() = default;
  // t_now: the state time [s]. A kick in progress gives its fitted trajectory
  // (right slide/roll phase, hops); otherwise the ball state is extrapolated.
  BallPrediction(const FusedBall& b, const std::optional<KickInfo>& kick, double t_now, const BallParams& m);
  // From the stream: the primary ball and kick of a WorldState.
  static std::optional<BallPrediction> from_world(const WorldState& w, const BallParams& m);

  BallKinematics at(double dt) const;        // state dt seconds after t_now
  Vec2 pos_at(double dt) const { return at(dt).pos.head<2>(); }
  double stop_time() const;                  // [s] after t_now (0 if at rest)
  Vec2 stop_pos() const { return traj_.stop_pos(); }
  // Windows [t0, t1] after t_now where the ball is below max_touch_height; at
  // most ChipBall::Windows capacity; a flat ball has one window [0, inf).
  ChipBall::Windows touchable_windows() const;
  bool is_chip() const { return traj_.is_chip(); }
  const BallTrajectory& trajectory() const { return traj_; }
  double offset() const { return offset_; }  // t_now minus trajectory start [s]

 private:
  BallTrajectory traj_;
  double offset_ = 0;
};

// A robot extrapolated at constant velocity for dt [s] (capped at max_dt: robots
// do not keep going for seconds).
Vec2 robot_position_at(const Vec2& pos, const Vec2& vel, double dt, double max_dt = 0.5);

}  // namespace sslkit::vision
