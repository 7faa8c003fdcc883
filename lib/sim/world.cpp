#include "sim/world.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>

#include "core/error.hpp"
#if SSLKIT_SIM_AVX2
#include <immintrin.h>
#endif
#include "sslkit.pb.h"

namespace sslkit::sim {

const char* team_name(TeamColor t) { return t == TeamColor::kBlue ? "blue" : "yellow"; }

const char* event_name(EventType e) {
  switch (e) {
    case EventType::kKick: return "kick";
    case EventType::kTouch: return "touch";
    case EventType::kCapture: return "capture";
    case EventType::kRelease: return "release";
    case EventType::kWallBounce: return "wall_bounce";
    case EventType::kGoal: return "goal";
    case EventType::kBallOut: return "ball_out";
    case EventType::kRobotCollision: return "robot_collision";
  }
  return "?";
}

double RobotSpec::front_half_width() const {
  double c = std::min(center_to_dribbler, radius);
  return std::sqrt(std::max(0.0, radius * radius - c * c));
}

Vec2 SimRobot::ball_hold_point(double ball_radius) const {
  return pos + heading() * (spec->center_to_dribbler + ball_radius);
}

namespace {

// Local frame of a robot: x forward, y left.
inline Vec2 to_local(const SimRobot& r, const Vec2& d) {
  return {d.x() * r.cos_o + d.y() * r.sin_o, -d.x() * r.sin_o + d.y() * r.cos_o};
}
inline Vec2 to_global(const SimRobot& r, const Vec2& l) {
  return {l.x() * r.cos_o - l.y() * r.sin_o, l.x() * r.sin_o + l.y() * r.cos_o};
}

// At rest and told to stay: nothing to step. Most robots turn or move, so those
// fields come first (the test stops at the first non-zero).
inline bool at_rest(const SimRobot& r) {
  return r.vel_angular == 0 && r.vel.x() == 0 && r.vel.y() == 0 && r.cmd.vel_angular == 0 &&
         r.cmd.vel.x() == 0 && r.cmd.vel.y() == 0;
}

// [m] robot pairs further apart than this (plus their radii) along x are not measured.
constexpr double kGapHorizon = 0.5;
// [m] robot pairs with a gap below this are checked at every step, the rest less often.
constexpr double kNearGap = 0.03;
// [m/s] A ball moving away from a robot's front faster than this is leaving it (kicked or
// pushed off) and cannot be captured by that robot's dribbler.
constexpr double kSeparatingSpeed = 0.05;

struct Segment {
  Vec2 a, b;
};

// Closest point on segment a-b to p.
inline Vec2 closest_on(const Segment& s, const Vec2& p) {
  Vec2 ab = s.b - s.a;
  double len2 = ab.squaredNorm();
  double t = len2 > 0 ? std::clamp((p - s.a).dot(ab) / len2, 0.0, 1.0) : 0.0;
  return s.a + t * ab;
}

}  // namespace

World::World(WorldConfig cfg) : cfg_(std::move(cfg)), t_(cfg_.start_time) {
  if (!(cfg_.dt > 0) || cfg_.dt > 0.1) throw UsageError("physics step must be in (0, 0.1] s");
  for (auto& team : index_) team.fill(-1);
  robots_.reserve(2 * kMaxRobotsPerTeam);
  sorted_.reserve(2 * kMaxRobotsPerTeam);
  near_.reserve(64);
  events_.reserve(64);
  max_radius_ = std::max(cfg_.robot_blue.radius, cfg_.robot_yellow.radius);
  max_speed_ = std::max(cfg_.robot_blue.vel_max, cfg_.robot_yellow.vel_max);
  traj_t0_ = t_;
#if SSLKIT_SIM_AVX2
  __builtin_cpu_init();  // may run before main (static worlds)
  use_avx2_ = cfg_.vector_robots && __builtin_cpu_supports("avx2");
#endif
  const Field& f = field();
  for (TeamColor team : {TeamColor::kBlue, TeamColor::kYellow}) {
    const RobotSpec& s = spec_of(team);
    MotionConsts& m = motion_[static_cast<int>(team)];
    m.vmax = s.vel_max;
    m.vmax2 = s.vel_max * s.vel_max;
    m.acc_dt = s.acc * cfg_.dt;
    m.brake_dt = s.brake * cfg_.dt;
    m.wmax = s.vel_angular_max;
    m.accw_dt = s.acc_angular * cfg_.dt;
    m.xw = f.half_length() + f.boundary_width_goal_line - s.radius;
    m.yw = f.half_width() + f.boundary_width - s.radius;
  }
  for (int pattern = 0; pattern < 16; ++pattern)
    for (int l = 0; l < 4; ++l) {
      const MotionConsts& m = motion_[(pattern >> l) & 1];
      const double v[kLimCount] = {m.vmax2, m.vmax, m.acc_dt, m.brake_dt, m.wmax, m.accw_dt, m.xw, m.yw};
      for (int k = 0; k < kLimCount; ++k) lane_limits_[pattern][k][l] = v[k];
    }
}

int World::add_robot(TeamColor team, std::uint32_t id, const Vec2& pos, double orientation) {
  if (id >= kMaxRobotsPerTeam)
    throw UsageError("robot id " + std::to_string(id) + " out of range (0.." +
                     std::to_string(kMaxRobotsPerTeam - 1) + ")");
  int& slot = index_[static_cast<int>(team)][id];
  if (slot < 0) {
    SimRobot r;
    r.team = team;
    r.id = id;
    r.spec = &spec_of(team);
    slot = static_cast<int>(robots_.size());
    robots_.push_back(r);
  }
  robots_[slot].present = true;
  teleport_robot(slot, pos, orientation);
  sorted_.clear();
  for (int i = 0; i < static_cast<int>(robots_.size()); ++i)
    if (robots_[i].present) sorted_.push_back(i);
  return slot;
}

int World::find(TeamColor team, std::uint32_t id) const {
  if (id >= kMaxRobotsPerTeam) return -1;
  return index_[static_cast<int>(team)][id];
}

void World::set_present(int index, bool present) {
  SimRobot& r = robots_[index];
  if (r.present == present) return;
  r.present = present;
  if (!present && ball_.held_by == index) {
    ball_.held_by = -1;
    r.dribbling = false;
    restart_trajectory(false);
  }
  sorted_.clear();
  for (int i = 0; i < static_cast<int>(robots_.size()); ++i)
    if (robots_[i].present) sorted_.push_back(i);
  update_armed(index);
  next_collision_check_ = 0;
}

void World::teleport_robot(int index, const Vec2& pos, double orientation, const Vec2& vel,
                           double vel_angular) {
  SimRobot& r = robots_[index];
  r.pos = pos;
  r.orientation = wrap_angle(orientation);
  r.cos_o = std::cos(r.orientation);
  r.sin_o = std::sin(r.orientation);
  r.vel = vel;
  r.vel_angular = vel_angular;
  r.cmd = SimCommand::stop();
  r.cmd_time = t_;
  update_armed(index);
  max_speed_ = std::max({max_speed_, r.spec->vel_max, vel.norm()});
  next_collision_check_ = 0;
}

void World::set_command(int index, const SimCommand& cmd) {
  robots_[index].cmd = cmd;
  robots_[index].cmd_time = t_;
  update_armed(index);
}

void World::update_armed(int index) {
  const SimRobot& r = robots_[index];
  // The same test as try_kicks(): kick_speed <= 0 is off (NaN counts as on).
  const std::uint64_t bit = std::uint64_t{1} << index;
  if (r.present && !(r.cmd.kick_speed <= 0))
    armed_ |= bit;
  else
    armed_ &= ~bit;
}

void World::teleport_ball(const Vec3& pos, const Vec3& vel, bool rolling) {
  if (ball_.held_by >= 0) robots_[ball_.held_by].dribbling = false;
  ball_.held_by = -1;
  ball_.pos = pos;
  ball_.pos.z() = std::max(0.0, pos.z());
  ball_.vel = vel;
  out_reported_ = false;
  last_touch_ = -1;
  max_z_since_touch_ = ball_.pos.z();
  restart_trajectory(!rolling);
}

void World::restart_trajectory(bool sliding, bool first_hop) {
  traj_ = BallTrajectory::from_state(ball_.pos, ball_.vel, cfg_.ball, sliding, first_hop);
  traj_t0_ = t_;
  ball_.at_rest = ball_.pos.z() <= 1e-4 && ball_.vel.squaredNorm() < 1e-12;
  if (ball_.at_rest) ball_.vel.setZero();
}

void World::emit(EventType type, int robot) {
  WorldEvent e;
  e.type = type;
  e.t = t_;
  e.robot = robot;
  if (robot >= 0) {
    e.team = robots_[robot].team;
    e.robot_id = robots_[robot].id;
  }
  e.pos = ball_.pos;
  e.vel = ball_.vel;
  events_.push_back(e);
}

void World::step() {
  events_.clear();
  const double dt = cfg_.dt;
  Vec3 before = ball_.pos;
  step_robots(dt);
  collide_robots();
  t_ += dt;
  ++steps_;
  step_ball(dt);
  try_kicks();
  ball_robot_contacts();
  ball_walls();
  check_out_of_play(before);
}

void World::step_for(double seconds) {
  auto n = static_cast<std::int64_t>(std::llround(seconds / cfg_.dt));
  for (std::int64_t i = 0; i < n; ++i) step();
}

// ---------------------------------------------------------------- robots

void World::step_robots(double dt) {
  // Robots at rest and told to stay are skipped. The others are stepped four at a
  // time in AVX2 lanes when the CPU has them (step_robots_avx2), else one by one
  // (step_robot). Both do the same IEEE operations in the same order (no FMA), so
  // the results are identical bit for bit (tests/sim compares the two paths).
#if SSLKIT_SIM_AVX2
  if (use_avx2_) {
    SimRobot* active[2 * kMaxRobotsPerTeam + 4];
    int n = 0;
    for (int i : sorted_) {
      SimRobot& r = robots_[i];
      if (!at_rest(r)) active[n++] = &r;
    }
    // Robots at rest fill the last group of four (their results are at rest again);
    // nullptr ends the list of groups.
    int end = n;
    while (end % 4) end++;
    for (int k = n; k < end; ++k) active[k] = &pad_[k - n];
    active[end] = nullptr;
    step_robots_avx2(active, dt);
    return;
  }
#endif
  for (int i : sorted_) {
    SimRobot& r = robots_[i];
    if (!at_rest(r)) step_robot(r, dt);
  }
}

void World::step_robot(SimRobot& r, double dt) {
  double vx = r.vel.x(), vy = r.vel.y(), w = r.vel_angular;
  double tx = r.cmd.vel.x(), ty = r.cmd.vel.y(), wt = r.cmd.vel_angular;
  const MotionConsts& m = motion_[static_cast<int>(r.team)];
  if (cfg_.command_timeout > 0 && t_ - r.cmd_time > cfg_.command_timeout) [[unlikely]] {
    tx = 0;
    ty = 0;
    wt = 0;
  }
  if (r.cmd.frame == SimCommand::Frame::kLocal) {
    double gx = tx * r.cos_o - ty * r.sin_o, gy = tx * r.sin_o + ty * r.cos_o;
    tx = gx;
    ty = gy;
  }
  double t2 = tx * tx + ty * ty;
  if (t2 > m.vmax2) [[unlikely]] {
    double f = m.vmax / std::sqrt(t2);
    tx *= f;
    ty *= f;
    t2 = m.vmax2;
  }
  if (tx != vx || ty != vy) {
    // Bounded acceleration (braking when the target is slower): move towards the target.
    double lim = t2 >= vx * vx + vy * vy ? m.acc_dt : m.brake_dt;
    double dx = tx - vx, dy = ty - vy, n2 = dx * dx + dy * dy;
    if (n2 <= lim * lim) {
      vx = tx;
      vy = ty;
    } else {
      double f = lim / std::sqrt(n2);
      vx += dx * f;
      vy += dy * f;
    }
  }
  wt = std::clamp(wt, -m.wmax, m.wmax);
  if (wt != w) w += std::clamp(wt - w, -m.accw_dt, m.accw_dt);
  r.vel_angular = w;
  if (vx != 0 || vy != 0) {
    double px = r.pos.x() + vx * dt, py = r.pos.y() + vy * dt;
    // Field walls: a robot stops at the wall (the carpet ends there).
    if (std::abs(px) > m.xw) [[unlikely]] {
      px = std::copysign(m.xw, px);
      vx = 0;
    }
    if (std::abs(py) > m.yw) [[unlikely]] {
      py = std::copysign(m.yw, py);
      vy = 0;
    }
    r.pos.x() = px;
    r.pos.y() = py;
  }
  r.vel.x() = vx;
  r.vel.y() = vy;
  if (w != 0) rotate_robot(r, w * dt);
}

#if SSLKIT_SIM_AVX2
namespace {

#define SSLKIT_AVX2 __attribute__((target("avx2")))
using V4 = __m256d;  // lane l: robot group[l]

// (p0[0], p0[1]) .. (p3[0], p3[1]) -> x = (p0[0] .. p3[0]), y = (p0[1] .. p3[1]).
SSLKIT_AVX2 inline void load_xy(SimRobot* const g[4], std::size_t off, V4& x, V4& y) {
  auto at = [&](int l) { return reinterpret_cast<const double*>(reinterpret_cast<const char*>(g[l]) + off); };
  V4 a = _mm256_insertf128_pd(_mm256_castpd128_pd256(_mm_loadu_pd(at(0))), _mm_loadu_pd(at(2)), 1);
  V4 b = _mm256_insertf128_pd(_mm256_castpd128_pd256(_mm_loadu_pd(at(1))), _mm_loadu_pd(at(3)), 1);
  x = _mm256_unpacklo_pd(a, b);
  y = _mm256_unpackhi_pd(a, b);
}
SSLKIT_AVX2 inline void store_xy(SimRobot* const g[4], std::size_t off, V4 x, V4 y) {
  auto at = [&](int l) { return reinterpret_cast<double*>(reinterpret_cast<char*>(g[l]) + off); };
  V4 a = _mm256_unpacklo_pd(x, y), b = _mm256_unpackhi_pd(x, y);
  _mm_storeu_pd(at(0), _mm256_castpd256_pd128(a));
  _mm_storeu_pd(at(2), _mm256_extractf128_pd(a, 1));
  _mm_storeu_pd(at(1), _mm256_castpd256_pd128(b));
  _mm_storeu_pd(at(3), _mm256_extractf128_pd(b, 1));
}
// m ? y : x per lane.
SSLKIT_AVX2 inline V4 sel(V4 m, V4 y, V4 x) { return _mm256_blendv_pd(x, y, m); }
// std::clamp(v, lo, hi) with its exact semantics.
SSLKIT_AVX2 inline V4 clamp4(V4 v, V4 lo, V4 hi) {
  return sel(_mm256_cmp_pd(v, lo, _CMP_LT_OQ), lo, sel(_mm256_cmp_pd(hi, v, _CMP_LT_OQ), hi, v));
}
// Bit l set: robot l of the group is yellow (index of World::lane_limits_).
inline int team_pattern(SimRobot* const g[4]) {
  return int{g[0]->team == TeamColor::kYellow} | int{g[1]->team == TeamColor::kYellow} << 1 |
         int{g[2]->team == TeamColor::kYellow} << 2 | int{g[3]->team == TeamColor::kYellow} << 3;
}
SSLKIT_AVX2 inline V4 abs4(V4 v) { return _mm256_andnot_pd(_mm256_set1_pd(-0.0), v); }
SSLKIT_AVX2 inline V4 neg4(V4 v) { return _mm256_xor_pd(_mm256_set1_pd(-0.0), v); }

static_assert(offsetof(SimRobot, vel_angular) == offsetof(SimRobot, orientation) + sizeof(double));
static_assert(offsetof(SimRobot, sin_o) == offsetof(SimRobot, cos_o) + sizeof(double));
constexpr std::size_t kOffPos = offsetof(SimRobot, pos), kOffVel = offsetof(SimRobot, vel);
constexpr std::size_t kOffOrient = offsetof(SimRobot, orientation), kOffCos = offsetof(SimRobot, cos_o);
constexpr std::size_t kOffCmdVel = offsetof(SimRobot, cmd) + offsetof(SimCommand, vel);
constexpr std::size_t kOffCmdW = offsetof(SimRobot, cmd) + offsetof(SimCommand, vel_angular);

}  // namespace

SSLKIT_AVX2 void World::step_robots_avx2(SimRobot* const list[], double dt) {
  // step_robot() for groups of four robots (list: the groups, then nullptr): each
  // operation is the same lane by lane, each branch a per-lane select; the rare cases
  // (walls, large turns) are finished in scalar code. Three passes over the groups so
  // that the sqrt + divide of all groups run back to back instead of each group
  // waiting for its own.
  constexpr int kMaxGroups = (2 * kMaxRobotsPerTeam + 3) / 4;
  struct Pending {
    V4 vx, vy, tx, ty, dx, dy, change, reach, lim, n2, wt;
  };
  Pending st[kMaxGroups];
  V4 fs[kMaxGroups];
  int groups = 0;
  const V4 zero = _mm256_setzero_pd(), one = _mm256_set1_pd(1.0), vdt = _mm256_set1_pd(dt);
  for (; list[4 * groups] != nullptr; ++groups) {
    SimRobot* const* g = list + 4 * groups;
    V4 vx, vy, tx, ty, co, si, wt, unused;
    load_xy(g, kOffVel, vx, vy);
    load_xy(g, kOffCmdVel, tx, ty);
    load_xy(g, kOffCos, co, si);
    static_assert(offsetof(SimCommand, kick_speed) == offsetof(SimCommand, vel_angular) + sizeof(double));
    load_xy(g, kOffCmdW, wt, unused);
    const auto& lim4 = lane_limits_[team_pattern(g)];
    if (cfg_.command_timeout > 0) [[unlikely]] {
      V4 age = _mm256_sub_pd(_mm256_set1_pd(t_), _mm256_set_pd(g[3]->cmd_time, g[2]->cmd_time, g[1]->cmd_time, g[0]->cmd_time));
      V4 stale = _mm256_cmp_pd(age, _mm256_set1_pd(cfg_.command_timeout), _CMP_GT_OQ);
      tx = _mm256_andnot_pd(stale, tx);
      ty = _mm256_andnot_pd(stale, ty);
      wt = _mm256_andnot_pd(stale, wt);
    }
    constexpr auto kLocal = SimCommand::Frame::kLocal;
    if (g[0]->cmd.frame == kLocal || g[1]->cmd.frame == kLocal || g[2]->cmd.frame == kLocal || g[3]->cmd.frame == kLocal) {
      V4 local = _mm256_castsi256_pd(_mm256_set_epi64x(
          -std::int64_t{g[3]->cmd.frame == kLocal}, -std::int64_t{g[2]->cmd.frame == kLocal},
          -std::int64_t{g[1]->cmd.frame == kLocal}, -std::int64_t{g[0]->cmd.frame == kLocal}));
      V4 gx = _mm256_sub_pd(_mm256_mul_pd(tx, co), _mm256_mul_pd(ty, si));
      V4 gy = _mm256_add_pd(_mm256_mul_pd(tx, si), _mm256_mul_pd(ty, co));
      tx = sel(local, gx, tx);
      ty = sel(local, gy, ty);
    }
    V4 t2 = _mm256_add_pd(_mm256_mul_pd(tx, tx), _mm256_mul_pd(ty, ty));
    const V4 vmax2 = _mm256_loadu_pd(lim4[kLimVmax2]);
    V4 over = _mm256_cmp_pd(t2, vmax2, _CMP_GT_OQ);
    if (_mm256_movemask_pd(over)) [[unlikely]] {
      V4 f = _mm256_div_pd(_mm256_loadu_pd(lim4[kLimVmax]), _mm256_sqrt_pd(t2));
      tx = sel(over, _mm256_mul_pd(tx, f), tx);
      ty = sel(over, _mm256_mul_pd(ty, f), ty);
      t2 = sel(over, vmax2, t2);
    }
    Pending& p = st[groups];
    p.vx = vx;
    p.vy = vy;
    p.tx = tx;
    p.ty = ty;
    p.wt = wt;
    p.change = _mm256_or_pd(_mm256_cmp_pd(tx, vx, _CMP_NEQ_UQ), _mm256_cmp_pd(ty, vy, _CMP_NEQ_UQ));
    V4 v2 = _mm256_add_pd(_mm256_mul_pd(vx, vx), _mm256_mul_pd(vy, vy));
    p.lim = sel(_mm256_cmp_pd(t2, v2, _CMP_GE_OQ), _mm256_loadu_pd(lim4[kLimAcc]), _mm256_loadu_pd(lim4[kLimBrake]));
    p.dx = _mm256_sub_pd(tx, vx);
    p.dy = _mm256_sub_pd(ty, vy);
    V4 n2 = _mm256_add_pd(_mm256_mul_pd(p.dx, p.dx), _mm256_mul_pd(p.dy, p.dy));
    p.reach = _mm256_cmp_pd(n2, _mm256_mul_pd(p.lim, p.lim), _CMP_LE_OQ);
    // Lanes that reach the target discard f (they divide by 1, not by sqrt(0)).
    p.n2 = sel(p.reach, one, n2);
  }
  for (int k = 0; k < groups; ++k) fs[k] = _mm256_div_pd(st[k].lim, _mm256_sqrt_pd(st[k].n2));
  for (int k = 0; k < groups; ++k) {
    SimRobot* const* g = list + 4 * k;
    const Pending& p = st[k];
    const auto& lim4 = lane_limits_[team_pattern(g)];
    V4 o0, w, co, si, px0, py0;
    load_xy(g, kOffOrient, o0, w);
    load_xy(g, kOffCos, co, si);
    load_xy(g, kOffPos, px0, py0);
    const V4 f = fs[k];
    V4 vx = sel(p.change, sel(p.reach, p.tx, _mm256_add_pd(p.vx, _mm256_mul_pd(p.dx, f))), p.vx);
    V4 vy = sel(p.change, sel(p.reach, p.ty, _mm256_add_pd(p.vy, _mm256_mul_pd(p.dy, f))), p.vy);
    V4 wt = p.wt;
    {
      V4 wmax = _mm256_loadu_pd(lim4[kLimWmax]), accw = _mm256_loadu_pd(lim4[kLimAccw]);
      wt = clamp4(wt, neg4(wmax), wmax);
      V4 dw = clamp4(_mm256_sub_pd(wt, w), neg4(accw), accw);
      w = sel(_mm256_cmp_pd(wt, w, _CMP_NEQ_UQ), _mm256_add_pd(w, dw), w);
    }
    V4 moving = _mm256_or_pd(_mm256_cmp_pd(vx, zero, _CMP_NEQ_UQ), _mm256_cmp_pd(vy, zero, _CMP_NEQ_UQ));
    V4 px = sel(moving, _mm256_add_pd(px0, _mm256_mul_pd(vx, vdt)), px0);
    V4 py = sel(moving, _mm256_add_pd(py0, _mm256_mul_pd(vy, vdt)), py0);
    V4 wall = _mm256_and_pd(moving, _mm256_or_pd(_mm256_cmp_pd(abs4(px), _mm256_loadu_pd(lim4[kLimXw]), _CMP_GT_OQ),
                                                 _mm256_cmp_pd(abs4(py), _mm256_loadu_pd(lim4[kLimYw]), _CMP_GT_OQ)));
    // Heading: rotate_robot()'s small-angle rotation in the turning lanes.
    V4 turning = _mm256_cmp_pd(w, zero, _CMP_NEQ_UQ);
    V4 delta = _mm256_mul_pd(w, vdt);
    const V4 pi = _mm256_set1_pd(kPi), two_pi = _mm256_set1_pd(2 * kPi);
    V4 o = _mm256_add_pd(o0, delta);
    o = sel(_mm256_cmp_pd(o, pi, _CMP_GT_OQ), _mm256_sub_pd(o, two_pi), o);
    o = sel(_mm256_cmp_pd(o, neg4(pi), _CMP_LE_OQ), _mm256_add_pd(o, two_pi), o);
    V4 d2 = _mm256_mul_pd(delta, delta);
    V4 cd = _mm256_add_pd(_mm256_sub_pd(one, _mm256_mul_pd(_mm256_set1_pd(0.5), d2)),
                          _mm256_mul_pd(_mm256_mul_pd(d2, d2), _mm256_set1_pd(1.0 / 24)));
    V4 sd = _mm256_mul_pd(delta, _mm256_sub_pd(one, _mm256_mul_pd(d2, _mm256_set1_pd(1.0 / 6))));
    V4 c = _mm256_sub_pd(_mm256_mul_pd(co, cd), _mm256_mul_pd(si, sd));
    V4 s = _mm256_add_pd(_mm256_mul_pd(si, cd), _mm256_mul_pd(co, sd));
    V4 nk = _mm256_sub_pd(_mm256_set1_pd(1.5),
                          _mm256_mul_pd(_mm256_set1_pd(0.5), _mm256_add_pd(_mm256_mul_pd(c, c), _mm256_mul_pd(s, s))));
    co = sel(turning, _mm256_mul_pd(c, nk), co);
    si = sel(turning, _mm256_mul_pd(s, nk), si);
    o = sel(turning, o, o0);
    V4 big = _mm256_and_pd(turning, _mm256_cmp_pd(abs4(delta), _mm256_set1_pd(0.05), _CMP_GT_OQ));
    store_xy(g, kOffVel, vx, vy);
    store_xy(g, kOffPos, px, py);
    store_xy(g, kOffOrient, o, w);
    store_xy(g, kOffCos, co, si);
    const int wall_m = _mm256_movemask_pd(wall), big_m = _mm256_movemask_pd(big);
    if ((wall_m | big_m) == 0) [[likely]]
      continue;
    for (int l = 0; l < 4; ++l) {
      SimRobot& r = *g[l];
      if (wall_m & (1 << l)) {
        const MotionConsts& m = motion_[static_cast<int>(r.team)];
        if (std::abs(r.pos.x()) > m.xw) {
          r.pos.x() = std::copysign(m.xw, r.pos.x());
          r.vel.x() = 0;
        }
        if (std::abs(r.pos.y()) > m.yw) {
          r.pos.y() = std::copysign(m.yw, r.pos.y());
          r.vel.y() = 0;
        }
      }
      if (big_m & (1 << l)) {
        r.cos_o = std::cos(r.orientation);
        r.sin_o = std::sin(r.orientation);
      }
    }
  }
}
#endif

void World::rotate_robot(SimRobot& r, double delta) {
  r.orientation += delta;
  if (r.orientation > kPi) r.orientation -= 2 * kPi;
  if (r.orientation <= -kPi) r.orientation += 2 * kPi;
  if (std::abs(delta) > 0.05) [[unlikely]] {
    r.cos_o = std::cos(r.orientation);
    r.sin_o = std::sin(r.orientation);
    return;
  }
  // Small step (|delta| <= 20 rad/s x 1 ms typically): rotate the cached heading by a
  // Taylor polynomial (angle error < 3e-11 per step) instead of calling sin/cos, the hot
  // spot otherwise; the first-order renormalisation keeps it a unit vector.
  double d2 = delta * delta;
  double cd = 1 - 0.5 * d2 + d2 * d2 * (1.0 / 24);
  double sd = delta * (1 - d2 * (1.0 / 6));
  double c = r.cos_o * cd - r.sin_o * sd, s = r.sin_o * cd + r.cos_o * sd;
  double k = 1.5 - 0.5 * (c * c + s * s);
  r.cos_o = c * k;
  r.sin_o = s * k;
}

bool World::resolve_pair(int ia, int ib, bool report) {
  SimRobot& a = robots_[ia];
  SimRobot& b = robots_[ib];
  double dx = b.pos.x() - a.pos.x(), dy = b.pos.y() - a.pos.y();
  double rr = a.spec->radius + b.spec->radius;
  double d2 = dx * dx + dy * dy;
  if (d2 >= rr * rr) return false;
  double d = std::sqrt(d2);
  Vec2 n = d > 1e-9 ? Vec2(dx / d, dy / d) : Vec2(1, 0);
  double push = 0.5 * (rr - d);
  a.pos -= n * push;
  b.pos += n * push;
  // Perfectly inelastic along the normal: equal masses share the approach speed.
  double vn = (b.vel - a.vel).dot(n);
  if (vn < 0) {
    a.vel += n * (0.5 * vn);
    b.vel -= n * (0.5 * vn);
  }
  if (report && events_.size() < events_.capacity()) {
    WorldEvent e;
    e.type = EventType::kRobotCollision;
    e.t = t_;
    e.robot = ia;
    e.other = ib;
    e.team = a.team;
    e.robot_id = a.id;
    e.pos = Vec3(a.pos.x() + n.x() * a.spec->radius, a.pos.y() + n.y() * a.spec->radius, 0);
    events_.push_back(e);
  }
  return true;
}

void World::collide_robots() {
  // Pairs closer than kNearGap are checked every step; all others only when the
  // smallest of their gaps could have been closed at twice the highest possible speed.
  if (steps_ < next_collision_check_) {
    for (int pass = 0; pass < 2; ++pass) {
      bool any = false;
      for (const auto& [ia, ib] : near_) any |= resolve_pair(ia, ib, pass == 0);
      if (!any) break;
    }
    return;
  }
  // Sweep and prune along x: the list stays nearly sorted, so insertion sort is O(n).
  for (std::size_t i = 1; i < sorted_.size(); ++i) {
    int v = sorted_[i];
    double x = robots_[v].pos.x();
    std::size_t j = i;
    while (j > 0 && robots_[sorted_[j - 1]].pos.x() > x) {
      sorted_[j] = sorted_[j - 1];
      --j;
    }
    sorted_[j] = v;
  }
  const double reach = 2 * max_radius_;
  // Speeds never exceed max_speed_: commands are clamped to vel_max and inelastic
  // contacts only share speed (teleports raise the bound and force a check).
  const double vmax = max_speed_;
  const double near2 = (reach + kNearGap) * (reach + kNearGap);
  double min_d2 = kInf;  // smallest squared distance among the pairs that are not near
  near_.clear();
  // Two passes settle chains of three robots; each pass leaves every pair it saw touching.
  for (int pass = 0; pass < 2; ++pass) {
    bool any = false;
    for (std::size_t i = 0; i < sorted_.size(); ++i) {
      const double ax = robots_[sorted_[i]].pos.x();
      for (std::size_t j = i + 1; j < sorted_.size(); ++j) {
        const SimRobot& b = robots_[sorted_[j]];
        double dx = b.pos.x() - ax;
        if (dx >= reach + kGapHorizon) break;
        any |= resolve_pair(sorted_[i], sorted_[j], pass == 0);
        if (pass == 1) continue;
        double dy = b.pos.y() - robots_[sorted_[i]].pos.y();
        double d2 = dx * dx + dy * dy;
        if (d2 < near2 && near_.size() < near_.capacity())
          near_.emplace_back(sorted_[i], sorted_[j]);
        else
          min_d2 = std::min(min_d2, d2);
      }
    }
    if (!any) break;
  }
  // Pairs further apart in x than reach + horizon were not measured: their gap is >= horizon.
  // 1 cm less: the corrections in this call may have moved robots a few mm after measuring.
  double min_gap = std::min(std::isfinite(min_d2) ? std::sqrt(min_d2) - reach : kGapHorizon, kGapHorizon) - 0.01;
  double closing = 2 * vmax * cfg_.dt;
  next_collision_check_ = steps_ + 1;
  if (min_gap > 0 && closing > 0)
    next_collision_check_ += static_cast<std::uint64_t>(std::min(min_gap / closing, 1e6));
}

// ---------------------------------------------------------------- ball

void World::step_ball(double /*dt*/) {
  if (ball_.held_by >= 0) {
    SimRobot& r = robots_[ball_.held_by];
    if (r.cmd.dribbler <= 0 || !r.present) {
      int who = ball_.held_by;
      ball_.held_by = -1;
      r.dribbling = false;
      ball_.vel = Vec3(r.vel.x(), r.vel.y(), 0);
      restart_trajectory(false);
      emit(EventType::kRelease, who);
      return;
    }
    Vec2 p = r.ball_hold_point(field().ball_radius);
    ball_.pos = Vec3(p.x(), p.y(), 0);
    // The held ball moves with the front point (translation plus rotation).
    Vec2 off = p - r.pos;
    ball_.vel = Vec3(r.vel.x() - r.vel_angular * off.y(), r.vel.y() + r.vel_angular * off.x(), 0);
    ball_.at_rest = false;
    return;
  }
  if (ball_.at_rest) return;
  double tau = t_ - traj_t0_;
  BallKinematics k = traj_.state_at(tau);
  ball_.pos = k.pos;
  ball_.vel = k.vel;
  max_z_since_touch_ = std::max(max_z_since_touch_, ball_.pos.z());
  if (tau >= traj_.stop_time()) {
    ball_.at_rest = true;
    ball_.vel.setZero();
  }
}

void World::try_kicks() {
  if (armed_ == 0) return;  // no present robot has its kicker on
  const double br = field().ball_radius;
  for (int i : sorted_) {
    SimRobot& r = robots_[i];
    if (r.cmd.kick_speed <= 0 || t_ < r.kick_ready_at) continue;
    const RobotSpec& s = *r.spec;
    bool at_kicker = ball_.held_by == i;
    if (!at_kicker && ball_.held_by < 0 && ball_.pos.z() < 0.05) {
      Vec2 l = to_local(r, ball_.pos.head<2>() - r.pos);
      at_kicker = l.x() >= s.center_to_dribbler - 0.01 && l.x() <= s.center_to_dribbler + br + 0.015 &&
                  std::abs(l.y()) <= s.front_half_width();
    }
    if (!at_kicker) continue;
    double speed = std::min(r.cmd.kick_speed, s.max_kick_speed);
    double angle = std::clamp(r.cmd.kick_angle, 0.0, 1.4);  // 80 deg: no kicker chips steeper
    Vec2 vxy = r.vel + r.heading() * (speed * std::cos(angle));
    Vec3 v(vxy.x(), vxy.y(), speed * std::sin(angle));
    double cap = cfg_.cap_kick_to_rules ? std::min(s.max_kick_speed, cfg_.rules.max_ball_speed) : s.max_kick_speed;
    double vn = v.norm();
    if (vn > cap) v *= cap / vn;
    if (ball_.held_by == i) r.dribbling = false;
    ball_.held_by = -1;
    Vec2 p = r.ball_hold_point(br);
    ball_.pos = Vec3(p.x(), p.y(), 0);
    ball_.vel = v;
    restart_trajectory(true);
    r.kick_ready_at = t_ + s.kick_recharge;
    last_touch_ = i;
    last_touch_t_ = t_;
    max_z_since_touch_ = 0;
    emit(EventType::kKick, i);
    events_.back().chip = v.z() > 1e-3;
    return;  // one kick per step
  }
}

void World::ball_robot_contacts() {
  if (ball_.held_by >= 0) return;
  const double br = field().ball_radius;
  const Vec2 b = ball_.pos.head<2>();
  bool touched = false;
  for (int i : sorted_) {
    SimRobot& r = robots_[i];
    const RobotSpec& s = *r.spec;
    Vec2 d = b - r.pos;
    double reach = s.radius + br;
    if (d.squaredNorm() >= reach * reach || ball_.pos.z() >= s.height || touched) {
      r.ball_contact = false;
      continue;
    }
    // Robot shape: the disk cut by the flat front at x = c (local frame).
    Vec2 l = to_local(r, d);
    const double c = s.center_to_dribbler, hw = s.front_half_width();
    Vec2 front_q(c, std::clamp(l.y(), -hw, hw));
    double ln = l.norm();
    Vec2 arc_q = ln > 1e-9 ? Vec2(l * (s.radius / ln)) : Vec2(-s.radius, 0);
    if (arc_q.x() > c) arc_q = Vec2(c, std::copysign(hw, l.y()));  // the cut-away part: corner
    bool inside = ln < s.radius && l.x() < c;
    bool front;
    Vec2 n_local;
    double depth;
    if (inside) {
      // Centre inside the body (fast push): leave through the nearer face.
      double to_front = c - l.x(), to_arc = s.radius - ln;
      front = to_front < to_arc && std::abs(l.y()) <= hw;
      n_local = front ? Vec2(1, 0) : (ln > 1e-9 ? Vec2(l / ln) : Vec2(-1, 0));
      depth = br + (front ? to_front : to_arc);
    } else {
      double df = (l - front_q).norm(), da = (l - arc_q).norm();
      front = df <= da && l.x() >= c;
      Vec2 q = df <= da ? front_q : arc_q;
      double dist = std::min(df, da);
      if (dist >= br) {
        r.ball_contact = false;
        continue;
      }
      n_local = dist > 1e-9 ? Vec2((l - q) / dist) : Vec2(1, 0);
      depth = br - dist;
    }
    touched = true;
    r.ball_contact = front;
    Vec2 n = to_global(r, n_local);
    Vec2 off = b - r.pos;
    Vec2 v_point(r.vel.x() - r.vel_angular * off.y(), r.vel.y() + r.vel_angular * off.x());
    Vec2 vb = ball_.vel.head<2>();
    Vec2 vr = vb - v_point;
    double vn = vr.dot(n);
    ball_.pos.head<2>() = b + n * depth;
    // A ball leaving the front (vn > 0: just kicked, or pushed off) is not caught again; only
    // one arriving or resting against it is (else a kick below capture_speed would be caught
    // by its own kicker's dribbler in the step it was kicked).
    if (front && r.cmd.dribbler > 0 && vr.norm() < s.capture_speed && vn < kSeparatingSpeed &&
        ball_.pos.z() < 0.05) {
      ball_.held_by = i;
      r.dribbling = true;
      Vec2 p = r.ball_hold_point(br);
      ball_.pos = Vec3(p.x(), p.y(), 0);
      ball_.vel = Vec3(r.vel.x(), r.vel.y(), 0);
      ball_.at_rest = false;
      last_touch_ = i;
      last_touch_t_ = t_;
      max_z_since_touch_ = 0;
      emit(EventType::kCapture, i);
      continue;
    }
    if (vn < 0) {
      double e = front ? cfg_.restitution_front : cfg_.restitution_hull;
      vr -= (1 + e) * vn * n;
      Vec2 nv = v_point + vr;
      ball_.vel.x() = nv.x();
      ball_.vel.y() = nv.y();
      restart_trajectory(true, false);
      last_touch_ = i;
      last_touch_t_ = t_;
      max_z_since_touch_ = ball_.pos.z();
      emit(EventType::kTouch, i);
    } else {
      // Moved out of the body while separating (a kicked ball leaving the kicker's front):
      // keeps its velocity and its phase, so a kick still slides before it rolls.
      if (!traj_.is_chip() && t_ - traj_t0_ < traj_.flat().switch_time()) {
        traj_ = BallTrajectory(FlatBall(ball_.pos.head<2>(), ball_.vel.head<2>(),
                                        traj_.flat().switch_speed(), cfg_.ball));
        traj_t0_ = t_;
      } else {
        restart_trajectory(false, false);
      }
    }
  }
}

void World::ball_walls() {
  if (ball_.held_by >= 0 || ball_.pos.z() >= cfg_.wall_height) return;
  const Field& f = field();
  const double br = f.ball_radius;
  Vec2 p = ball_.pos.head<2>();
  const double X = f.half_length() + f.boundary_width_goal_line, Y = f.half_width() + f.boundary_width;
  bool hit = false;
  Vec2 v = ball_.vel.head<2>();
  const double e = cfg_.restitution_wall;
  if (std::abs(p.x()) + br > X) {
    p.x() = std::copysign(X - br, p.x());
    if (v.x() * p.x() > 0) v.x() = -e * v.x();
    hit = true;
  }
  if (std::abs(p.y()) + br > Y) {
    p.y() = std::copysign(Y - br, p.y());
    if (v.y() * p.y() > 0) v.y() = -e * v.y();
    hit = true;
  }
  // Goal walls (posts, sides and back), only near a goal.
  const double gl = f.half_length(), gw = f.goal_width / 2, gd = f.goal_depth;
  if (std::abs(p.x()) > gl - br - 0.05 && std::abs(p.y()) < gw + br + 0.05 && ball_.pos.z() < f.goal_height) {
    double s = p.x() > 0 ? 1.0 : -1.0;
    const Segment walls[3] = {{{s * gl, gw}, {s * (gl + gd), gw}},
                              {{s * gl, -gw}, {s * (gl + gd), -gw}},
                              {{s * (gl + gd), -gw}, {s * (gl + gd), gw}}};
    for (const Segment& w : walls) {
      Vec2 q = closest_on(w, p);
      Vec2 dq = p - q;
      double dist = dq.norm();
      if (dist >= br) continue;
      Vec2 n = dist > 1e-9 ? Vec2(dq / dist) : Vec2(-s, 0);
      p = q + n * br;
      double vn = v.dot(n);
      if (vn < 0) v -= (1 + e) * vn * n;
      hit = true;
    }
  }
  if (!hit) return;
  ball_.pos.x() = p.x();
  ball_.pos.y() = p.y();
  ball_.vel.x() = v.x();
  ball_.vel.y() = v.y();
  restart_trajectory(true, false);
  emit(EventType::kWallBounce, -1);
}

void World::check_out_of_play(const Vec3& before) {
  if (out_reported_) return;
  const Field& f = field();
  const double br = f.ball_radius;
  const Vec3& p = ball_.pos;
  const double xl = f.half_length() + br, yl = f.half_width() + br;
  bool over_goal_line = std::abs(p.x()) > xl;
  bool over_touch_line = std::abs(p.y()) > yl;
  if (!over_goal_line && !over_touch_line) return;
  out_reported_ = true;
  int who = last_touch_;
  if (over_goal_line && std::abs(p.y()) < f.goal_width / 2 && p.z() < f.goal_height &&
      std::abs(before.x()) <= xl + 0.05) {
    emit(EventType::kGoal, who);
    events_.back().side = p.x() > 0 ? 1 : -1;
    return;
  }
  emit(EventType::kBallOut, who);
  events_.back().touch_line = over_touch_line && std::abs(before.y()) <= yl;
  if (!over_goal_line) events_.back().touch_line = true;
  events_.back().side = p.x() > 0 ? 1 : -1;
}

// ---------------------------------------------------------------- truth

void World::to_truth(WorldState* out, std::uint64_t frame_number, std::int64_t epoch_ns) const {
  out->Clear();
  out->set_frame_number(frame_number);
  const double t = static_cast<double>(epoch_ns) * 1e-9 + t_;
  out->set_t(t);
  out->set_t_capture_latest(t);
  auto* b = out->add_balls();
  auto* bp = b->mutable_pos();
  bp->set_x(static_cast<float>(ball_.pos.x()));
  bp->set_y(static_cast<float>(ball_.pos.y()));
  bp->set_z(static_cast<float>(ball_.pos.z()));
  auto* bv = b->mutable_vel();
  bv->set_x(static_cast<float>(ball_.vel.x()));
  bv->set_y(static_cast<float>(ball_.vel.y()));
  bv->set_z(static_cast<float>(ball_.vel.z()));
  b->set_visibility(1.0f);
  b->set_airborne(ball_.pos.z() > 1e-4);
  if (ball_.held_by >= 0) {
    const SimRobot& r = robots_[ball_.held_by];
    b->mutable_controlled_by()->set_id(r.id);
    b->mutable_controlled_by()->set_team(static_cast<Team>(proto_team(r.team)));
  }
  b->set_last_seen(0.0f);
  for (const SimRobot& r : robots_) {
    if (!r.present) continue;
    auto* o = out->add_robots();
    o->mutable_id()->set_id(r.id);
    o->mutable_id()->set_team(static_cast<Team>(proto_team(r.team)));
    o->mutable_pos()->set_x(static_cast<float>(r.pos.x()));
    o->mutable_pos()->set_y(static_cast<float>(r.pos.y()));
    o->set_orientation(static_cast<float>(r.orientation));
    o->mutable_vel()->set_x(static_cast<float>(r.vel.x()));
    o->mutable_vel()->set_y(static_cast<float>(r.vel.y()));
    o->set_vel_angular(static_cast<float>(r.vel_angular));
    o->set_visibility(1.0f);
    o->set_has_ball(r.dribbling);
  }
  field().to_info(out->mutable_field());
  cfg_.ball.to_proto(out->mutable_ball_model());
}

}  // namespace sslkit::sim
