#include "sim/controllers.hpp"

#include <algorithm>
#include <cmath>
#include <memory>

namespace sslkit::sim {

namespace {

constexpr double kStopSpeed = 1.5;  // [m/s] rules: speed limit during STOP (we stay below)

bool stopped_phase(const RefereeModel& ref) {
  RefPhase p = ref.phase();
  return p == RefPhase::kStop || p == RefPhase::kStopAfterPlacement || p == RefPhase::kPlacement ||
         p == RefPhase::kEnded || p == RefPhase::kIdle;
}

// A point at least `dist` from the ball (moved radially away if closer).
Vec2 keep_off(const Vec2& p, const Vec2& ball, double dist) {
  Vec2 d = p - ball;
  double n = d.norm();
  if (n >= dist) return p;
  if (n < 1e-6) d = Vec2(-1, 0), n = 1;
  return ball + d * (dist / n);
}

Vec2 clamp_field(const Field& f, const Vec2& p, double margin = 0.1) {
  return {std::clamp(p.x(), -f.half_length() + margin, f.half_length() - margin),
          std::clamp(p.y(), -f.half_width() + margin, f.half_width() - margin)};
}

}  // namespace

SimCommand move_to(const SimRobot& r, const Vec2& target, double orientation, double max_speed) {
  const RobotSpec& s = *r.spec;
  Vec2 d = target - r.pos;
  double dist = d.norm();
  // Square-root profile: the speed from which the robot can still brake to rest in `dist`.
  double v = std::min({s.vel_max, max_speed, std::sqrt(2 * 0.8 * s.brake * dist), 4.0 * dist});
  Vec2 vel = dist > 2e-3 ? Vec2(d * (v / dist)) : Vec2(0, 0);  // 2 mm: arrived
  double err = wrap_angle(orientation - r.orientation);
  // Dead band: a robot within 3 mrad of its heading stops turning (saves work, no jitter).
  double w = std::abs(err) < 0.003 ? 0.0 : std::clamp(6.0 * err, -s.vel_angular_max * 0.5, s.vel_angular_max * 0.5);
  return SimCommand::global(vel, w);
}

SimCommand kick_towards(const SimRobot& r, const Vec2& ball, const Vec2& aim, double speed, double elevation) {
  const RobotSpec& s = *r.spec;
  Vec2 dir = aim - ball;
  double n = dir.norm();
  dir = n > 1e-6 ? Vec2(dir / n) : Vec2(1, 0);
  double heading = angle_of(dir);
  Vec2 behind = ball - dir * (s.center_to_dribbler + 0.0215 + 0.12);
  Vec2 rel = r.pos - ball;
  double along = rel.dot(dir);  // negative: behind the ball
  double lateral = std::abs(rel.x() * dir.y() - rel.y() * dir.x());
  bool aligned = along < -0.05 && lateral < 0.03 && std::abs(wrap_angle(heading - r.orientation)) < 0.06;
  if (!aligned) {
    // Go around the ball, not through it.
    Vec2 target = behind;
    if (along > -0.1 && (r.pos - ball).norm() < 0.3) target = ball - dir * 0.25 + Vec2(-dir.y(), dir.x()) * 0.25;
    return move_to(r, target, heading);
  }
  // Approach slowly along the line with the kicker armed.
  SimCommand c = move_to(r, ball + dir * 0.05, heading, 1.0);
  c.kick_speed = speed;
  c.kick_angle = elevation;
  return c;
}

double lane_clearance(const World& w, const Vec2& a, const Vec2& b, TeamColor team) {
  double best = kInf;
  for (const SimRobot& r : w.robots()) {
    if (!r.present || r.team != team) continue;
    best = std::min(best, dist_to_segment(r.pos, a, b));
  }
  return best;
}

// ---------------------------------------------------------------- attacker

namespace {

struct AttackerState {
  AttackOptions opt;
  int receiver = -1;     // robot index chosen for a pass
  Vec2 aim = Vec2::Zero();
  double elevation = 0;
  bool decided = false;
  double last_fk_t = -1;
};

void attack(AttackerState& st, const World& w, const RefereeModel& ref, TeamColor team, TeamCommands& out) {
  const Field& f = w.field();
  const SimBall& ball = w.ball();
  const Vec2 b = ball.pos.head<2>();
  const TeamColor opp = opponent(team);
  const int goal_side = -ref.own_goal_side(team);  // the goal we attack
  const Vec2 goal = f.goal_center(goal_side);
  if (ref.free_kick_time() != st.last_fk_t) {
    st.decided = false;
    st.receiver = -1;
    st.last_fk_t = ref.free_kick_time();
  }
  // Our robots, the one nearest to the ball first.
  std::array<int, kMaxRobotsPerTeam> mine{};
  int n = 0;
  for (int i = 0; i < static_cast<int>(w.robots().size()); ++i)
    if (w.robot(i).present && w.robot(i).team == team && n < kMaxRobotsPerTeam) mine[n++] = i;
  if (n == 0) return;
  std::sort(mine.begin(), mine.begin() + n, [&](int a, int c) {
    return (w.robot(a).pos - b).squaredNorm() < (w.robot(c).pos - b).squaredNorm();
  });
  const bool is_free_kick_team = ref.config().kicking_team == team;
  // Support spots: spread over the attacking half.
  auto spot = [&](int k) {
    double x = goal_side * (f.half_length() * (0.25 + 0.2 * (k % 3)));
    double y = ((k % 2) ? 1 : -1) * f.half_width() * (0.25 + 0.25 * ((k / 2) % 2));
    return clamp_field(f, Vec2(x, y), 0.3);
  };

  if (stopped_phase(ref)) {
    for (int k = 0; k < n; ++k) {
      const SimRobot& r = w.robot(mine[k]);
      if (ref.phase() == RefPhase::kPlacement && is_free_kick_team && k == 0) {
        // Ball placement: fetch the ball with the dribbler, carry it, let go, back off.
        Vec2 tgt = ref.config().placement_target;
        double heading = angle_of(tgt - b);
        if (ball.held_by == mine[k]) {
          Vec2 hold = tgt - unit(r.orientation) * (r.spec->center_to_dribbler + f.ball_radius);
          SimCommand c = move_to(r, hold, r.orientation, 1.0);
          c.dribbler = (b - tgt).norm() > 0.03 ? 1.0 : 0.0;
          out.set(r.id, c);
        } else if ((b - tgt).norm() < 0.05 && ball.vel.norm() < 0.1) {
          out.set(r.id, move_to(r, b + (r.pos - b).normalized() * 0.35, r.orientation));
        } else {
          Vec2 behind = b - unit(heading) * 0.2;
          if ((r.pos - behind).norm() > 0.05 && (r.pos - b).norm() > 0.16) {
            out.set(r.id, move_to(r, behind, heading));
          } else {
            SimCommand c = move_to(r, b, heading, 0.5);
            c.dribbler = 1.0;
            out.set(r.id, c);
          }
        }
        continue;
      }
      Vec2 target = k == 0 && is_free_kick_team ? b - (goal - b).normalized() * 0.65 : spot(k);
      target = keep_off(target, b, 0.65);
      out.set(r.id, move_to(r, target, angle_of(goal - target), kStopSpeed));
    }
    return;
  }

  // Free kick / running: the nearest robot plays the ball, the others support.
  if (is_free_kick_team && !st.decided) {
    st.decided = true;
    // Shoot if a lane to either goal corner is clear, else pass to the most open mate.
    double best = -1;
    for (double yo : {-0.35, 0.0, 0.35}) {
      Vec2 aim = goal + Vec2(0, yo * f.goal_width);
      double c = lane_clearance(w, b, aim, opp);
      if (c > best) best = c, st.aim = aim;
    }
    st.elevation = 0;
    st.receiver = -1;
    if (best < st.opt.shoot_clearance) {
      double best_pass = -1;
      for (int k = 1; k < n; ++k) {
        Vec2 p = w.robot(mine[k]).pos;
        double c = lane_clearance(w, b, p, opp);
        if (c > best_pass) best_pass = c, st.receiver = mine[k];
      }
      if (st.receiver >= 0 && best_pass < 0.2 && st.opt.allow_chip) st.elevation = kPi / 4;
      if (st.receiver >= 0) st.aim = w.robot(st.receiver).pos;
    }
  }
  bool ball_moving = ball.vel.head<2>().norm() > 0.5 && ball.held_by < 0;
  for (int k = 0; k < n; ++k) {
    const SimRobot& r = w.robot(mine[k]);
    if (mine[k] == st.receiver && ball_moving) {
      // Receive: stand on the ball's path facing it, dribbler on.
      Vec2 dir = ball.vel.head<2>().normalized();
      Vec2 rel = r.pos - b;
      Vec2 on_path = b + dir * std::max(0.0, rel.dot(dir));
      SimCommand c = move_to(r, on_path, angle_of(-dir));
      c.dribbler = 1.0;
      out.set(r.id, c);
      continue;
    }
    if (k == 0 && (ref.ball_in_play() || is_free_kick_team)) {
      if (ball_moving && ref.kicker() == mine[k]) {
        out.set(r.id, move_to(r, r.pos, r.orientation));  // the kicker must not touch it again
        continue;
      }
      bool is_receiver_with_ball = ball.held_by == mine[k] || (ref.kicker() >= 0 && ref.kicker() != mine[k]);
      Vec2 aim = is_receiver_with_ball ? goal : st.aim;
      double speed = (st.receiver >= 0 && !is_receiver_with_ball) ? st.opt.pass_speed : st.opt.shot_speed;
      double elev = is_receiver_with_ball ? 0 : st.elevation;
      if (ball.held_by == mine[k]) {
        // Got the pass: turn to goal, then shoot.
        SimCommand c = move_to(r, r.pos, angle_of(goal - r.pos));
        c.dribbler = 1.0;
        if (std::abs(wrap_angle(angle_of(goal - r.pos) - r.orientation)) < 0.05) c.kick_speed = st.opt.shot_speed;
        out.set(r.id, c);
      } else {
        out.set(r.id, kick_towards(r, b, aim, speed, elev));
      }
      continue;
    }
    out.set(r.id, move_to(r, mine[k] == st.receiver ? r.pos : spot(k), angle_of(b - r.pos)));
  }
}

// ---------------------------------------------------------------- defender

struct DefenderState {
  DefenceOptions opt;
};

void defend(DefenderState& st, const World& w, const RefereeModel& ref, TeamColor team, TeamCommands& out) {
  const Field& f = w.field();
  const SimBall& ball = w.ball();
  const Vec2 b = ball.pos.head<2>();
  const int own = ref.own_goal_side(team);
  const Vec2 goal = f.goal_center(own);
  std::array<int, kMaxRobotsPerTeam> mine{};
  int n = 0;
  for (int i = 0; i < static_cast<int>(w.robots().size()); ++i)
    if (w.robot(i).present && w.robot(i).team == team && n < kMaxRobotsPerTeam) mine[n++] = i;
  if (n == 0) return;
  std::array<int, kMaxRobotsPerTeam> theirs{};
  int m = 0;
  for (int i = 0; i < static_cast<int>(w.robots().size()); ++i)
    if (w.robot(i).present && w.robot(i).team != team && m < kMaxRobotsPerTeam) theirs[m++] = i;
  // Attackers nearest to our goal are marked first.
  std::sort(theirs.begin(), theirs.begin() + m, [&](int a, int c) {
    return (w.robot(a).pos - goal).squaredNorm() < (w.robot(c).pos - goal).squaredNorm();
  });
  const bool stopped = stopped_phase(ref);
  const bool chasing = ref.ball_in_play() && w.time() - ref.in_play_time() > st.opt.chase_delay;
  const double keep = stopped || !ref.ball_in_play() ? 0.5 + 0.09 + 0.05 : 0.0;
  Vec2 to_goal = (goal - b);
  double dg = to_goal.norm();
  Vec2 dir = dg > 1e-6 ? Vec2(to_goal / dg) : Vec2(own, 0);
  // Chaser: the robot nearest to where the ball will be in 0.3 s.
  Vec2 ahead = ball.held_by >= 0 ? b : w.trajectory().pos_at(w.time() + 0.3 - w.trajectory_start());
  int chaser = -1;
  if (chasing) {
    double best = kInf;
    for (int k = 1; k < n; ++k) {
      double d = (w.robot(mine[k]).pos - ahead).squaredNorm();
      if (d < best) best = d, chaser = mine[k];
    }
  }
  int marker = 0;
  for (int k = 0; k < n; ++k) {
    const SimRobot& r = w.robot(mine[k]);
    Vec2 target;
    double face = angle_of(b - r.pos);
    if (k == 0) {
      // Goalie: on the ball-goal line just in front of the goal.
      target = goal - Vec2(own * 0.15, 0) + Vec2(0, std::clamp(b.y() * 0.3, -f.goal_width / 2, f.goal_width / 2));
    } else if (mine[k] == chaser) {
      SimCommand c = move_to(r, ahead, face);
      c.dribbler = 1.0;
      out.set(r.id, c);
      continue;
    } else if (k == 1) {
      target = b + dir * std::max(st.opt.blocker_distance, keep);  // ball blocker
    } else if (k <= 3 || !st.opt.mark || marker >= m) {
      // Wall at the defence area, left and right of the ball-goal line.
      double side = (k % 2) ? 1.0 : -1.0;
      Vec2 front = goal - Vec2(own * (f.penalty_area_depth + 0.2), 0);
      target = front + Vec2(0, side * 0.25) + Vec2(0, std::clamp(b.y() * 0.25, -0.5, 0.5));
    } else {
      // Man marking: goal side of an attacker.
      const SimRobot& a = w.robot(theirs[marker++]);
      Vec2 g = (goal - a.pos);
      target = a.pos + g.normalized() * 0.35;
    }
    if (keep > 0) target = keep_off(target, b, keep);
    target = clamp_field(f, target, 0.05);
    out.set(r.id, move_to(r, target, face, stopped ? kStopSpeed : 1e9));
  }
}

}  // namespace

Controller make_attacker(AttackOptions opt) {
  auto st = std::make_shared<AttackerState>();
  st->opt = opt;
  return [st](const World& w, const RefereeModel& ref, TeamColor team, TeamCommands& out) {
    attack(*st, w, ref, team, out);
  };
}

Controller make_defender(DefenceOptions opt) {
  auto st = std::make_shared<DefenderState>();
  st->opt = opt;
  return [st](const World& w, const RefereeModel& ref, TeamColor team, TeamCommands& out) {
    defend(*st, w, ref, team, out);
  };
}

Controller make_idle() {
  return [](const World& w, const RefereeModel&, TeamColor team, TeamCommands& out) {
    for (const SimRobot& r : w.robots())
      if (r.present && r.team == team) out.set(r.id, SimCommand::stop());
  };
}

}  // namespace sslkit::sim
