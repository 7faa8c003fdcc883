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

// Insertion sort of the first n entries (n <= 11: faster than std::sort, and no heap path).
template <class Less>
void sort_small(std::array<int, kMaxRobots>& a, int n, Less less) {
  n = std::clamp(n, 0, kMaxRobots);
  for (int i = 1; i < n; ++i) {
    int v = a[static_cast<std::size_t>(i)], k = i;
    for (; k > 0 && less(v, a[static_cast<std::size_t>(k - 1)]); --k) a[static_cast<std::size_t>(k)] = a[static_cast<std::size_t>(k - 1)];
    a[static_cast<std::size_t>(k)] = v;
  }
}

BallTrajectory make_traj(const Kick& k, const RaceParams& p) {
  double h = k.heading();
  if (k.chip) return BallTrajectory(ChipBall(k.from, chip_velocity(k.speed, p.chip_elevation, h), p.ball));
  return BallTrajectory(FlatBall::kicked(k.from, k.speed * unit(h), p.ball));
}

// The opponents' part of the race along the samples; fills p_intercept in path order and
// returns the probability that nobody cut the ball. Who races (RaceParams::chase): the
// `chasers` opponents with the best free slack (goalie excluded) anywhere on the path; the
// goalie too on shots (with goalie_bonus); everyone else only within hold_radius of where it
// stands. A hull on the path blocks whoever it belongs to.
double opponents_race(const FkState& s, const std::array<Sample, 32>& smp, int m, const RaceParams& p,
                      RaceResult& r, bool shot, const BallTrajectory& traj, const Kick& k, double len) {
  const Vec2 dir = (k.target - k.from).normalized();
  const Vec2 nrm(-dir.y(), dir.x());
  const double block = p.reach + 0.0215;  // robot hull + ball radius: the ball hits the robot
  const double hold_reach = std::max(0.0, p.chase.hold_radius) + p.reach;
  const int goalie = s.goalie_theirs;
  const int n = s.n_theirs;
  r.n = n;
  // Per opponent: its best slack chasing freely and holding, and where along the path.
  struct Cut {
    double slack = -1e9, d = 0, t = 0;
    Vec2 at = Vec2::Zero();
    bool valid = false;
  };
  std::array<Cut, kMaxRobots> chase{}, hold{};
  std::array<bool, kMaxRobots> blocks{};
  for (int j = 0; j < n; ++j) {
    const auto jj = static_cast<std::size_t>(j);
    const Robot& o = s.theirs[jj];
    // cut_margin: the time an opponent needs beyond reaching the path to take the ball.
    const double bonus = ((shot && j == goalie) ? p.goalie_bonus : 0.0) - p.cut_margin;
    const Vec2 rel = o.pos - k.from;
    const double along_o = rel.dot(dir);
    // A robot whose hull is on the path blocks the ball wherever the ball is low enough there.
    if (along_o > 0 && along_o < len && std::abs(rel.dot(nrm)) <= block) {
      double tb = traj.time_at_distance(along_o);
      if (std::isfinite(tb) && traj.touchable_at(tb)) {
        blocks[jj] = true;
        chase[jj] = hold[jj] = {1.0, along_o, tb, k.from + dir * along_o, true};  // 1 s: certain
        continue;
      }
    }
    Cut& c = chase[jj];
    Cut& h = hold[jj];
    int best_i = -1;
    for (int i = 0; i < m; ++i) {
      const Sample& q = smp[static_cast<std::size_t>(i)];
      double gap = (q.p - o.pos).norm();
      double slack = q.t - quick_time(std::max(0.0, gap - p.reach), p.opp) + bonus;
      if (slack > c.slack) c = {slack, q.d, q.t, q.p, true}, best_i = i;
      if (gap <= hold_reach && slack > h.slack) h = {slack, q.d, q.t, q.p, true};
    }
    // Holding: the path's closest point to the robot (samples are too sparse for a small radius).
    const double along_c = std::clamp(along_o, 0.0, len);
    const Vec2 at = k.from + dir * along_c;
    const double gap = (at - o.pos).norm();
    if (gap <= hold_reach) {
      double tb = traj.time_at_distance(along_c);
      if (std::isfinite(tb) && traj.touchable_at(tb)) {
        double slack = tb - quick_time(std::max(0.0, gap - p.reach), p.opp) + bonus;
        if (slack > h.slack) h = {slack, along_c, tb, at, true};
      }
    }
    if (best_i >= 0 && c.slack > -4 * p.slack_scale - 0.3 && o.vel.squaredNorm() > 0.04) {
      // A moving robot close enough to matter: lib/model's bang-bang time with its velocity.
      // (From rest, quick_time is that same time: accelerate along the line, pass through.)
      const Sample& q = smp[static_cast<std::size_t>(best_i)];
      Vec2 to = q.p - o.pos;
      double dn = to.norm();
      Vec2 aim = dn > p.reach ? Vec2(q.p - to / dn * p.reach) : o.pos;
      c.slack = q.t - time_to_reach(o.pos, o.vel, aim, p.opp) + bonus;
    }
    // Chasing reaches at least what holding does (the samples may step over the closest point).
    if (h.valid && h.slack > c.slack) c = h;
  }
  // The chasers: best free slack first (ties by index); the goalie is never one of them.
  std::array<int, kMaxRobots> ord{};
  int n_elig = 0;
  for (int j = 0; j < n; ++j)
    if (j != goalie) ord[static_cast<std::size_t>(n_elig++)] = j;
  sort_small(ord, n_elig, [&](int a, int b) {
    double sa = chase[static_cast<std::size_t>(a)].slack, sb = chase[static_cast<std::size_t>(b)].slack;
    return sa > sb || (sa == sb && a < b);
  });
  std::array<bool, kMaxRobots> chases{};
  const int n_chase = p.chase.count(n_elig);
  for (int i = 0; i < n_chase; ++i) chases[static_cast<std::size_t>(ord[static_cast<std::size_t>(i)])] = true;
  // The goalie covers the goal on shots; with chasers < 0 (everyone) it races for passes too.
  if ((shot || p.chase.chasers < 0) && goalie >= 0 && goalie < n) chases[static_cast<std::size_t>(goalie)] = true;

  std::array<double, kMaxRobots> p_cut{}, along{};
  for (int j = 0; j < n; ++j) {
    const auto jj = static_cast<std::size_t>(j);
    const Cut& c = chases[jj] || blocks[jj] ? chase[jj] : hold[jj];
    r.best_slack = std::max(r.best_slack, c.slack);
    p_cut[jj] = c.valid ? sigmoid(c.slack / p.slack_scale) : 0.0;
    along[jj] = c.d;
    r.where[jj] = c.at;
    r.when[jj] = c.t;
  }
  // Earlier cuts win: order by distance along the path (n <= 11).
  for (int j = 0; j < n; ++j) ord[static_cast<std::size_t>(j)] = j;
  sort_small(ord, n, [&](int a, int b) {
    return along[static_cast<std::size_t>(a)] < along[static_cast<std::size_t>(b)] ||
           (along[static_cast<std::size_t>(a)] == along[static_cast<std::size_t>(b)] && a < b);
  });
  double clear = 1.0;
  for (int oi = 0; oi < n; ++oi) {
    auto j = static_cast<std::size_t>(ord[static_cast<std::size_t>(oi)]);
    r.p_intercept[j] = clear * p_cut[j];
    r.p_intercepted += r.p_intercept[j];
    clear *= 1 - p_cut[j];
  }
  return clear;
}

}  // namespace

int ChaseRule::chasers_of(const std::string& chase) {
  if (chase == "ball") return 2;
  if (chase == "receiver") return 1;
  if (chase == "hold") return 0;
  return -1;
}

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
  double clear = opponents_race(s, smp, m, p, r, false, traj, k, len);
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
  double clear = opponents_race(s, smp, m, p, r, true, traj, k, len);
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
