#include "plan/skills.hpp"

#include <algorithm>

#include "model/intercept.hpp"

namespace sslkit::plan {

namespace {
Vec2 avoid_obstacles(const Vec2& from, const Vec2& to, const std::vector<Obstacle>& obstacles, double clearance,
                     int depth);
}

Vec2 avoid_obstacles(const Vec2& from, const Vec2& to, const std::vector<Obstacle>& obstacles, double clearance) {
  return avoid_obstacles(from, to, obstacles, clearance, 3);
}

namespace {
Vec2 avoid_obstacles(const Vec2& from, const Vec2& to, const std::vector<Obstacle>& obstacles, double clearance,
                     int depth) {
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
  const double c = clearance + hit->radius - 0.09;
  // Robots standing shoulder to shoulder (a wall) are one obstacle: a detour point inside a
  // neighbour's clearance moves on along the same side until it is clear of all of them. Of the
  // two sides, the shorter way round (choosing by the first robot's side alone swung the robot
  // between the two ends of a wall it stood behind, and it never got round).
  auto detour = [&](double side) {
    Vec2 via = hit->pos + n * side * (c + 0.05);
    for (int k = 0; k < 40; ++k) {
      bool inside = false;
      for (const auto& o : obstacles) {
        double co = clearance + o.radius - 0.09;
        if ((to - o.pos).norm() < co) continue;  // the target's own neighbour: as above
        if ((via - o.pos).norm() < co) {
          inside = true;
          break;
        }
      }
      if (!inside) break;
      via += n * side * 0.05;
    }
    return via;
  };
  const Vec2 left = detour(1.0), right = detour(-1.0);
  auto way = [&](const Vec2& v) { return (v - from).norm() + (to - v).norm(); };
  // Ties (an obstacle dead ahead): to the left.
  const Vec2 via = way(right) < way(left) - 1e-9 ? right : left;
  // The way to the detour point may cross a neighbour too: detour round that first.
  return depth > 0 ? avoid_obstacles(from, via, obstacles, clearance, depth - 1) : via;
}
}  // namespace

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

namespace {
// Where to meet the ball: the first sampled point of the path the robot reaches at rest
// `margin` seconds before the ball (else the earliest interception, passing through).
// Returns the meeting point and the ball's direction of travel there.
bool meet_point(const Robot& r, const BallTrajectory& ball, const SkillParams& p, double margin, Vec2* at,
                Vec2* travel) {
  MotionLimits l = p.limits;
  l.reaction_delay = 0;
  const double t_stop = std::min(ball.stop_time(), 4.0);
  const double step = 0.04;
  // Start at the path point nearest to the robot (least running, so it can stand still when
  // the ball comes) and search outwards, later points first.
  double t0 = 0, best = 1e18;
  for (double t = step; t < t_stop; t += step) {
    double d = (ball.pos_at(t) - r.pos).squaredNorm();
    if (d < best) best = d, t0 = t;
  }
  const int n = static_cast<int>(t_stop / step) + 1;
  for (int k = 0; k < 2 * n; ++k) {
    double t = t0 + ((k + 1) / 2) * step * (k % 2 ? -1 : 1);
    if (t <= 0 || t >= t_stop || !ball.touchable_at(t)) continue;
    Vec2 q = ball.pos_at(t);
    Vec2 u = ball.pos_at(std::min(t + 0.01, ball.stop_time())) - q;
    if (u.norm() < 1e-6) continue;
    u.normalize();
    // The robot centre stands behind the contact point, the ball meets its front.
    Vec2 stand = q + u * p.center_to_front;
    // Already standing there (no need to get there early) or there in time at rest.
    if ((stand - r.pos).norm() < 0.06 || BangBang2D(r.pos, r.vel, stand, l).duration() + margin <= t) {
      *at = q;
      *travel = u;
      return true;
    }
  }
  InterceptOptions io;
  io.dt = 0.05;
  Interception it = earliest_interception(ball, r.pos, r.vel, p.limits, io);
  if (!it.possible()) return false;
  *at = it.point;
  Vec2 u = ball.pos_at(std::min(it.t + 0.01, t_stop)) - it.point;
  *travel = u.norm() > 1e-6 ? Vec2(u.normalized()) : Vec2(unit(r.theta + kPi));
  return true;
}
}  // namespace

bool ball_on_dribbler(const Robot& r, const Vec2& ball) {
  Vec2 d = ball - r.pos;
  double fx = d.dot(unit(r.theta)), fy = d.dot(unit(r.theta + kPi / 2));
  return fx > 0.06 && fx < 0.135 && std::abs(fy) < 0.06;
}

double kicker_speed_for(const Vec2& robot_vel, double heading, double elevation, double speed) {
  // |v + s e| = speed with e the unit launch direction (3-D): s = -(v.e) + sqrt((v.e)^2 - |v|^2 + speed^2).
  Vec2 h = unit(heading) * std::cos(elevation);
  double ve = robot_vel.dot(h);
  double disc = ve * ve - robot_vel.squaredNorm() + speed * speed;
  double s = disc <= 0 ? 0.5 : std::max(0.5, -ve + std::sqrt(disc));
  // Never above the planned ball speed: the rules' speed cap holds for the command too.
  return std::min(speed, s);
}

SkillCommand receive(const Robot& r, const BallTrajectory& ball, const std::vector<Obstacle>& obstacles,
                     const SkillParams& p, double receive_margin) {
  SkillCommand c;
  Vec2 at, travel;
  if (!meet_point(r, ball, p, receive_margin, &at, &travel)) {
    at = ball.stop_pos();
    travel = unit(r.theta + kPi);
  }
  double face = angle_of(-travel);
  // Stand so that the ball meets the dribbler: the centre behind the contact point.
  Vec2 stand = at + travel * p.center_to_front;
  c.motion = move_to(r, stand, face, obstacles, p);
  c.dribbler = p.dribbler;
  return c;
}

SkillCommand redirect(const Robot& r, const BallTrajectory& ball, const Vec2& target, double speed,
                      const std::vector<Obstacle>& obstacles, const SkillParams& p) {
  SkillCommand c;
  Vec2 at, travel;
  if (!meet_point(r, ball, p, 0.1, &at, &travel)) return receive(r, ball, obstacles, p);
  // The ball leaves with the robot's own velocity added (lib/sim, real kickers alike): the
  // kicker points where its part of the ball velocity must go, so the sum heads at the target.
  Vec2 want = unit(angle_of(target - at)) * speed - r.vel;
  double face = want.norm() > 1e-6 ? angle_of(want) : angle_of(target - at);
  // The kicker (front centre) on the ball path, facing the target.
  Vec2 stand = at - unit(face) * p.center_to_front;
  c.motion = move_to(r, stand, face, obstacles, p);
  // Armed only once aimed: a ball arriving early is received, not kicked astray (armed at
  // 3 x aim_tolerance, 8.6 deg, most one-touch shots from 2-3 m missed the 1 m goal).
  if (std::abs(wrap_angle(face - r.theta)) < p.redirect_tolerance) {
    c.kick = KickType::kFlat;
    c.kick_speed = kicker_speed_for(r.vel, r.theta, 0.0, speed);
  } else {
    c.dribbler = p.dribbler;
  }
  return c;
}

SkillCommand kick_ball(const Robot& r, const Vec2& ball, const Vec2& target, double speed, KickType type,
                       const std::vector<Obstacle>& obstacles, const SkillParams& p) {
  SkillCommand c;
  double h = aim_heading(ball, target);
  const double elevation = type == KickType::kChip ? p.chip_elevation : 0.0;
  if (p.turn_with_ball && ball_on_dribbler(r, ball)) {
    // Received: turn on the spot keeping the ball, fire once aimed.
    double err = wrap_angle(h - r.theta);
    c.motion.vel = Vec2::Zero();
    c.motion.angular = std::clamp(p.angular_gain * 1.5 * err, -p.turn_rate, p.turn_rate);
    c.dribbler = 1.0;
    if (std::abs(err) <= p.aim_tolerance) {
      c.kick = type;
      c.kick_speed = kicker_speed_for(r.vel, r.theta, elevation, speed);
    }
    return c;
  }
  Vec2 back = unit(h + kPi);
  Vec2 approach = ball + back * p.approach;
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
      // The ball leaves with the robot's velocity added: command the difference.
      c.kick_speed = kicker_speed_for(r.vel, r.theta, elevation, speed);
    }
    return c;
  }
  // Otherwise go round to the approach point (the ball itself is an obstacle on the way).
  std::vector<Obstacle> obs = obstacles;
  obs.push_back({ball, 0.05});
  c.motion = move_to(r, approach, h, obs, p);
  return c;
}

}  // namespace sslkit::plan
