#pragma once
// Robot skills shared by the planner's controller and by simulated opponents (lib/eval):
// moveTo on a bang-bang trajectory (lib/model) around obstacles, receive/intercept a moving
// ball, and kick/chip aiming. Every skill returns a field-frame velocity; to_robot_frame
// makes the wire command (robot frame: forward, left).
#include <vector>

#include "model/ball_model.hpp"
#include "model/robot_model.hpp"
#include "plan/world.hpp"

namespace sslkit::plan {

struct SkillParams {
  MotionLimits limits = MotionLimits::own();
  double max_speed = 0;        // [m/s] extra cap (1.5 during STOP), 0 = limits.vel
  double frame_dt = 1.0 / 60;  // [s] the command is the trajectory velocity one frame ahead
  double clearance = 0.22;     // [m] centre distance kept from obstacle centres (2 radii + margin)
  double angular_gain = 5.0;   // [1/s] P gain on the heading error
  double max_angular = 8.0;    // [rad/s]
  double behind_ball = 0.11;   // [m] kicker centre behind the ball when kicking (radius + ball)
  double approach = 0.25;      // [m] approach point behind the ball before the final push
  double aim_tolerance = 0.05; // [rad] fire only when aimed this well
  double dribbler = 0.5;       // 0..1 while receiving or carrying
};

struct Obstacle {
  Vec2 pos = Vec2::Zero();
  double radius = 0.09;
};

struct Motion {
  Vec2 vel = Vec2::Zero();  // field frame [m/s]
  double angular = 0;       // [rad/s]
};

enum class KickType { kNone, kFlat, kChip };

struct SkillCommand {
  Motion motion;
  KickType kick = KickType::kNone;
  double kick_speed = 0;  // [m/s] 3-D
  double dribbler = 0;    // 0..1
};

// Where to go so that the straight path from `from` avoids the obstacles: the target itself,
// or a detour point beside the first obstacle on the way.
Vec2 avoid_obstacles(const Vec2& from, const Vec2& to, const std::vector<Obstacle>& obstacles, double clearance);

// Drive to `target` and face `heading`; obstacles avoided; bang-bang velocity profile.
Motion move_to(const Robot& r, const Vec2& target, double heading, const std::vector<Obstacle>& obstacles,
               const SkillParams& p);

// Intercept a moving ball (earliest reachable point of its trajectory, lib/model) and face it.
// Falls back to the ball's stop point when no interception is possible.
SkillCommand receive(const Robot& r, const BallTrajectory& ball, const std::vector<Obstacle>& obstacles,
                     const SkillParams& p);

// Kick (flat or chip) the ball at `ball` towards `target` with `speed`: approach from behind,
// align, then push through and fire only when aimed within aim_tolerance.
SkillCommand kick_ball(const Robot& r, const Vec2& ball, const Vec2& target, double speed, KickType type,
                       const std::vector<Obstacle>& obstacles, const SkillParams& p);

// The heading that makes a ball kicked from `ball` pass through `target` (it is the straight
// line for flat and chip kicks alike: chips are planar in the kick direction).
inline double aim_heading(const Vec2& ball, const Vec2& target) { return angle_of(target - ball); }

// Field-frame velocity -> (forward, left) in the robot frame of a robot with heading theta.
inline Vec2 to_robot_frame(const Vec2& v, double theta) {
  double c = std::cos(theta), s = std::sin(theta);
  return {c * v.x() + s * v.y(), -s * v.x() + c * v.y()};
}

}  // namespace sslkit::plan
