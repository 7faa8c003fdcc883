#include "plan/controller.hpp"

#include <algorithm>
#include <chrono>

#include "core/time.hpp"
#include "model/ball_model.hpp"
#include "plan/formation.hpp"

namespace sslkit::plan {

namespace {

bool is_free(Referee::Command c, Team team) {
  if (team == BLUE) return c == Referee::DIRECT_FREE_BLUE || c == Referee::INDIRECT_FREE_BLUE;
  return c == Referee::DIRECT_FREE_YELLOW || c == Referee::INDIRECT_FREE_YELLOW;
}
bool is_stop_like(Referee::Command c) {
  return c == Referee::STOP || c == Referee::BALL_PLACEMENT_BLUE || c == Referee::BALL_PLACEMENT_YELLOW;
}
Team other(Team t) { return t == BLUE ? YELLOW : BLUE; }

}  // namespace

namespace {
ControllerOptions controller_options(ControllerOptions o) {
  if (!o.plan_dribbles) o.planner.search.dribble_dirs = 0;
  return o;
}
}  // namespace

Controller::Controller(const RoutineBook& book, const OpponentConfig& opp, ControllerOptions opt)
    : book_(book), opp_(opp), opt_(controller_options(std::move(opt))), planner_(book_, opp_, opt_.rules, opt_.planner) {}

const char* Controller::phase() const {
  switch (phase_) {
    case Phase::kIdle: return "idle";
    case Phase::kPrepare: return "prepare";
    case Phase::kExecute: return "execute";
    case Phase::kPlay: return "play";
    case Phase::kDone: return "done";
    case Phase::kDefend: return "defend";
  }
  return "?";
}

Controller::View Controller::view(const WorldState& world, const Referee* ref) const {
  View v;
  // Attacking frame: we attack +x. If our half is the positive one, mirror the field frame.
  bool mirror = false;
  if (ref && ref->has_blue_team_on_positive_half())
    mirror = (opt_.team == BLUE) == ref->blue_team_on_positive_half();
  const double sgn = mirror ? -1.0 : 1.0;
  auto P = [&](const Vector2& p) { return Vec2(sgn * double{p.x()}, sgn * double{p.y()}); };
  if (world.balls_size() > 0) {
    const BallState& b = world.balls(0);
    v.s.ball = Vec2(sgn * double{b.pos().x()}, sgn * double{b.pos().y()});
    v.ball3 = Vec3(v.s.ball.x(), v.s.ball.y(), b.pos().z());
    v.ball_vel3 = Vec3(sgn * double{b.vel().x()}, sgn * double{b.vel().y()}, b.vel().z());
  }
  int goalie_id = -1;
  if (ref) {
    const Referee::TeamInfo& ti = opt_.team == BLUE ? ref->blue() : ref->yellow();
    goalie_id = static_cast<int>(ti.goalkeeper());
  }
  // Robots sorted by id so that every choice downstream is independent of the input order.
  std::vector<const RobotState*> ours, theirs;
  for (const auto& r : world.robots()) {
    if (r.id().team() == opt_.team) ours.push_back(&r);
    else if (r.id().team() == other(opt_.team)) theirs.push_back(&r);
  }
  auto by_id = [](const RobotState* a, const RobotState* b) { return a->id().id() < b->id().id(); };
  std::sort(ours.begin(), ours.end(), by_id);
  std::sort(theirs.begin(), theirs.end(), by_id);
  auto fill = [&](const std::vector<const RobotState*>& src, std::array<Robot, kMaxRobots>& dst,
                  std::vector<std::uint32_t>& ids) {
    int n = 0;
    for (const RobotState* r : src) {
      if (n >= kMaxRobots) break;
      Robot& d = dst[static_cast<std::size_t>(n++)];
      d.pos = P(r->pos());
      d.vel = P(r->vel());
      d.theta = wrap_angle(double{r->orientation()} + (mirror ? kPi : 0.0));
      d.id = r->id().id();
      ids.push_back(d.id);
    }
    return n;
  };
  v.s.n_ours = fill(ours, v.s.ours, v.our_ids);
  v.s.n_theirs = fill(theirs, v.s.theirs, v.their_ids);
  for (int i = 0; i < v.s.n_ours; ++i)
    if (static_cast<int>(v.s.ours[static_cast<std::size_t>(i)].id) == goalie_id) v.goalie = i;
  if (ref) {
    int their_goalie = static_cast<int>((opt_.team == BLUE ? ref->yellow() : ref->blue()).goalkeeper());
    for (int j = 0; j < v.s.n_theirs; ++j)
      if (static_cast<int>(v.s.theirs[static_cast<std::size_t>(j)].id) == their_goalie) v.s.goalie_theirs = j;
  }
  // The place kicker: kept while it is on the field, else the nearest non-goalie to the ball.
  int kicker = -1;
  double best = 1e18;
  for (int i = 0; i < v.s.n_ours; ++i) {
    const Robot& r = v.s.ours[static_cast<std::size_t>(i)];
    if (static_cast<int>(r.id) == kicker_id_) {
      kicker = i;
      break;
    }
    if (i == v.goalie) continue;
    double d = (r.pos - v.s.ball).squaredNorm();
    if (d < best) best = d, kicker = i;
  }
  v.s.place_kicker = v.s.holder = kicker;
  if (kicker >= 0) v.s.aim = v.s.ours[static_cast<std::size_t>(kicker)].theta;
  if (opt_.commanded_velocity)
    for (int i = 0; i < v.s.n_ours; ++i) {
      Robot& r = v.s.ours[static_cast<std::size_t>(i)];
      if (r.id < cmd_vel_.size() && cmd_t_[r.id] > 0 && now_ - cmd_t_[r.id] <= opt_.commanded_velocity_age)
        r.vel = cmd_vel_[r.id];
    }
  return v;
}

void Controller::decide(const View& v, bool full, bool final_kick) {
  FkState s = v.s;
  const auto t0 = std::chrono::steady_clock::now();
  if (full || top_.empty()) {
    planner_.set_budget(full ? opt_.choice_nodes : opt_.refine_nodes, 0);
    decision_ = planner_.decide(s, v.goalie);
    top_.clear();
    if (decision_.valid && opt_.lock_routine) {
      // Refinement stays within the chosen routine: teammates switching routines from frame
      // to frame never reach any formation.
      top_.push_back(decision_.routine);
    } else {
      for (const auto& a : decision_.alternatives) {
        if (static_cast<int>(top_.size()) >= opt_.refine_top) break;
        top_.push_back(book_.find(a.routine));
      }
    }
  } else if (final_kick) {
    // About to commit the place kicker: the full budget, within the refined routines.
    planner_.set_budget(opt_.choice_nodes, 0);
    decision_ = planner_.decide(s, v.goalie, &top_);
  } else {
    planner_.set_budget(opt_.refine_nodes, 0);
    decision_ = planner_.decide(s, v.goalie, &top_);
  }
  think_ = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  have_decision_ = true;
  if (decision_.valid && decision_.is_kick) {
    int r = FreeKickDomain::local_of(decision_.first.param) / 16;
    if (decision_.first.task != kShoot && r < v.s.n_ours) receiver_id_ = static_cast<int>(v.s.ours[static_cast<std::size_t>(r)].id);
    else receiver_id_ = -1;
  }
}

Plan Controller::make_plan(const View& v, const char* phase) const {
  Plan p;
  p.set_team(opt_.team);
  p.set_phase(phase);
  const Decision& d = have_follow_ ? follow_ : decision_;
  if (d.valid) {
    p.set_routine(d.routine_name);
    p.set_routine_index(d.routine);
    for (const auto& b : d.branch_names) p.add_branch(b);
    p.set_expected_value(static_cast<float>(d.value));
    for (const auto& o : d.outcomes) {
      auto* x = p.add_outcomes();
      x->set_name(o.name);
      x->set_probability(static_cast<float>(o.p));
    }
  }
  for (const auto& a : decision_.alternatives) {
    auto* x = p.add_alternatives();
    x->set_routine(a.routine);
    x->set_expected_value(static_cast<float>(a.value));
  }
  if (kicker_id_ >= 0) p.set_kicker(static_cast<std::uint32_t>(kicker_id_));
  if (opp_.initial.forced()) p.set_initial_action(opp_.initial.describe());
  p.set_rollouts(d.rollouts);
  if (opt_.timing) p.set_think_time(static_cast<float>(think_));
  (void)v;
  return p;
}

std::vector<Obstacle> Controller::obstacles(const View& v, int self, bool ball_keep_out) const {
  std::vector<Obstacle> o;
  for (int i = 0; i < v.s.n_ours; ++i)
    if (i != self) o.push_back({v.s.ours[static_cast<std::size_t>(i)].pos, 0.09});
  for (int j = 0; j < v.s.n_theirs; ++j) o.push_back({v.s.theirs[static_cast<std::size_t>(j)].pos, 0.09});
  // The ball as an obstacle whose clearance circle is the STOP distance plus a robot radius
  // (avoid_obstacles adds clearance - 0.09 to the radius).
  if (ball_keep_out) o.push_back({v.s.ball, opt_.rules.stop_distance + 0.09 - opt_.skills.clearance + 0.09});
  return o;
}

void Controller::command(const View& v, int i, const SkillCommand& c, Output& out) const {
  const Robot& r = v.s.ours[static_cast<std::size_t>(i)];
  Vec2 rf = to_robot_frame(c.motion.vel, r.theta);
  RobotCommand* rc = nullptr;
  for (auto& x : *out.commands.mutable_commands())
    if (x.id() == r.id) rc = &x;
  if (!rc) return;
  if (r.id < cmd_vel_.size()) cmd_vel_[r.id] = c.motion.vel, cmd_t_[r.id] = now_;
  rc->set_vel_forward(static_cast<float>(rf.x()));
  rc->set_vel_left(static_cast<float>(rf.y()));
  rc->set_vel_angular(static_cast<float>(c.motion.angular));
  rc->set_kick(c.kick == KickType::kFlat ? KICK_FLAT : c.kick == KickType::kChip ? KICK_CHIP : KICK_NONE);
  rc->set_kick_speed(c.kick == KickType::kNone ? 0.0f : static_cast<float>(c.kick_speed));
  rc->set_dribbler(static_cast<float>(c.dribbler));
}

void Controller::act_idle(const View& v, Output& out, bool stop) {
  SkillParams p = opt_.skills;
  p.max_speed = opt_.rules.stop_max_speed;
  for (int i = 0; i < v.s.n_ours; ++i) {
    const Robot& r = v.s.ours[static_cast<std::size_t>(i)];
    SkillCommand c;
    Vec2 d = r.pos - v.s.ball;
    // During STOP nobody may be within 0.5 m of the ball: step away from it.
    if (stop && d.norm() < opt_.rules.stop_distance + 0.1) {
      Vec2 to = v.s.ball + (d.norm() > 1e-6 ? Vec2(d.normalized()) : Vec2(-1, 0)) * (opt_.rules.stop_distance + 0.2);
      c.motion = move_to(r, to, r.theta, obstacles(v, i, false), p);
    }
    command(v, i, c, out);
  }
}

void Controller::act_defend(const View& v, Output& out, bool stop) {
  DefenseInput in;
  in.ball = v.s.ball;
  in.field = opt_.rules.field;
  in.keep_out = RuleChecker(opt_.rules).keep_out_radius();
  for (int j = 0; j < v.s.n_theirs; ++j) in.attackers.push_back(v.s.theirs[static_cast<std::size_t>(j)].pos);
  auto pos = defense_positions(opp_.defense, in, v.s.n_ours);
  std::vector<Vec2> robots, spots;
  std::vector<int> idx;
  int goalie_spot = -1;
  for (std::size_t k = 0; k < pos.size(); ++k) {
    if (pos[k].role == DefenseRole::kGoalie && v.goalie >= 0) goalie_spot = static_cast<int>(k);
    else spots.push_back(pos[k].pos);
  }
  for (int i = 0; i < v.s.n_ours; ++i)
    if (!(i == v.goalie && goalie_spot >= 0)) robots.push_back(v.s.ours[static_cast<std::size_t>(i)].pos), idx.push_back(i);
  auto as = assign_positions(robots, spots);
  SkillParams p = opt_.skills;
  if (stop) p.max_speed = opt_.rules.stop_max_speed;
  auto face_ball = [&](const Vec2& at) { return angle_of(v.s.ball - at); };
  for (int i = 0; i < v.s.n_ours; ++i) {
    const Robot& r = v.s.ours[static_cast<std::size_t>(i)];
    Vec2 target = r.pos;
    if (i == v.goalie && goalie_spot >= 0) target = pos[static_cast<std::size_t>(goalie_spot)].pos;
    for (std::size_t k = 0; k < idx.size(); ++k)
      if (idx[k] == i && as[k] >= 0) target = spots[static_cast<std::size_t>(as[k])];
    SkillCommand c;
    c.motion = move_to(r, target, face_ball(target), obstacles(v, i, true), p);
    command(v, i, c, out);
  }
}

void Controller::act_prepare(const View& v, Output& out) {
  const RoutineContext* ctx = nullptr;
  if (decision_.valid) ctx = &planner_.domain().contexts()[static_cast<std::size_t>(decision_.context)];
  SkillParams p = opt_.skills;
  p.max_speed = opt_.rules.stop_max_speed;
  for (int i = 0; i < v.s.n_ours; ++i) {
    const Robot& r = v.s.ours[static_cast<std::size_t>(i)];
    SkillCommand c;
    if (i == v.s.place_kicker) {
      // Wait outside the STOP circle, behind the ball on the planned kick line.
      double h = decision_.is_kick ? aim_heading(v.s.ball, decision_.kick.target)
                                   : angle_of(Vec2(opt_.rules.field.half_length(), 0) - v.s.ball);
      Vec2 wait = v.s.ball - unit(h) * (opt_.rules.stop_distance + 0.12);
      c.motion = move_to(r, wait, h, obstacles(v, i, true), p);
    } else if (i == v.goalie) {
      Vec2 home(-opt_.rules.field.half_length() + 0.2, 0);
      c.motion = move_to(r, home, angle_of(v.s.ball - home), obstacles(v, i, true), p);
    } else if (ctx && ctx->role[static_cast<std::size_t>(i)] >= 0) {
      Vec2 to = ctx->start[static_cast<std::size_t>(i)];
      c.motion = move_to(r, to, angle_of(v.s.ball - to), obstacles(v, i, true), p);
    }
    command(v, i, c, out);
  }
}

void Controller::act_execute(const View& v, Output& out) {
  const RoutineContext* ctx = nullptr;
  if (decision_.valid) ctx = &planner_.domain().contexts()[static_cast<std::size_t>(decision_.context)];
  const double since = v.s.t;
  for (int i = 0; i < v.s.n_ours; ++i) {
    const Robot& r = v.s.ours[static_cast<std::size_t>(i)];
    SkillCommand c;
    if (i == v.s.place_kicker) {
      if (decision_.valid && decision_.is_kick) {
        SkillParams kp = opt_.skills;
        kp.turn_with_ball = false;  // the restart kick is its first and only touch
        c = kick_ball(r, v.s.ball, decision_.kick.target, decision_.kick.speed,
                      decision_.kick.chip ? KickType::kChip : KickType::kFlat, obstacles(v, i, false), kp);
      } else {
        // Waiting for the formation (Position) or no legal branch: stand ready behind the ball
        // facing the goal; the planner turns this into a kick before the deadline.
        double h = angle_of(Vec2(opt_.rules.field.half_length(), 0) - v.s.ball);
        auto obs = obstacles(v, i, false);
        obs.push_back({v.s.ball, 0.12});  // never bump the ball while waiting (double touch)
        c.motion = move_to(r, v.s.ball - unit(h) * (opt_.skills.approach + 0.1), h, obs, opt_.skills);
      }
    } else if (i == v.goalie) {
      Vec2 home(-opt_.rules.field.half_length() + 0.2, 0);
      c.motion = move_to(r, home, angle_of(v.s.ball - home), obstacles(v, i, false), opt_.skills);
    } else if (ctx && ctx->role[static_cast<std::size_t>(i)] >= 0) {
      auto ii = static_cast<std::size_t>(i);
      Vec2 to = since >= ctx->delay[ii] ? ctx->target[ii] : ctx->start[ii];
      double face = angle_of(v.s.ball - to);
      // The receiver of a planned one-touch shot waits facing the goal.
      if (static_cast<int>(r.id) == receiver_id_ && decision_.valid && decision_.is_kick &&
          FreeKickDomain::is_redirect(decision_.first))
        face = angle_of(planner_.domain().redirect_target(decision_.first) - to);
      // Runners keep off the ball until it is in play: a runner crossing it put the ball in
      // play while the kicker waited (Position), then the kicker's touch was a double touch.
      auto obs = obstacles(v, i, false);
      obs.push_back({v.s.ball, 0.12});
      c.motion = move_to(r, to, face, obs, opt_.skills);
    }
    command(v, i, c, out);
  }
}

void Controller::act_play(const View& v, Output& out) {
  // The same ball model as the planner's races.
  BallTrajectory traj = BallTrajectory::from_state(v.ball3, v.ball_vel3, opt_.planner.race.ball);
  // After the holder's follow-up decision the domain holds that decision's contexts only.
  const Decision& d = have_follow_ ? follow_ : decision_;
  const auto& contexts = planner_.domain().contexts();
  const RoutineContext* ctx = nullptr;
  if (d.valid && d.context >= 0 && d.context < static_cast<int>(contexts.size()))
    ctx = &contexts[static_cast<std::size_t>(d.context)];
  for (int i = 0; i < v.s.n_ours; ++i) {
    const Robot& r = v.s.ours[static_cast<std::size_t>(i)];
    SkillCommand c;
    bool holder = static_cast<int>(r.id) == holder_id_;
    if (holder && have_follow_ && follow_.valid && follow_.is_kick) {
      c = kick_ball(r, v.s.ball, follow_.kick.target, follow_.kick.speed,
                    follow_.kick.chip ? KickType::kChip : KickType::kFlat, obstacles(v, i, false), opt_.skills);
    } else if (static_cast<int>(r.id) == receiver_id_ && holder_id_ < 0 && decision_.valid &&
               FreeKickDomain::is_redirect(decision_.first)) {
      // One-touch: meet the pass facing the goal, kicker armed.
      const FreeKickDomain& dom = planner_.domain();
      c = redirect(r, traj, dom.redirect_target(decision_.first), dom.redirect_speed(), obstacles(v, i, false),
                   opt_.skills);
    } else if (static_cast<int>(r.id) == receiver_id_ || holder) {
      c = receive(r, traj, obstacles(v, i, false), opt_.skills);
    } else if (i == v.goalie) {
      Vec2 home(-opt_.rules.field.half_length() + 0.2, 0);
      c.motion = move_to(r, home, angle_of(v.s.ball - home), obstacles(v, i, false), opt_.skills);
    } else if (ctx && ctx->role[static_cast<std::size_t>(i)] >= 0 && static_cast<int>(r.id) != kicker_id_) {
      Vec2 to = ctx->target[static_cast<std::size_t>(i)];
      c.motion = move_to(r, to, angle_of(v.s.ball - to), obstacles(v, i, false), opt_.skills);
    }
    command(v, i, c, out);
  }
}

void Controller::finish(const View& v, const std::string& result, Output& out) {
  result_ = result;
  phase_ = Phase::kDone;
  Plan p = make_plan(v, "done");
  auto* o = p.add_outcomes();
  o->set_name("result:" + result);
  o->set_probability(1.0f);
  out.plans.push_back(p);
}

Controller::Output Controller::step(const WorldState& world, const Referee* ref, double t) {
  Output out;
  out.commands.set_team(opt_.team);
  now_ = t;
  View v = view(world, ref);
  // One command per robot, by id, even for robots with nothing to do (zero velocity).
  for (int i = 0; i < v.s.n_ours; ++i) {
    auto* c = out.commands.add_commands();
    c->set_id(v.s.ours[static_cast<std::size_t>(i)].id);
    c->set_vel_forward(0);
    c->set_vel_left(0);
    c->set_vel_angular(0);
    c->set_kick(KICK_NONE);
    c->set_kick_speed(0);
    c->set_dribbler(0);
  }
  if (!ref || world.balls_size() == 0 || v.s.n_ours == 0) return out;
  const Referee::Command cmd = ref->command();
  const bool ours_now = is_free(cmd, opt_.team);
  const bool theirs_now = is_free(cmd, other(opt_.team));
  const bool next_ours = is_stop_like(cmd) && ref->has_next_command() && is_free(ref->next_command(), opt_.team);
  const bool next_theirs =
      is_stop_like(cmd) && ref->has_next_command() && is_free(ref->next_command(), other(opt_.team));
  const bool new_command = !counter_valid_ || ref->command_counter() != counter_;
  if (cmd == Referee::HALT) return out;  // everything stands still

  // A new referee command ends a running play.
  if (new_command && (phase_ == Phase::kExecute || phase_ == Phase::kPlay) && !ours_now) finish(v, "stopped", out);

  if (ours_now) {
    if (new_command) {
      // A restart not seen during STOP: the set-up is observed at the choice.
      if (phase_ != Phase::kPrepare) planner_.domain().set_formation(std::nullopt);
      counter_ = ref->command_counter();
      counter_valid_ = true;
      t_command_ = us_to_s(static_cast<std::int64_t>(ref->command_timestamp()));
      ball_at_command_ = v.s.ball;
      phase_ = Phase::kExecute;
      result_.clear();
      have_follow_ = false;
      holder_id_ = -1;
      locked_ = false;
      executed_ = false;
      if (v.s.place_kicker >= 0) kicker_id_ = static_cast<int>(v.s.ours[static_cast<std::size_t>(v.s.place_kicker)].id);
    }
    if (phase_ == Phase::kDone) return out;
    v.s.t = std::max(0.0, t - t_command_);
    if (phase_ == Phase::kExecute) {
      // In play once the ball moved 0.05 m (or a kick was detected).
      if ((v.s.ball - ball_at_command_).norm() > opt_.rules.ball_in_play_distance || world.has_kick()) {
        phase_ = Phase::kPlay;
        t_kick_ = t;
        out.plans.push_back(make_plan(v, "execute"));
      } else if (locked_) {
        // Committed to a kick: the place kicker is lining it up; re-planning now would only
        // make it dither between near-equal options.
        act_execute(v, out);
        return out;
      } else {
        bool first = !have_decision_ || top_.empty();
        // The defence has set up: one full choice at the command, refinement afterwards.
        decide(v, !executed_);
        executed_ = true;
        if (decision_.valid && decision_.is_kick) {
          decide(v, false, true);
          if (decision_.valid && decision_.is_kick) locked_ = true;
        }
        std::string key = decision_.routine_name + "|" + (decision_.branch_names.size() > 1 ? decision_.branch_names[1] : "");
        if (first || key != last_key_) out.plans.push_back(make_plan(v, "execute"));
        last_key_ = key;
        act_execute(v, out);
        return out;
      }
    }
    // Play: resolution first.
    const Field& f = opt_.rules.field;
    if (v.s.ball.x() > f.half_length() && std::abs(v.s.ball.y()) < f.goal_width / 2) {
      finish(v, "goal", out);
      return out;
    }
    if (!f.in_field(v.s.ball)) {
      finish(v, "out", out);
      return out;
    }
    double ball_speed = v.ball_vel3.head<2>().norm();
    // A ball on one of our dribblers is ours even with an opponent next to it: a defender
    // cannot take a held ball off the dribbler (lib/sim; the referee ends the play if it
    // does win it). Giving up here switched the holder's dribbler off while it turned to
    // shoot: 277 of 434 receptions on seed 1 (s6-tackle note) ended with our own release.
    bool ours_held = false;
    for (int i = 0; i < v.s.n_ours; ++i)
      if (ball_on_dribbler(v.s.ours[static_cast<std::size_t>(i)], v.s.ball)) ours_held = true;
    for (int j = 0; j < v.s.n_theirs && !ours_held; ++j)
      if ((v.s.theirs[static_cast<std::size_t>(j)].pos - v.s.ball).norm() < 0.15 && ball_speed < 1.0) {
        finish(v, "intercepted", out);
        return out;
      }
    if (t - t_kick_ > opt_.play_timeout) {
      finish(v, "timeout", out);
      return out;
    }
    // A teammate other than the place kicker controls the ball: plan its follow-up once.
    if (holder_id_ < 0) {
      for (int i = 0; i < v.s.n_ours; ++i) {
        const Robot& r = v.s.ours[static_cast<std::size_t>(i)];
        if (static_cast<int>(r.id) == kicker_id_) continue;
        if (((r.pos - v.s.ball).norm() < 0.15 && ball_speed < 1.0) || ball_on_dribbler(r, v.s.ball)) {
          holder_id_ = static_cast<int>(r.id);
          FkState s = v.s;
          s.in_play = true;
          s.passes = 1;
          s.holder = i;
          s.place_kicker = -1;
          for (int k = 0; k < s.n_ours; ++k)
            if (static_cast<int>(s.ours[static_cast<std::size_t>(k)].id) == kicker_id_) s.place_kicker = k;
          s.aim = r.theta;
          s.t = t - t_command_;
          planner_.set_budget(opt_.refine_nodes, 0);
          std::vector<int> only{decision_.routine};
          follow_ = planner_.decide(s, v.goalie, decision_.routine >= 0 ? &only : nullptr);
          have_follow_ = true;
          out.plans.push_back(make_plan(v, "play"));
        }
      }
    }
    act_play(v, out);
    return out;
  }

  if (next_ours) {
    if (phase_ != Phase::kPrepare) {
      phase_ = Phase::kPrepare;
      have_decision_ = false;
      top_.clear();
      kicker_id_ = -1;
      View w = view(world, ref);
      if (w.s.place_kicker >= 0) kicker_id_ = static_cast<int>(w.s.ours[static_cast<std::size_t>(w.s.place_kicker)].id);
      v = w;
      // The defence set-up for the learned tables, as the restart is first seen.
      planner_.domain().set_formation(observe_formation(w.s, opt_.rules.field).key());
    }
    v.s.t = 0;  // the clock starts with the free-kick command
    bool first = !have_decision_;
    decide(v, first);
    std::string key = decision_.routine_name + "|" + (decision_.branch_names.size() > 1 ? decision_.branch_names[1] : "");
    if (first || key != last_key_) out.plans.push_back(make_plan(v, "prepare"));
    last_key_ = key;
    act_prepare(v, out);
    return out;
  }

  if (theirs_now || next_theirs) {
    phase_ = Phase::kDefend;
    act_defend(v, out, !theirs_now);
    return out;
  }
  if (phase_ != Phase::kDone || new_command) phase_ = Phase::kIdle;
  act_idle(v, out, is_stop_like(cmd));
  return out;
}

}  // namespace sslkit::plan
