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
  double redirect_tolerance = 0.06;  // [rad] a one-touch shot is armed only when aimed this well
  double dribbler = 0.5;       // 0..1 while receiving or carrying
  double turn_rate = 6.0;      // [rad/s] turning on the spot with the ball on the dribbler
  bool turn_with_ball = true;  // kick_ball may turn with a received ball (never for the place
                               // kicker: moving the ball before the kick would be a double touch)
  double center_to_front = 0.0965;  // [m] robot centre to the ball centre at the kicker (front + ball radius)
  double chip_elevation = 0.7853981633974483;  // [rad] the kicker's chip angle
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


// Receive on the dribbler: the first point of the ball path the robot can reach AT REST
// (bang-bang to rest + receive_margin before the ball), facing the ball, so the ball meets
// a still dribbler (a robot running into the ball bounces it off: relative speed above the
// capture limit). Falls back to the earliest interception (passing through) if no point can
// be reached at rest, and to the ball's stop point if none at all.
SkillCommand receive(const Robot& r, const BallTrajectory& ball, const std::vector<Obstacle>& obstacles,
                     const SkillParams& p, double receive_margin = 0.1);

// One-touch redirect: stand on the ball path (the same point as receive) facing `target`,
// kicker armed, so that the arriving ball is kicked on at once towards `target` (the kick
// direction is the robot's heading whatever the ball's incoming direction).
SkillCommand redirect(const Robot& r, const BallTrajectory& ball, const Vec2& target, double speed,
                      const std::vector<Obstacle>& obstacles, const SkillParams& p);

// Kick (flat or chip) the ball at `ball` towards `target` with `speed`: approach from behind,
// align, then push through and fire only when aimed within aim_tolerance. If the ball is
// already on the robot's dribbler (received), turn on the spot with the dribbler on and fire
// once aimed. The commanded kicker speed is corrected for the robot's own velocity, so the
// ball leaves at `speed` (3-D), which keeps it under the rule cap.
SkillCommand kick_ball(const Robot& r, const Vec2& ball, const Vec2& target, double speed, KickType type,
                       const std::vector<Obstacle>& obstacles, const SkillParams& p);

// Kicker speed to command so that the ball leaves a robot moving at `robot_vel` with 3-D
// speed `speed` in direction `heading` at elevation `elevation` (launch = robot velocity +
// kicker impulse).
// Clamped to [min(0.5, speed), speed]: a command never asks for more than the ball speed.
double kicker_speed_for(const Vec2& robot_vel, double heading, double elevation, double speed);

// The robot holds the ball on its dribbler (ball centre just in front of the flat front).
bool ball_on_dribbler(const Robot& r, const Vec2& ball);

// The heading that makes a ball kicked from `ball` pass through `target` (it is the straight
// line for flat and chip kicks alike: chips are planar in the kick direction).
inline double aim_heading(const Vec2& ball, const Vec2& target) { return angle_of(target - ball); }

// Field-frame velocity -> (forward, left) in the robot frame of a robot with heading theta.
inline Vec2 to_robot_frame(const Vec2& v, double theta) {
  double c = std::cos(theta), s = std::sin(theta);
  return {c * v.x() + s * v.y(), -s * v.x() + c * v.y()};
}

}  // namespace sslkit::plan
