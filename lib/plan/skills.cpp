#include "plan/skills.hpp"

#include <algorithm>

#include "model/intercept.hpp"

namespace sslkit::plan {

Vec2 avoid_obstacles(const Vec2& from, const Vec2& to, const std::vector<Obstacle>& obstacles, double clearance) {
  Vec2 d = to - from;
  double len = d.norm();
  if (len < 1e-6) return to;
  Vec2 e = d / len, n(-e.y(), e.x());
  // The first obstacle whose clearance circle the straight segment enters.
  double best_along = len;
  const Obstacle* hit = nullptr;
  for (const auto& o : obstacles) {
    Vec2 rel = o.pos - from;
    double along = rel.dot(e);
    double lateral = rel.dot(n);
    double c = clearance + o.radius - 0.09;  // clearance assumes robot-sized obstacles
    if (along <= 0 || along >= len || std::abs(lateral) >= c) continue;
    if ((to - o.pos).norm() < c) continue;  // the target itself is next to it: go anyway
    if (along < best_along) best_along = along, hit = &o;
  }
  if (!hit) return to;
  Vec2 rel = hit->pos - from;
  double lateral = rel.dot(n);
  // Pass on the side the obstacle is not on (to the left when it is dead ahead).
  double side = lateral > 0 ? -1.0 : 1.0;
  double c = clearance + hit->radius - 0.09;
  return hit->pos + n * side * (c + 0.05);
}

namespace {
double heading_rate(double theta, double heading, const SkillParams& p) {
  return std::clamp(p.angular_gain * wrap_angle(heading - theta), -p.max_angular, p.max_angular);
}
}  // namespace

Motion move_to(const Robot& r, const Vec2& target, double heading, const std::vector<Obstacle>& obstacles,
               const SkillParams& p) {
  Motion m;
  Vec2 via = avoid_obstacles(r.pos, target, obstacles, p.clearance);
  MotionLimits l = p.limits;
  if (p.max_speed > 0) l.vel = std::min(l.vel, p.max_speed);
  l.reaction_delay = 0;
  if ((via - r.pos).norm() > 1e-4 || r.vel.norm() > 1e-3) {
    // A detour point is passed through at speed, the real target is reached at rest.
    BangBang2D traj(r.pos, r.vel, via, l);
    m.vel = traj.vel_at(p.frame_dt);
    if ((via - target).norm() > 1e-6 && m.vel.norm() < 0.3 * l.vel) {
      Vec2 e = (via - r.pos);
      if (e.norm() > 1e-6) m.vel = e.normalized() * std::min(l.vel, std::max(m.vel.norm(), 0.3 * l.vel));
    }
  }
  if (m.vel.norm() > l.vel) m.vel *= l.vel / m.vel.norm();
  m.angular = heading_rate(r.theta, heading, p);
  return m;
}

SkillCommand receive(const Robot& r, const BallTrajectory& ball, const std::vector<Obstacle>& obstacles,
                     const SkillParams& p) {
  SkillCommand c;
  InterceptOptions io;
  io.dt = 0.05;
  Interception it = earliest_interception(ball, r.pos, r.vel, p.limits, io);
  Vec2 at = it.possible() ? it.point : ball.stop_pos();
  Vec2 ball_now = ball.pos_at(0);
  double face = angle_of(ball_now - at);
  if ((ball_now - at).norm() < 1e-6) face = r.theta;
  // Stand so that the ball meets the dribbler: behind the point, on the ball's side.
  Vec2 stand = at + unit(face + kPi) * 0.0;
  c.motion = move_to(r, stand, face, obstacles, p);
  c.dribbler = p.dribbler;
  return c;
}

SkillCommand kick_ball(const Robot& r, const Vec2& ball, const Vec2& target, double speed, KickType type,
                       const std::vector<Obstacle>& obstacles, const SkillParams& p) {
  SkillCommand c;
  double h = aim_heading(ball, target);
  Vec2 back = unit(h + kPi);
  Vec2 approach = ball + back * p.approach;
  Vec2 contact = ball + back * p.behind_ball;
  Vec2 rel = r.pos - ball;
  double behind = rel.dot(-unit(h));  // > 0: the robot is behind the ball w.r.t. the kick
  double lateral = std::abs(rel.dot(Vec2(-std::sin(h), std::cos(h))));
  double aim_err = std::abs(wrap_angle(h - r.theta));
  // Behind the ball and nearly lined up: push through the contact point and fire.
  if (behind > 0.05 && lateral < 0.04 && aim_err < 3 * p.aim_tolerance) {
    SkillParams slow = p;
    slow.max_speed = 0.8;  // gentle push: the kicker fires on the IR barrier
    c.motion = move_to(r, ball + unit(h) * 0.05, h, {}, slow);
    if (aim_err <= p.aim_tolerance) {
      c.kick = type;
      c.kick_speed = speed;
    }
    (void)contact;
    return c;
  }
  // Otherwise go round to the approach point (the ball itself is an obstacle on the way).
  std::vector<Obstacle> obs = obstacles;
  obs.push_back({ball, 0.05});
  c.motion = move_to(r, approach, h, obs, p);
  return c;
}

}  // namespace sslkit::plan
