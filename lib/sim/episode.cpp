#include "sim/episode.hpp"

#include <algorithm>
#include <cmath>

namespace sslkit::sim {

Episode::Episode(EpisodeConfig cfg, Controller blue, Controller yellow)
    : cfg_(std::move(cfg)), world_(cfg_.world), referee_(cfg_.referee) {
  ctrl_[static_cast<int>(TeamColor::kBlue)] = std::move(blue);
  ctrl_[static_cast<int>(TeamColor::kYellow)] = std::move(yellow);
  control_every_ = std::max<std::int64_t>(1, std::llround(cfg_.control_period / world_.dt()));
}

void Episode::control() {
  for (int t = 0; t < 2; ++t) {
    if (!ctrl_[t]) continue;
    TeamCommands& c = cmds_[t];
    c.set_mask = 0;
    TeamColor team = static_cast<TeamColor>(t);
    ctrl_[t](world_, referee_, team, c);
    for (std::uint32_t id = 0; id < kMaxRobotsPerTeam; ++id) {
      if (!(c.set_mask & (1u << id))) continue;
      int idx = world_.find(team, id);
      if (idx >= 0) world_.set_command(idx, c.cmd[id]);
    }
  }
}

bool Episode::step() {
  if (!started_) {
    started_ = true;
    t0_ = world_.time();
    referee_.start(world_);
  }
  if (referee_.ended() || world_.time() - t0_ >= cfg_.max_duration) return false;
  if (step_count_ % control_every_ == 0) control();
  ++step_count_;
  world_.step();
  referee_.update(world_);
  if (on_step) on_step(world_, referee_);
  return !referee_.ended();
}

EpisodeResult Episode::run() {
  while (step()) {
  }
  return result();
}

EpisodeResult Episode::result() const {
  EpisodeResult r;
  r.outcome = referee_.outcome();
  if (r.outcome == Outcome::kNone && started_) r.outcome = Outcome::kTimeout;
  r.duration = world_.time() - t0_;
  r.time_to_kick = referee_.in_play_time() > 0 ? referee_.in_play_time() - referee_.free_kick_time() : 0;
  r.kicker = referee_.kicker();
  r.steps = world_.steps();
  r.score_blue = referee_.score(TeamColor::kBlue);
  r.score_yellow = referee_.score(TeamColor::kYellow);
  return r;
}

void setup_free_kick(World& w, const RefereeModel& ref, const FreeKickSetup& s, Rng& rng) {
  const Field& f = w.field();
  const TeamColor att = s.kicking, def = opponent(s.kicking);
  const int attack_side = -ref.own_goal_side(att);
  const Vec2 goal = f.goal_center(attack_side);
  w.teleport_ball(Vec3(s.ball.x(), s.ball.y(), 0));
  auto jit = [&] { return Vec2(rng.uniform(-s.jitter, s.jitter), rng.uniform(-s.jitter, s.jitter)); };
  auto inside = [&](Vec2 p) {
    p.x() = std::clamp(p.x(), -f.half_length() + 0.15, f.half_length() - 0.15);
    p.y() = std::clamp(p.y(), -f.half_width() + 0.15, f.half_width() - 0.15);
    return p;
  };
  auto away_from_ball = [&](Vec2 p, double d) {
    Vec2 r = p - s.ball;
    if (r.norm() < d) p = s.ball + (r.norm() > 1e-6 ? Vec2(r.normalized()) : Vec2(-1, 0)) * d;
    return p;
  };
  std::vector<Vec2> placed;
  auto free_spot = [&](Vec2 p) {
    // Nudge until no robot overlaps (0.2 m apart).
    for (int tries = 0; tries < 50; ++tries) {
      bool ok = true;
      for (const Vec2& q : placed)
        if ((q - p).norm() < 0.2) ok = false;
      if (ok) break;
      p += Vec2(rng.uniform(-0.15, 0.15), rng.uniform(-0.15, 0.15));
    }
    placed.push_back(p);
    return p;
  };
  // Attackers: one behind the ball, the rest spread towards the goal.
  for (int i = 0; i < s.attackers; ++i) {
    Vec2 p;
    if (i == 0) {
      p = s.ball - (goal - s.ball).normalized() * 0.3;
    } else {
      double x = attack_side * f.half_length() * (0.2 + 0.15 * ((i - 1) % 4));
      double y = f.half_width() * (((i % 2) ? 0.55 : -0.55) * (0.5 + 0.5 * ((i / 2) % 2)));
      p = away_from_ball(inside(Vec2(x, y) + jit()), 0.3);
    }
    p = free_spot(inside(p));
    w.add_robot(att, static_cast<std::uint32_t>(i), p, angle_of(goal - p));
  }
  // Defenders: goalie, blocker, wall, then zonal spots, all >= 0.6 m from the ball.
  for (int i = 0; i < s.defenders; ++i) {
    Vec2 p;
    Vec2 dir = (goal - s.ball).normalized();
    if (i == 0) {
      p = goal - Vec2(attack_side * 0.15, 0);
    } else if (i == 1) {
      p = s.ball + dir * 0.65;
    } else if (i <= 3) {
      p = goal - Vec2(attack_side * (f.penalty_area_depth + 0.2), (i == 2 ? 0.25 : -0.25));
    } else {
      p = goal - Vec2(attack_side * f.half_length() * 0.5, 0) + Vec2(0, (i % 2 ? 1 : -1) * f.half_width() * 0.4) + jit();
    }
    p = free_spot(inside(away_from_ball(p, 0.65)));
    w.add_robot(def, static_cast<std::uint32_t>(i), p, angle_of(s.ball - p));
  }
}

}  // namespace sslkit::sim
