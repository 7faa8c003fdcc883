#include "plan/freekick_domain.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <sstream>

#include "plan/formation.hpp"

namespace sslkit::plan {

const char* end_name(End e) {
  switch (e) {
    case End::kNone: return "none";
    case End::kGoal: return "goal";
    case End::kSaved: return "saved";
    case End::kIntercepted: return "intercepted";
    case End::kOut: return "out";
    case End::kLoose: return "loose";
    case End::kTimeout: return "timeout";
  }
  return "?";
}

const char* fk_task_name(int t) {
  static const char* n[] = {"FreeKick", "Routine", "Pass", "Lob", "Dribble", "Shoot", "Position",
                            "Formation", "kickTo", "moveTo", "kick", "turn", "dash"};
  return t >= 0 && t < kFkTaskCount ? n[t] : "?";
}

namespace {
// Order-dependent combination with a full avalanche (splitmix64 finaliser), so that keys can
// be forced odd (| 1) without merging neighbours.
std::uint64_t mix(std::uint64_t h, std::uint64_t v) {
  std::uint64_t z = h ^ (v + 0x9E3779B97F4A7C15ull + (h << 6) + (h >> 2));
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  return z ^ (z >> 31);
}
std::uint64_t q(double v, double step) { return static_cast<std::uint64_t>(static_cast<std::int64_t>(std::floor(v / step))); }
std::uint64_t bits(double v) {
  std::uint64_t b;
  std::memcpy(&b, &v, sizeof b);
  return b;
}
// Position after dt on a straight bang-bang run from p (velocity v) to rest at target.
void run_towards(Robot& r, const Vec2& target, double dt, const MotionLimits& l) {
  if (dt <= 0) return;
  Vec2 d = target - r.pos;
  double dist = d.norm();
  if (dist < 1e-6) {
    r.vel.setZero();
    return;
  }
  Vec2 e = d / dist;
  BangBang1D bb(0, std::max(0.0, r.vel.dot(e)), dist, l);
  if (dt >= bb.duration()) {
    r.pos = target;
    r.vel.setZero();
  } else {
    r.pos += e * bb.pos_at(dt);
    r.vel = e * bb.vel_at(dt);
  }
}
double run_time(const Robot& r, const Vec2& target, const MotionLimits& l) {
  Vec2 d = target - r.pos;
  double dist = d.norm();
  if (dist < 1e-6) return 0;
  return BangBang1D(0, std::max(0.0, r.vel.dot(d / dist)), dist, l).duration();
}
}  // namespace

namespace {
std::uint64_t memo_key(const Action& a, const FkState& s) {
  return mix(race_state_hash(s), static_cast<std::uint64_t>(static_cast<std::uint32_t>(a.param))) | 1;
}
}  // namespace

std::uint64_t race_state_hash(const FkState& s) {
  std::uint64_t h = mix(bits(s.ball.x()), bits(s.ball.y()));
  h = mix(h, bits(s.t));
  h = mix(h, static_cast<std::uint64_t>(s.holder + 1) | (s.aimed ? 256u : 0u) | (static_cast<std::uint64_t>(s.passes) << 9));
  h = mix(h, bits(s.aim));
  for (int i = 0; i < s.n_ours; ++i) h = mix(mix(h, bits(s.ours[static_cast<std::size_t>(i)].pos.x())), bits(s.ours[static_cast<std::size_t>(i)].pos.y()));
  for (int i = 0; i < s.n_theirs; ++i) h = mix(mix(h, bits(s.theirs[static_cast<std::size_t>(i)].pos.x())), bits(s.theirs[static_cast<std::size_t>(i)].pos.y()));
  return h | 1;
}

FreeKickDomain::FreeKickDomain(const RoutineBook& book, const OpponentConfig& opp, const RuleSet& rules,
                               SearchOptions opt, RaceParams race, RuleOptions rule_options)
    : book_(book), opp_(opp), rules_(rules, rule_options), opt_(std::move(opt)), race_(race) {
  race_.opp = opp_.model;
  if (opp_.race) race_.chase = *opp_.race;
}

MaxqConfig FreeKickDomain::planner_config(std::uint64_t seed, std::uint64_t max_nodes) const {
  MaxqConfig c;
  c.depth_limit.assign(kFkTaskCount, 1);
  c.depth_limit[kFreeKick] = 1;
  c.depth_limit[kRoutine] = opt_.depth_routine;
  c.depth_limit[kKickTo] = 2;  // turn, then kick
  c.seed = seed;
  c.max_nodes = max_nodes;
  return c;
}

void FreeKickDomain::prepare(const FkState& s0, int goalie, const std::vector<int>* only) {
  ctx_.clear();
  memo_ = {};
  const Field& f = rules_.rules().field;
  Zone zone = classify_zone(s0.ball, f);
  // The opponent's zone_routines (or formation_routines for the set-up in front of us) name
  // what to play from this zone, wherever the routine was written for (learned offline): they
  // replace the match by zone.
  const std::string formation = opp_.formation_routines.empty() ? std::string()
                                : formation_                    ? *formation_
                                                                : observe_formation(s0, f).key();
  const bool listed = opp_.routines_for(zone, formation) != nullptr;
  for (std::size_t k = 0; k < book_.routines.size() && ctx_.size() < 1023; ++k) {
    const Routine& r = book_.routines[k];
    // An explicit list (the holder's follow-up within the running routine) is not filtered by
    // zone: the ball has moved since the restart.
    if ((opt_.match_zone && !only && !listed && r.zone != zone) || !(only ? opp_.allowed(r) : opp_.allowed(r, zone, formation)))
      continue;
    if (only && std::find(only->begin(), only->end(), static_cast<int>(k)) == only->end()) continue;
    RoutineContext c;
    c.routine = static_cast<int>(k);
    c.role.fill(-1);
    std::vector<Vec2> robots, starts;
    std::vector<int> robot_idx;
    for (int i = 0; i < s0.n_ours; ++i) {
      c.target[static_cast<std::size_t>(i)] = s0.ours[static_cast<std::size_t>(i)].pos;
      c.start[static_cast<std::size_t>(i)] = s0.ours[static_cast<std::size_t>(i)].pos;
      if (i == goalie || i == s0.place_kicker) continue;
      robots.push_back(s0.ours[static_cast<std::size_t>(i)].pos);
      robot_idx.push_back(i);
    }
    for (const Role& role : r.roles) starts.push_back(legal_target(role.start.resolve(s0.ball, f), s0.ball, rules_.rules()));
    std::vector<int> as = assign_positions(robots, starts);
    for (std::size_t j = 0; j < as.size(); ++j) {
      if (as[j] < 0) continue;
      int i = robot_idx[j];
      auto ii = static_cast<std::size_t>(i);
      const Role& role = r.roles[static_cast<std::size_t>(as[j])];
      c.role[ii] = as[j];
      c.target[ii] = legal_target(role.target.resolve(s0.ball, f), s0.ball, rules_.rules());
      c.start[ii] = starts[static_cast<std::size_t>(as[j])];
      c.delay[ii] = role.delay;
      if (role.receives()) c.receivers.push_back(i);
      c.ready_time = std::max(c.ready_time, role.delay + run_time(s0.ours[ii], c.target[ii], race_.own));
    }
    ctx_.push_back(std::move(c));
  }
}

void FreeKickDomain::advance(FkState& s, int ctx, double dt, Rng* rng) const {
  if (dt <= 0) return;
  const RoutineContext& c = ctx_[static_cast<std::size_t>(ctx)];
  for (int i = 0; i < s.n_ours; ++i) {
    if (i == s.holder) continue;
    auto ii = static_cast<std::size_t>(i);
    if (c.role[ii] < 0) continue;
    double run = std::clamp(s.t + dt - c.delay[ii], 0.0, dt);
    run_towards(s.ours[ii], c.target[ii], run, race_.own);
  }
  if (rng && opt_.opp_random_speed > 0) {
    const Field& f = rules_.rules().field;
    double keep = rules_.keep_out_radius();
    for (int j = 0; j < s.n_theirs; ++j) {
      Robot& o = s.theirs[static_cast<std::size_t>(j)];
      double a = rng->uniform(0, 2 * kPi);
      double d = std::sqrt(rng->uniform()) * opt_.opp_random_speed * dt;
      o.pos += d * unit(a);
      o.pos.x() = std::clamp(o.pos.x(), -f.half_length(), f.half_length());
      o.pos.y() = std::clamp(o.pos.y(), -f.half_width(), f.half_width());
      if (!s.in_play) {
        Vec2 r = o.pos - s.ball;
        double n = r.norm();
        if (n < keep) o.pos = s.ball + (n > 1e-9 ? Vec2(r / n) : Vec2(1, 0)) * keep;
      }
    }
  }
  s.t += dt;
}

double FreeKickDomain::turn_time(const FkState& s, double heading) const {
  double from = s.holder >= 0 ? s.aim : heading;
  return std::abs(wrap_angle(heading - from)) / opt_.turn_rate + opt_.turn_settle;
}

double FreeKickDomain::shoot_speed(int idx) const {
  return opt_.shoot_speeds[static_cast<std::size_t>(std::clamp(idx, 0, static_cast<int>(opt_.shoot_speeds.size()) - 1))];
}

Vec2 FreeKickDomain::aim_point(int ti) const {
  const Field& f = rules_.rules().field;
  int n = std::max(1, opt_.shoot_targets);
  double frac = n == 1 ? 0.5 : (ti + 0.5) / n;
  return Vec2(f.half_length(), (frac - 0.5) * (f.goal_width - 4 * f.ball_radius));
}

Vec2 FreeKickDomain::redirect_target(const Action& a) const { return aim_point(local_of(a.param) % 16 - 8); }

double FreeKickDomain::redirect_speed() const {
  return std::max(1.0, rules_.rules().max_ball_speed - opt_.redirect_shot_margin);
}

double FreeKickDomain::hold_clear(const FkState& s, double hold) const {
  if (!opt_.tackle) return 1.0;
  // The chasers re-plan as the ball stops at the receiver: their reaction delay counts again
  // (with no delay the follow-up shot was predicted at 4 % and scored 12 %, s3-value note).
  // Who tackles (RaceParams::chase): the `chasers` earliest at the ball run at it; the others
  // hold their slots and win it only within hold_radius of where they stand.
  const MotionLimits& l = race_.opp;
  std::array<std::pair<double, int>, kMaxRobots> by_time{};
  int m = 0;
  for (int j = 0; j < s.n_theirs; ++j) {
    if (j == s.goalie_theirs) continue;
    const Robot& o = s.theirs[static_cast<std::size_t>(j)];
    Vec2 d = s.ball - o.pos;
    double n = d.norm();
    if (n > 3.5) continue;  // cannot matter within a turn
    double t = n <= opt_.tackle_reach ? 0.0 : time_to_reach(o.pos, o.vel, s.ball - d / n * opt_.tackle_reach, l);
    by_time[static_cast<std::size_t>(m++)] = {t, j};
  }
  std::sort(by_time.begin(), by_time.begin() + m);
  const ChaseRule& rule = race_.chase;
  const int n_chase = rule.count(m);
  double clear = 1.0;
  for (int i = 0; i < m; ++i) {
    const auto [t, j] = by_time[static_cast<std::size_t>(i)];
    if (i >= n_chase &&
        (s.ball - s.theirs[static_cast<std::size_t>(j)].pos).norm() > rule.hold_radius + opt_.tackle_reach)
      continue;  // holds its slot, out of reach
    clear *= 1.0 - 1.0 / (1.0 + std::exp(-(hold - t) / race_.slack_scale));
  }
  return clear;
}

void FreeKickDomain::react(FkState& s, const Vec2& to, double dt, double delay) const {
  const double run = dt - delay;
  if (run <= 0) return;
  const Field& f = rules_.rules().field;
  // The chasers: the opponents nearest to the point (goalie excluded).
  std::array<std::pair<double, int>, kMaxRobots> near{};
  int m = 0;
  for (int j = 0; j < s.n_theirs; ++j)
    if (j != s.goalie_theirs) near[static_cast<std::size_t>(m++)] = {(s.theirs[static_cast<std::size_t>(j)].pos - to).squaredNorm(), j};
  std::sort(near.begin(), near.begin() + m);
  const int n_chase = race_.chase.count(m);
  for (int k = 0; k < n_chase; ++k) {
    Robot& o = s.theirs[static_cast<std::size_t>(near[static_cast<std::size_t>(k)].second)];
    Vec2 d = to - o.pos;
    double n = d.norm();
    if (n < 0.2) continue;
    Vec2 stop = to - d / n * 0.2;  // at the ball, not through our receiver
    run_towards(o, stop, run, race_.opp);
  }
  if (race_.holder_coast > 0) {
    // The others keep running where they were running (to their slots), up to holder_coast.
    std::array<bool, kMaxRobots> is_chaser{};
    for (int k = 0; k < n_chase; ++k) is_chaser[static_cast<std::size_t>(near[static_cast<std::size_t>(k)].second)] = true;
    const double tc = std::min(run, race_.holder_coast);
    for (int j = 0; j < s.n_theirs; ++j) {
      if (j == s.goalie_theirs || is_chaser[static_cast<std::size_t>(j)]) continue;
      Robot& o = s.theirs[static_cast<std::size_t>(j)];
      o.pos += o.vel * tc;
      o.pos.x() = std::clamp(o.pos.x(), -f.half_length(), f.half_length());
      o.pos.y() = std::clamp(o.pos.y(), -f.half_width(), f.half_width());
    }
  }
  if (s.goalie_theirs >= 0) {
    // Goalie: onto the bisector of the new shot, at its current distance from the goal.
    Robot& g = s.theirs[static_cast<std::size_t>(s.goalie_theirs)];
    Vec2 goal(f.half_length(), 0);
    double depth = std::max(0.05, (g.pos - goal).norm());
    Vec2 p1(f.half_length(), f.goal_width / 2), p2(f.half_length(), -f.goal_width / 2);
    double d1 = (p1 - to).norm(), d2 = (p2 - to).norm();
    Vec2 on_line = p2 + (p1 - p2) * (d2 / std::max(1e-9, d1 + d2));
    Vec2 dir = to - on_line;
    dir = dir.norm() > 1e-9 ? Vec2(dir.normalized()) : Vec2(-1, 0);
    run_towards(g, on_line + dir * depth, run, race_.opp);
  }
}

Vec2 FreeKickDomain::receive_point(int ctx, int r, const FkState& s) const {
  // Before the restart the receiver's role target; afterwards where the robot is.
  if (s.in_play) return s.ours[static_cast<std::size_t>(r)].pos;
  return ctx_[static_cast<std::size_t>(ctx)].target[static_cast<std::size_t>(r)];
}

double FreeKickDomain::pass_speed(const Action& a, const FkState& s) const {
  int local = local_of(a.param);
  int r = local / 16, v = local % 16;
  Vec2 from = s.ball, to = receive_point(ctx_of(a.param), r, s);
  double dist = (to - from).norm();
  if (owner_of(a.param) == kLob) return chip_speed_for(dist * 0.85, race_.chip_elevation);
  double arrive = v >= 8 ? opt_.redirect_arrive_speed
                         : opt_.pass_arrive_speeds[static_cast<std::size_t>(std::clamp(v, 0, static_cast<int>(opt_.pass_arrive_speeds.size()) - 1))];
  // Never above the rule cap: a flat pass is tuned, not capped by the checker.
  return flat_speed_for(dist, arrive, rules_.rules().max_ball_speed, race_.ball);
}

Kick FreeKickDomain::kick_of(const Action& a, const FkState& s) const {
  Kick k;
  k.from = s.ball;
  int owner = a.task == kPass || a.task == kLob || a.task == kShoot ? a.task : owner_of(a.param);
  int local = local_of(a.param);
  if (owner == kShoot) {
    k.target = aim_point(local / 4);
    k.speed = shoot_speed(local % 4);
    k.chip = false;
  } else {
    int r = local / 16;
    k.target = receive_point(ctx_of(a.param), r, s);
    k.chip = owner == kLob;
    Action pa{owner, a.param};
    k.speed = pass_speed(pa, s);
  }
  return k;
}

Violation FreeKickDomain::violation(const Action& a, const FkState& s) const {
  const int owner = owner_of(a.param);
  switch (a.task) {
    case kPass:
    case kLob:
    case kShoot:
    case kKickTo:
    case kKick: {
      if (s.holder < 0) return Violation::kNone;
      if (Violation v = rules_.touch(s, s.holder); v != Violation::kNone) return v;
      Kick k = kick_of(a, s);
      if (Violation v = rules_.kick_speed(k.speed); v != Violation::kNone) return v;
      if (owner != kShoot && (a.task == kPass || a.task == kLob))
        if (Violation v = rules_.attacker_point(k.target); v != Violation::kNone) return v;
      return rules_.time_before_kick(s, a.task == kKick ? 0.0 : (s.aimed ? 0.0 : turn_time(s, k.heading())));
    }
    case kTurn: {
      Kick k = kick_of(a, s);
      return rules_.time_before_kick(s, turn_time(s, k.heading()));
    }
    case kDribble:
    case kMoveTo:
    case kDash: {
      if (owner == kFormation) return Violation::kNone;
      // Carrying the ball at the restart would be the place kicker's second touch.
      if (!s.in_play) return Violation::kDoubleTouch;
      if (Violation v = rules_.touch(s, s.holder); v != Violation::kNone) return v;
      if (Violation v = rules_.dribble(s, opt_.dribble_step); v != Violation::kNone) return v;
      int n = std::max(1, opt_.dribble_dirs);
      double ang = (n == 1 ? 0.0 : (local_of(a.param) - (n - 1) / 2.0) * (kPi / 4));
      Vec2 goal(rules_.rules().field.half_length(), 0);
      Vec2 dir = rotate((goal - s.ball).normalized(), ang);
      return rules_.attacker_point(s.ball + dir * opt_.dribble_step);
    }
    case kPosition:
    case kFormation: {
      if (s.in_play) return Violation::kKickDeadline;  // too late to wait for a formation
      double rem = 0;
      slowest_teammate(ctx_of(a.param), s, &rem);
      return rules_.time_before_kick(s, rem + opt_.turn_settle);
    }
    default: return Violation::kNone;
  }
}

std::string FreeKickDomain::why_inactive(const Action& a, const FkState& s) const {
  if (a.task == kRoutine || a.task == kFreeKick) return s.end != End::kNone || s.holder < 0 ? "no ball" : "";
  Violation v = violation(a, s);
  if (v != Violation::kNone) return violation_name(v);
  if (a.task == kShoot && !s.in_play && !routine_of(ctx_of(a.param)).shoot) return "routine forbids a direct shot";
  return "";
}

int FreeKickDomain::slowest_teammate(int ctx, const FkState& s, double* remaining) const {
  const RoutineContext& c = ctx_[static_cast<std::size_t>(ctx)];
  int worst = -1;
  double rem = 0;
  for (int i = 0; i < s.n_ours; ++i) {
    auto ii = static_cast<std::size_t>(i);
    if (c.role[ii] < 0 || i == s.holder) continue;
    double t = std::max(0.0, c.delay[ii] - s.t) + run_time(s.ours[ii], c.target[ii], race_.own);
    if (t > rem + 1e-12) rem = t, worst = i;
  }
  if (remaining) *remaining = rem;
  return worst;
}

void FreeKickDomain::children(const Action& a, const FkState& s, std::vector<Action>& out) const {
  const int ctx = ctx_of(a.param);
  switch (a.task) {
    case kFreeKick:
      for (std::size_t c = 0; c < ctx_.size(); ++c) out.push_back({kRoutine, pack(kRoutine, static_cast<int>(c), 0)});
      break;
    case kRoutine: {
      if (s.holder < 0) break;
      const RoutineContext& c = ctx_[static_cast<std::size_t>(ctx)];
      const Routine& r = routine_of(ctx);
      // The per-opponent initial action constrains the place kicker's first action only.
      const bool first = !s.in_play;
      const InitialAction& ia = opp_.initial;
      // A forced wait means "wait for the formation, then the planner decides": only Position
      // while the formation is still forming, anything once it stands (or may no longer be
      // waited for). Before, a forced wait allowed nothing after the formation stood, so the
      // kick never came (s3-initial: 0 goals, all timeouts).
      const bool still_forming =
          first && ia.type == ActionType::kWait && !s.formed && active({kPosition, pack(kPosition, ctx, 0)}, s);
      auto allowed = [&](ActionType t, int receiver) {
        if (!first || !ia.forced()) return true;
        if (ia.type == ActionType::kWait) return t == ActionType::kWait || !still_forming;
        if (ia.type != t) return false;
        if (ia.role.empty() || receiver < 0) return true;
        int role = c.role[static_cast<std::size_t>(receiver)];
        return role >= 0 && r.roles[static_cast<std::size_t>(role)].name == ia.role;
      };
      if (first && !s.formed && allowed(ActionType::kWait, -1)) out.push_back({kPosition, pack(kPosition, ctx, 0)});
      if ((!first || r.shoot) && allowed(ActionType::kShoot, -1))
        for (int ti = 0; ti < opt_.shoot_targets; ++ti)
          for (int si = 0; si < static_cast<int>(opt_.shoot_speeds.size()); ++si)
            out.push_back({kShoot, pack(kShoot, ctx, ti * 4 + si)});
      std::vector<int> recv;
      if (first) {
        recv = c.receivers;
      } else {
        // After a reception: the teammates closest to the goal (the place kicker included now).
        std::vector<std::pair<double, int>> byd;
        Vec2 goal(rules_.rules().field.half_length(), 0);
        for (int i = 0; i < s.n_ours; ++i)
          if (i != s.holder && (c.role[static_cast<std::size_t>(i)] >= 0 || i == s.place_kicker))
            byd.push_back({(s.ours[static_cast<std::size_t>(i)].pos - goal).norm(), i});
        std::sort(byd.begin(), byd.end());
        for (int i = 0; i < std::min<int>(opt_.followup_receivers, static_cast<int>(byd.size())); ++i)
          recv.push_back(byd[static_cast<std::size_t>(i)].second);
      }
      int nspeeds = first ? static_cast<int>(opt_.pass_arrive_speeds.size()) : 1;
      for (int rv : recv) {
        if (allowed(ActionType::kPass, rv)) {
          for (int v = 0; v < nspeeds; ++v) out.push_back({kPass, pack(kPass, ctx, rv * 16 + v)});
          if (opt_.redirect)
            for (int ti = 0; ti < std::min(opt_.shoot_targets, 8); ++ti) out.push_back({kPass, pack(kPass, ctx, rv * 16 + 8 + ti)});
        }
        int role = c.role[static_cast<std::size_t>(rv)];
        bool lob_ok = role < 0 || r.roles[static_cast<std::size_t>(role)].lob;
        if (first && lob_ok && allowed(ActionType::kLob, rv)) out.push_back({kLob, pack(kLob, ctx, rv * 16)});
      }
      if (allowed(ActionType::kDribble, -1))
        for (int d = 0; d < opt_.dribble_dirs; ++d) out.push_back({kDribble, pack(kDribble, ctx, d)});
      break;
    }
    case kPass:
    case kLob:
    case kShoot: out.push_back({kKickTo, a.param}); break;
    case kKickTo: {
      Kick k = kick_of(a, s);
      bool aimed = s.aimed && std::abs(wrap_angle(s.aim - k.heading())) <= opt_.aim_tolerance;
      out.push_back({aimed ? kKick : kTurn, a.param});
      break;
    }
    case kDribble: out.push_back({kMoveTo, a.param}); break;
    case kPosition: out.push_back({kFormation, a.param}); break;
    case kFormation: {
      int w = slowest_teammate(ctx, s, nullptr);
      out.push_back({kMoveTo, pack(kFormation, ctx, std::max(0, w))});
      break;
    }
    case kMoveTo: out.push_back({kDash, a.param}); break;
    default: break;
  }
}

bool FreeKickDomain::active(const Action& a, const FkState& s) const {
  switch (a.task) {
    case kFreeKick: return true;
    case kRoutine: return s.end == End::kNone && s.holder >= 0;
    case kPosition: {
      if (s.t >= opt_.formation_deadline) return false;
      // Nothing left to wait for: the formation stands (within formation_wait seconds).
      double rem = 0;
      slowest_teammate(ctx_of(a.param), s, &rem);
      if (rem < opt_.formation_wait) return false;
      return violation(a, s) == Violation::kNone;
    }
    case kShoot:
      if (!s.in_play && !routine_of(ctx_of(a.param)).shoot) return false;
      if ((Vec2(rules_.rules().field.half_length(), 0) - s.ball).norm() > opt_.max_shot_distance) return false;
      return violation(a, s) == Violation::kNone;
    case kPass:
    case kLob:
      if (local_of(a.param) / 16 == s.holder) return false;
      if (is_redirect(a)) {
        // The receiver must be in shooting range, and the ball's turn not too sharp.
        Vec2 at = receive_point(ctx_of(a.param), local_of(a.param) / 16, s);
        Vec2 aim = redirect_target(a);
        if ((aim - at).norm() > opt_.max_shot_distance) return false;
        if (std::abs(wrap_angle(angle_of(aim - at) - angle_of(at - s.ball))) > opt_.redirect_max_angle) return false;
      }
      return violation(a, s) == Violation::kNone;
    default: return violation(a, s) == Violation::kNone;
  }
}

bool FreeKickDomain::terminal(const Action& a, const FkState& s) const {
  switch (a.task) {
    case kFreeKick:
    case kRoutine: return s.end != End::kNone || s.holder < 0;
    case kPass:
    case kLob:
    case kShoot:
    case kKickTo: return s.kicked || s.end != End::kNone;
    case kDribble:
    case kMoveTo: return s.arrived;
    case kPosition:
    case kFormation: return s.formed;
    default: return false;
  }
}

double FreeKickDomain::reward(const Action& a, const FkState& s) const {
  // A primitive that breaks a rule is never taken.
  if (violation(a, s) != Violation::kNone) return kNegInf;
  if (a.task == kDash && owner_of(a.param) == kFormation) {
    double rem = 0;
    slowest_teammate(ctx_of(a.param), s, &rem);
    return opp_.rewards.step + opp_.rewards.wait * rem;
  }
  return opp_.rewards.step;
}

double FreeKickDomain::expected_reward(const RaceResult& r, bool shot) const {
  const Rewards& w = opp_.rewards;
  if (shot) return r.p_success * w.goal + (r.p_intercepted + r.p_loose) * w.saved + r.p_out * w.out;
  return r.p_success * w.pass + r.p_intercepted * w.intercepted + r.p_out * w.out + r.p_loose * w.loose;
}

double FreeKickDomain::heuristic(const Action& a, const FkState& s) const {
  const Field& f = rules_.rules().field;
  switch (a.task) {
    case kRoutine:
    case kFreeKick: {
      if (s.holder < 0 || s.end != End::kNone) return 0;
      if ((Vec2(f.half_length(), 0) - s.ball).norm() > opt_.max_shot_distance) return 0;
      rollouts_ += static_cast<std::uint64_t>(std::max(1, opt_.shoot_targets));
      RaceParams rp = race_;
      if (s.in_play) rp.opp.reaction_delay = 0;  // the defence is already reacting
      double p = best_shot_probability(s, s.ball, rules_.rules().max_ball_speed, opt_.shoot_targets, rp, f);
      if (s.in_play && opt_.tackle) {
        // The holder still has to turn to the goal and fire before anyone takes the ball.
        double h = angle_of(Vec2(f.half_length(), 0) - s.ball);
        double hold = (s.aimed && std::abs(wrap_angle(s.aim - h)) <= opt_.aim_tolerance ? 0.0 : turn_time(s, h)) +
                      opt_.hold_kick_time;
        p *= hold_clear(s, hold);
      }
      return p * opp_.rewards.goal;
    }
    case kPass:
    case kLob:
    case kShoot:
    case kKickTo: {
      RaceResult r = race_of(a, s);
      return expected_reward(r, owner_of(a.param) == kShoot || is_redirect(a));
    }
    default: return 0;
  }
}

RaceResult FreeKickDomain::race_of(const Action& a, const FkState& s) const {
  std::uint64_t key = memo_key(a, s);
  Memo& m = memo_[key & (memo_.size() - 1)];
  if (m.key == key) return m.r;
  FkState aimed = s;
  Kick k = kick_of(a, s);
  double hold = 0;  // [s] a received ball is held this long before it leaves
  if (!s.aimed || std::abs(wrap_angle(s.aim - k.heading())) > opt_.aim_tolerance) {
    // Turning first: time passes and teammates keep running (opponents: no random step here,
    // this is the expected terminal state the parent plans with).
    double tt = turn_time(s, k.heading());
    advance(aimed, ctx_of(a.param), tt, nullptr);
    aimed.aim = k.heading();
    aimed.aimed = true;
    hold = tt;
    k = kick_of(a, aimed);
  }
  double p_hold = 1.0;
  if (s.in_play && s.holder >= 0) {
    // A received ball: the chasers keep running at it while the holder turns and fires (the
    // ones that get there stand at the ball: the shot race below finds them on the path).
    hold += opt_.hold_kick_time;
    if (opt_.tackle) p_hold = hold_clear(s, hold);
    react(aimed, s.ball, hold, 0.0);
  }
  ++rollouts_;
  const Field& f = rules_.rules().field;
  // Once the ball is in play the opponents are already reacting (a follow-up kick comes
  // after a reception, later than any reaction delay).
  RaceParams rp = race_;
  if (s.in_play) rp.opp.reaction_delay = 0;
  RaceResult r = owner_of(a.param) == kShoot ? shot_race(aimed, k, rp, f)
                                             : pass_race(aimed, k, local_of(a.param) / 16, rp, f);
  if (is_redirect(a) && r.p_success > 0) {
    // The one-touch shot from the receive point, against the opponents as they are when the
    // ball arrives (chasers closing in, goalie shifted), already reacting.
    FkState n = aimed;
    advance(n, ctx_of(a.param), r.t_arrival, nullptr);
    react(n, r.arrival, r.t_arrival);
    n.ball = r.arrival;
    n.in_play = true;
    RaceParams sp = race_;
    sp.opp.reaction_delay = std::max(0.0, race_.opp.reaction_delay - r.t_arrival);
    Kick shot{r.arrival, redirect_target(a), redirect_speed(), false};
    ++rollouts_;
    RaceResult sr = shot_race(n, shot, sp, f);
    RaceResult c = r;
    // Only a share of the one-touch shots is executed as planned (RaceParams::redirect_execution);
    // the rest counts as lost.
    const double ex = std::clamp(race_.redirect_execution, 0.0, 1.0);
    c.p_success = r.p_success * ex * sr.p_success;
    c.p_intercepted = r.p_intercepted + r.p_success * (ex * (sr.p_intercepted + sr.p_loose) + (1 - ex));
    c.p_out = r.p_out + r.p_success * ex * sr.p_out;
    c.p_loose = r.p_loose;
    c.t_arrival = r.t_arrival + sr.t_arrival;
    r = c;
  }
  if (p_hold < 1.0) {
    double lost = 1.0 - p_hold;
    r.p_success *= p_hold;
    r.p_out *= p_hold;
    r.p_loose *= p_hold;
    r.p_intercepted = r.p_intercepted * p_hold + lost;
    for (int j = 0; j < r.n; ++j) r.p_intercept[static_cast<std::size_t>(j)] *= p_hold;
  }
  m.key = key;
  m.r = r;
  m.aimed = aimed;
  return r;
}

void FreeKickDomain::race_outcomes(const Action& a, const FkState& s, Rng& rng, bool with_rewards, bool keep_kicked,
                                   std::vector<Outcome<FkState>>& out) const {
  RaceResult r = race_of(a, s);
  std::uint64_t key = memo_key(a, s);
  const FkState& base = memo_[key & (memo_.size() - 1)].aimed;
  const bool shot = owner_of(a.param) == kShoot || is_redirect(a);
  const Rewards& w = opp_.rewards;
  auto ended = [&](End e, double p, double rew) {
    if (p < 1e-4) return;
    FkState n = base;
    n.end = e;
    n.in_play = true;
    n.kicked = keep_kicked;
    n.t += r.t_arrival;
    out.push_back({n, p, with_rewards ? rew : 0.0, 1.0});
  };
  if (shot) {
    ended(End::kGoal, r.p_success, w.goal);
    ended(End::kSaved, r.p_intercepted + r.p_loose, w.saved);
    ended(End::kOut, r.p_out, w.out);
    return;
  }
  if (r.p_success >= 1e-4) {
    FkState n = base;
    int recv = local_of(a.param) / 16;
    advance(n, ctx_of(a.param), r.t_arrival, opt_.opp_samples > 0 ? &rng : nullptr);
    react(n, r.arrival, r.t_arrival);
    n.ball = r.arrival;
    n.holder = recv;
    Robot& rb = n.ours[static_cast<std::size_t>(recv)];
    Vec2 back = (base.ball - r.arrival);
    rb.pos = r.arrival + (back.norm() > 1e-9 ? Vec2(back.normalized()) : Vec2(1, 0)) * race_.reach;
    rb.vel.setZero();
    n.aim = angle_of(base.ball - r.arrival);  // it faces the passer after receiving
    n.aimed = false;
    n.in_play = true;
    n.passes += 1;
    n.dribbled = 0;
    n.kicked = keep_kicked;
    n.arrived = false;
    out.push_back({n, r.p_success, with_rewards ? w.pass : 0.0, 1.0});
  }
  ended(End::kIntercepted, r.p_intercepted, w.intercepted);
  ended(End::kOut, r.p_out, w.out);
  ended(End::kLoose, r.p_loose, w.loose);
}

void FreeKickDomain::terminal_states(const Action& a, const FkState& s, Rng& rng,
                                     std::vector<Outcome<FkState>>& out) const {
  const int ctx = ctx_of(a.param);
  switch (a.task) {
    case kRoutine: {
      FkState n = s;
      if (n.end == End::kNone) n.end = End::kLoose;  // resolved; the root is done either way
      out.push_back({n, 1, 0, 1});
      return;
    }
    case kKick: race_outcomes(a, s, rng, true, true, out); return;
    case kKickTo: race_outcomes(a, s, rng, false, true, out); return;
    case kPass:
    case kLob:
    case kShoot: race_outcomes(a, s, rng, false, false, out); return;
    case kTurn: {
      Kick k = kick_of(a, s);
      double tt = turn_time(s, k.heading());
      int n_samples = std::max(1, opt_.opp_samples);
      for (int i = 0; i < n_samples; ++i) {
        FkState n = s;
        advance(n, ctx, tt, opt_.opp_samples > 0 ? &rng : nullptr);
        n.aim = k.heading();
        n.aimed = true;
        out.push_back({n, 1, 0, 1});
      }
      return;
    }
    case kDash:
    case kMoveTo:
    case kDribble:
    case kFormation:
    case kPosition: {
      const bool formation = owner_of(a.param) == kFormation || a.task == kFormation || a.task == kPosition;
      int n_samples = std::max(1, opt_.opp_samples);
      for (int i = 0; i < n_samples; ++i) {
        FkState n = s;
        if (formation) {
          double rem = 0;
          slowest_teammate(ctx, s, &rem);
          advance(n, ctx, rem, opt_.opp_samples > 0 ? &rng : nullptr);
          n.formed = true;
        } else {
          int nd = std::max(1, opt_.dribble_dirs);
          double ang = nd == 1 ? 0.0 : (local_of(a.param) - (nd - 1) / 2.0) * (kPi / 4);
          Vec2 goal(rules_.rules().field.half_length(), 0);
          Vec2 dir = rotate((goal - s.ball).normalized(), ang);
          Robot& h = n.ours[static_cast<std::size_t>(s.holder)];
          Vec2 to = s.ball + dir * opt_.dribble_step;
          // Carrying the ball: half the normal limits.
          MotionLimits carry = race_.own;
          carry.acc *= 0.5;
          carry.vel *= 0.5;
          Robot tmp = h;
          tmp.pos = s.ball;
          double dt = run_time(tmp, to, carry);
          advance(n, ctx, dt, opt_.opp_samples > 0 ? &rng : nullptr);
          n.ball = to;
          h.pos = to - dir * race_.reach;
          h.vel.setZero();
          n.dribbled += opt_.dribble_step;
          n.aim = angle_of(dir);
          n.aimed = false;
        }
        // moveTo/dash end with "arrived"; their owners (Dribble, Position) hand a clean state up.
        n.arrived = (a.task == kDash || a.task == kMoveTo);
        out.push_back({n, 1, 0, 1});
      }
      return;
    }
    default: return;
  }
}

std::uint64_t FreeKickDomain::abstract_key(const Action& a, const FkState& s) const {
  if (a.task == kFreeKick) return 0;
  // Opponents are left out on purpose (they move at random in the model): states that differ
  // only by their random steps share a value. Ball and time are quantised.
  std::uint64_t h = mix(q(s.ball.x(), 0.05), q(s.ball.y(), 0.05));
  h = mix(h, q(s.t, 0.1));
  h = mix(h, q(s.aim, 0.05));
  h = mix(h, static_cast<std::uint64_t>(s.holder + 1) | (s.in_play ? 64u : 0u) | (s.formed ? 128u : 0u) |
                 (s.aimed ? 256u : 0u) | (s.kicked ? 512u : 0u) | (s.arrived ? 1024u : 0u) |
                 (static_cast<std::uint64_t>(s.passes) << 12) | (static_cast<std::uint64_t>(s.end) << 20));
  return h | 1;
}

std::string FreeKickDomain::name(const Action& a, const FkState& s) const {
  std::ostringstream o;
  o.setf(std::ios::fixed);
  o.precision(2);
  const int ctx = ctx_of(a.param);
  auto role_name = [&](int robot) -> std::string {
    if (ctx >= static_cast<int>(ctx_.size())) return std::to_string(robot);
    int role = ctx_[static_cast<std::size_t>(ctx)].role[static_cast<std::size_t>(robot)];
    if (role < 0) return "robot" + std::to_string(s.ours[static_cast<std::size_t>(robot)].id);
    return routine_of(ctx).roles[static_cast<std::size_t>(role)].name;
  };
  switch (a.task) {
    case kFreeKick: return "FreeKick";
    case kRoutine: return "Routine(" + routine_of(ctx).name + ")";
    case kPass:
    case kLob: {
      Kick k = kick_of(a, s);
      o << fk_task_name(a.task) << "(" << role_name(local_of(a.param) / 16) << "," << k.speed;
      if (is_redirect(a)) o << ",redirect y=" << redirect_target(a).y();
      o << ")";
      return o.str();
    }
    case kShoot: {
      Kick k = kick_of(a, s);
      o << "Shoot(y=" << k.target.y() << "," << k.speed << ")";
      return o.str();
    }
    case kKickTo:
    case kKick:
    case kTurn: {
      Kick k = kick_of(a, s);
      o << fk_task_name(a.task) << "(" << k.heading() << "," << k.speed << "," << (k.chip ? "chip" : "flat") << ")";
      return o.str();
    }
    case kDribble:
    case kMoveTo:
    case kDash:
    case kPosition:
    case kFormation: {
      if (owner_of(a.param) == kFormation || a.task == kPosition || a.task == kFormation) {
        if (a.task == kPosition) return "Position(" + routine_of(ctx).name + ")";
        if (a.task == kFormation) return "Formation";
        int i = local_of(a.param);
        const Vec2& t = ctx_[static_cast<std::size_t>(ctx)].target[static_cast<std::size_t>(i)];
        o << fk_task_name(a.task) << "(" << role_name(i) << "," << t.x() << "," << t.y() << ")";
        return o.str();
      }
      int nd = std::max(1, opt_.dribble_dirs);
      double ang = nd == 1 ? 0.0 : (local_of(a.param) - (nd - 1) / 2.0) * (kPi / 4);
      o << fk_task_name(a.task) << "(" << ang << ")";
      return o.str();
    }
    default: return fk_task_name(a.task);
  }
}

}  // namespace sslkit::plan
