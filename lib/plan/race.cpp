#include "plan/race.hpp"

#include <algorithm>
#include <cmath>

namespace sslkit::plan {
namespace {

double sigmoid(double x) { return 1.0 / (1.0 + std::exp(-x)); }
double phi(double x) { return 0.5 * std::erfc(-x / std::sqrt(2.0)); }

// A fast lower-bound-like time for a robot at rest to cover `dist` (passing through), plus its
// delay: used to skip opponents that cannot be near the race before calling lib/model.
double quick_time(double dist, const MotionLimits& l) {
  double d_acc = l.vel * l.vel / (2 * l.acc);
  double t = dist <= d_acc ? std::sqrt(2 * dist / l.acc) : (dist - d_acc) / l.vel + l.vel / l.acc;
  return l.reaction_delay + t;
}

struct Sample {
  Vec2 p;
  double t;  // ball time
  double d;  // along the path
};

// Ball points (touchable only) between 0 and `len` along the kick, and the trajectory.
int sample_path(const BallTrajectory& traj, const Kick& k, double len, int n, std::array<Sample, 32>& out) {
  n = std::clamp(n, 1, 32);
  Vec2 dir = (k.target - k.from).normalized();
  int m = 0;
  for (int i = 0; i < n; ++i) {
    double d = len * (i + 0.5) / n;
    double t = traj.time_at_distance(d);
    if (!std::isfinite(t)) break;
    if (!traj.touchable_at(t)) continue;  // a chip in the air cannot be cut
    out[static_cast<std::size_t>(m++)] = {k.from + dir * d, t, d};
  }
  return m;
}

BallTrajectory make_traj(const Kick& k, const RaceParams& p) {
  double h = k.heading();
  if (k.chip) return BallTrajectory(ChipBall(k.from, chip_velocity(k.speed, p.chip_elevation, h), p.ball));
  return BallTrajectory(FlatBall::kicked(k.from, k.speed * unit(h), p.ball));
}

// The opponents' part of the race along the samples; fills p_intercept in path order and
// returns the probability that nobody cut the ball.
double opponents_race(const FkState& s, const std::array<Sample, 32>& smp, int m, const RaceParams& p,
                      RaceResult& r, int goalie, double goalie_bonus, const BallTrajectory& traj, const Kick& k,
                      double len) {
  const Vec2 dir = (k.target - k.from).normalized();
  const double block = p.reach + 0.0215;  // robot hull + ball radius: the ball hits the robot
  r.n = s.n_theirs;
  std::array<double, kMaxRobots> p_cut{}, along{};
  for (int j = 0; j < s.n_theirs; ++j) {
    const Robot& o = s.theirs[static_cast<std::size_t>(j)];
    double best = -1e9, best_d = 0;
    int best_i = -1;
    // cut_margin: the time an opponent needs beyond reaching the path to take the ball.
    double bonus = ((j == goalie) ? goalie_bonus : 0.0) - p.cut_margin;
    for (int i = 0; i < m; ++i) {
      double dist = std::max(0.0, (smp[static_cast<std::size_t>(i)].p - o.pos).norm() - p.reach);
      double slack = smp[static_cast<std::size_t>(i)].t - quick_time(dist, p.opp) + bonus;
      if (slack > best) best = slack, best_i = i, best_d = smp[static_cast<std::size_t>(i)].d;
    }
    // A robot whose hull is on the path blocks the ball wherever the ball is low enough there.
    double along_o = (o.pos - k.from).dot(dir);
    if (along_o > 0 && along_o < len && std::abs((o.pos - k.from).dot(Vec2(-dir.y(), dir.x()))) <= block) {
      double tb = traj.time_at_distance(along_o);
      if (std::isfinite(tb) && traj.touchable_at(tb)) {
        best = 1.0;  // certain: well above any slack scale
        best_i = 0;
        best_d = along_o;
        r.where[static_cast<std::size_t>(j)] = k.from + dir * along_o;
        r.when[static_cast<std::size_t>(j)] = tb;
        r.best_slack = std::max(r.best_slack, best);
        p_cut[static_cast<std::size_t>(j)] = sigmoid(best / p.slack_scale);
        along[static_cast<std::size_t>(j)] = best_d;
        continue;
      }
    }
    if (best_i >= 0 && best > -4 * p.slack_scale - 0.3 && o.vel.squaredNorm() > 0.04) {
      // A moving robot close enough to matter: lib/model's bang-bang time with its velocity.
      // (From rest, quick_time is that same time: accelerate along the line, pass through.)
      const Sample& q = smp[static_cast<std::size_t>(best_i)];
      Vec2 to = q.p - o.pos;
      double dn = to.norm();
      Vec2 aim = dn > p.reach ? Vec2(q.p - to / dn * p.reach) : o.pos;
      best = q.t - time_to_reach(o.pos, o.vel, aim, p.opp) + bonus;
      r.where[static_cast<std::size_t>(j)] = q.p;
      r.when[static_cast<std::size_t>(j)] = q.t;
    }
    r.best_slack = std::max(r.best_slack, best);
    p_cut[static_cast<std::size_t>(j)] = best_i >= 0 ? sigmoid(best / p.slack_scale) : 0.0;
    along[static_cast<std::size_t>(j)] = best_d;
  }
  // Earlier cuts win: order by distance along the path (insertion sort, n <= 11).
  std::array<int, kMaxRobots> ord{};
  for (int j = 0; j < s.n_theirs; ++j) ord[static_cast<std::size_t>(j)] = j;
  std::sort(ord.begin(), ord.begin() + s.n_theirs, [&](int a, int b) {
    return along[static_cast<std::size_t>(a)] < along[static_cast<std::size_t>(b)] ||
           (along[static_cast<std::size_t>(a)] == along[static_cast<std::size_t>(b)] && a < b);
  });
  double clear = 1.0;
  for (int oi = 0; oi < s.n_theirs; ++oi) {
    auto j = static_cast<std::size_t>(ord[static_cast<std::size_t>(oi)]);
    r.p_intercept[j] = clear * p_cut[j];
    r.p_intercepted += r.p_intercept[j];
    clear *= 1 - p_cut[j];
  }
  return clear;
}

}  // namespace

double flat_speed_for(double dist, double arrive_speed, double max_speed, const BallParams& prm) {
  // Closed-form inverse of the two-phase model (lib/model's FlatBall): sliding at |acc_slide|
  // until k_switch * v0, then rolling at |acc_roll|.
  const double as = std::abs(prm.acc_slide), ar = std::abs(prm.acc_roll), k = prm.k_switch;
  dist = std::max(0.0, dist);
  arrive_speed = std::max(0.0, arrive_speed);
  // Arrival while rolling: d = v0^2 [(1 - k^2) / (2 as) + k^2 / (2 ar)] - va^2 / (2 ar).
  double v0 = std::sqrt((dist + arrive_speed * arrive_speed / (2 * ar)) / ((1 - k * k) / (2 * as) + k * k / (2 * ar)));
  // Arrival still sliding: d = (v0^2 - va^2) / (2 as).
  if (arrive_speed > k * v0) v0 = std::sqrt(arrive_speed * arrive_speed + 2 * as * dist);
  return std::min(v0, max_speed);
}

double chip_speed_for(double dist, double elevation) {
  return std::sqrt(std::max(0.0, dist) * kGravity / std::sin(2 * elevation));
}

RaceResult pass_race(const FkState& s, const Kick& k, int receiver, const RaceParams& p, const Field& f) {
  RaceResult r;
  BallTrajectory traj = make_traj(k, p);
  double len = (k.target - k.from).norm();
  double t_at = traj.time_at_distance(len);
  Vec2 q = k.target;
  if (!std::isfinite(t_at)) {  // stops short: the receiver has to come to where it stops
    q = traj.stop_pos();
    t_at = traj.stop_time();
    len = (q - k.from).norm();
  }
  r.t_arrival = t_at;
  r.arrival = q;
  std::array<Sample, 32> smp;
  int m = sample_path(traj, k, len, p.samples, smp);
  double clear = opponents_race(s, smp, m, p, r, -1, 0, traj, k, len);
  const Robot& rc = s.ours[static_cast<std::size_t>(receiver)];
  Vec2 to = q - rc.pos;
  double dn = to.norm();
  Vec2 aim = dn > p.reach ? Vec2(q - to / dn * p.reach) : rc.pos;
  double t_recv = rc.vel.squaredNorm() > 0.04 ? time_to_reach(rc.pos, rc.vel, aim, p.own)
                                               : quick_time((aim - rc.pos).norm(), p.own);
  r.receiver_slack = t_at - t_recv;
  // A chip must also be low enough when it reaches the receiver.
  double p_recv = traj.touchable_at(t_at) ? sigmoid((r.receiver_slack + p.receive_margin) / p.slack_scale) : p.chip_hop_receive;
  if (k.chip) p_recv *= p.chip_receive;
  r.p_success = clear * p_recv;
  double rest = clear * (1 - p_recv);
  if (f.in_field(traj.stop_pos())) r.p_loose = rest;
  else r.p_out = rest;
  return r;
}

RaceResult shot_race(const FkState& s, const Kick& k, const RaceParams& p, const Field& f) {
  RaceResult r;
  BallTrajectory traj = make_traj(k, p);
  double gx = f.half_length();
  Vec2 dir = (k.target - k.from);
  if (dir.x() <= 1e-6) {  // not towards the goal line at all
    r.p_out = 1;
    return r;
  }
  dir.normalize();
  double len = (gx - k.from.x()) / dir.x();
  double t_at = traj.time_at_distance(len);
  r.arrival = k.from + dir * len;
  if (!std::isfinite(t_at)) {  // stops before the goal line: the keeper picks it up
    r.t_arrival = traj.stop_time();
    r.p_loose = 1;
    return r;
  }
  r.t_arrival = t_at;
  // A chip that is still above the goal height (or above 0.15 m: invalid goal) is no goal.
  bool low = traj.touchable_at(t_at);
  std::array<Sample, 32> smp;
  int m = sample_path(traj, k, len, p.samples, smp);
  double clear = opponents_race(s, smp, m, p, r, s.goalie_theirs, p.goalie_bonus, traj, k, len);
  // Kick noise: the chance the ball passes between the posts.
  double h = k.heading();
  Vec2 post_hi(gx, f.goal_width / 2 - f.ball_radius), post_lo(gx, -f.goal_width / 2 + f.ball_radius);
  double a_hi = wrap_angle(angle_of(post_hi - k.from) - h), a_lo = wrap_angle(angle_of(post_lo - k.from) - h);
  double on_target = std::max(0.0, phi(a_hi / p.shot_sigma) - phi(a_lo / p.shot_sigma));
  if (!low) on_target = 0;
  r.p_success = clear * on_target;
  r.p_out = clear * (1 - on_target);
  return r;
}

double best_shot_probability(const FkState& s, const Vec2& from, double speed, int targets,
                             const RaceParams& p, const Field& f) {
  double best = 0;
  targets = std::max(1, targets);
  for (int i = 0; i < targets; ++i) {
    double frac = targets == 1 ? 0.5 : (i + 0.5) / targets;
    double y = (frac - 0.5) * (f.goal_width - 4 * f.ball_radius);
    Kick k{from, Vec2(f.half_length(), y), speed, false};
    best = std::max(best, shot_race(s, k, p, f).p_success);
  }
  return best;
}

}  // namespace sslkit::plan
