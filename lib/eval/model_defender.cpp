#include "eval/model_defender.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <vector>

#include "core/rng.hpp"
#include "model/intercept.hpp"
#include "plan/race.hpp"

namespace sslkit::eval {

sim::RobotSpec defender_spec(const DefenseModel& m, sim::RobotSpec base) {
  base.acc = m.defense.reaction.acc;
  base.brake = std::max(m.defense.reaction.acc, base.brake);
  base.vel_max = m.defense.reaction.vel;
  return base;
}

namespace {

// Per-kick state of one defending team.
struct DefenderState {
  std::shared_ptr<const DefenseModel> model;
  std::uint32_t goalie_id = 0;
  std::array<Vec2, sim::kMaxRobotsPerTeam> jitter{};  // defender frame [m]
  std::vector<int> slot_of;      // per own robot (in `ids` order): index into positions
  std::vector<std::uint32_t> ids;
  std::size_t n_positions = 0;
  // Interception cache: recomputed every 0.2 s, or 50 ms after the ball got a new trajectory.
  double icpt_traj_t0 = -1, icpt_time = -1;
  std::vector<Interception> icpt;
};

constexpr double kStopSpeed = 1.5;  // [m/s] rules: during STOP

std::shared_ptr<DefenderState> make_state(std::shared_ptr<const DefenseModel> model, std::uint64_t seed,
                                          std::uint32_t goalie_id) {
  auto st = std::make_shared<DefenderState>();
  st->model = std::move(model);
  st->goalie_id = goalie_id;
  Rng rng(seed);
  for (auto& j : st->jitter) j = Vec2(rng.normal(0, st->model->position_sigma), rng.normal(0, st->model->position_sigma));
  return st;
}

// Computes every robot's target; calls emit(robot, target, max_speed).
template <class Emit>
void defend(DefenderState* st, const sim::World& w, const sim::RefereeModel& ref, sim::TeamColor team, Emit&& emit) {
  {
    const DefenseModel& m = *st->model;
    const Field& f = w.field();
    // Defender frame: our (defended) goal at -x.
    const double k = -static_cast<double>(ref.own_goal_side(team));
    auto to_def = [k](const Vec2& p) { return Vec2(k * p); };
    auto to_field = [k](const Vec2& p) { return Vec2(k * p); };

    const Vec2 ball_f = w.ball().pos.head<2>();
    plan::DefenseInput in;
    in.ball = to_def(ball_f);
    in.field = f;
    // The keep-out distance (until the ball is in play) is applied below, after the
    // jitter; plan::defense_positions gets 0 (its own push can recurse without end
    // when the ball is within ~1.2 m of the 2017 defence area: reported to lib/plan).
    const double keep_out = ref.config().rules.defender_distance + f.max_robot_radius;
    in.keep_out = 0.0;
    std::vector<const sim::SimRobot*> mine;
    for (const auto& r : w.robots()) {
      if (!r.present) continue;
      if (r.team == team) mine.push_back(&r);
      else in.attackers.push_back(to_def(r.pos));
    }
    // Goalie first, so it gets the goalie slot.
    std::stable_sort(mine.begin(), mine.end(), [&](const sim::SimRobot* a, const sim::SimRobot* b) {
      return (a->id == st->goalie_id) > (b->id == st->goalie_id);
    });
    auto positions = plan::defense_positions(m.defense, in, static_cast<int>(mine.size()));

    // (Re)assign robots to slots when the set of robots or slots changes.
    std::vector<std::uint32_t> ids;
    for (const auto* r : mine) ids.push_back(r->id);
    if (ids != st->ids || positions.size() != st->n_positions) {
      std::vector<Vec2> rp, pp;
      for (const auto* r : mine) rp.push_back(to_def(r->pos));
      for (const auto& p : positions) pp.push_back(p.pos);
      st->slot_of = plan::assign_positions(rp, pp);
      // The goalie slot (index 0 when enabled) belongs to the goalie robot.
      if (m.defense.goalie.enabled && !positions.empty() && !mine.empty() && mine[0]->id == st->goalie_id) {
        for (auto& s : st->slot_of)
          if (s == 0) s = st->slot_of[0];
        st->slot_of[0] = 0;
      }
      st->ids = ids;
      st->n_positions = positions.size();
    }

    const bool in_play = ref.ball_in_play();
    const double since = in_play ? w.time() - ref.in_play_time() : -1;
    const bool reacting = in_play && since >= m.defense.reaction.delay;
    const double max_speed = ref.phase() == sim::RefPhase::kStop ||
                                     ref.phase() == sim::RefPhase::kStopAfterPlacement
                                 ? kStopSpeed
                                 : 1e9;

    // Slot target of robot i in field coordinates (with the per-kick jitter).
    auto slot_target = [&](std::size_t i) -> Vec2 {
      int s = i < st->slot_of.size() ? st->slot_of[i] : -1;
      Vec2 p = s >= 0 && s < static_cast<int>(positions.size()) ? positions[static_cast<std::size_t>(s)].pos
                                                                 : to_def(mine[i]->pos);
      p += st->jitter[mine[i]->id % sim::kMaxRobotsPerTeam];
      if (!in_play) {
        // Jitter never breaks the keep-out distance.
        Vec2 d = p - in.ball;
        if (d.norm() < keep_out) p = in.ball + (d.norm() > 1e-9 ? Vec2(d.normalized()) : Vec2(-1, 0)) * keep_out;
      }
      return to_field(p);
    };

    // Interceptions of the moving ball (after the reaction delay only).
    const auto& traj = w.trajectory();
    const double t_now = w.time() - w.trajectory_start();
    const bool ball_moving = w.ball().held_by < 0 && !w.ball().at_rest;
    if (reacting && ball_moving &&
        (st->icpt.size() != mine.size() || w.time() - st->icpt_time > 0.2 ||
         (st->icpt_traj_t0 != w.trajectory_start() && w.time() - st->icpt_time > 0.05))) {
      // A new trajectory (kick, bounce) is seen within 50 ms; pushes and bounces that
      // restart it every step do not make the defenders re-plan every step.
      st->icpt_traj_t0 = w.trajectory_start();
      st->icpt_time = w.time();
      st->icpt.assign(mine.size(), Interception{});
      MotionLimits lim = m.defense.reaction.limits();
      lim.reaction_delay = 0;
      InterceptOptions io;
      io.t_min = t_now;
      io.t_max = t_now + 2.5;
      io.dt = 0.1;  // coarse, then bisection: the defenders re-plan every 0.2 s anyway
      for (std::size_t i = 0; i < mine.size(); ++i)
        if (mine[i]->id != st->goalie_id)
          st->icpt[i] = earliest_interception(traj, mine[i]->pos, mine[i]->vel, lim, io);
    }

    // Who chases.
    std::vector<std::size_t> chasers;
    // The chase names mean what the planner's race assumes (plan::ChaseRule: one mapping).
    const int n_chase = plan::ChaseRule::chasers_of(m.defense.reaction.chase);
    if (reacting && n_chase > 0) {
      std::vector<std::size_t> order;
      for (std::size_t i = 0; i < mine.size(); ++i)
        if (mine[i]->id != st->goalie_id) order.push_back(i);
      auto when = [&](std::size_t i) {
        if (ball_moving && i < st->icpt.size() && st->icpt[i].possible()) return st->icpt[i].t;
        return t_now + (mine[i]->pos - ball_f).norm() / std::max(0.1, m.defense.reaction.vel);
      };
      std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return when(a) < when(b); });
      for (std::size_t i = 0; i < order.size() && i < static_cast<std::size_t>(n_chase); ++i) chasers.push_back(order[i]);
    }

    for (std::size_t i = 0; i < mine.size(); ++i) {
      const sim::SimRobot& r = *mine[i];
      Vec2 target = slot_target(i);
      if (reacting && r.id == st->goalie_id) {
        // Cover a shot: where the ball crosses our goal line, if it does.
        const double gx = k < 0 ? f.half_length() : -f.half_length();
        Vec2 v = w.ball().vel.head<2>();
        if (ball_moving && std::abs(v.x()) > 1e-3 && (gx - ball_f.x()) / v.x() > 0) {
          double s = (gx - ball_f.x()) / v.x();
          double y = ball_f.y() + v.y() * s;
          if (std::abs(y) < f.goal_width / 2 + 0.15) {
            double depth = std::min(0.12, m.defense.goalie.depth);
            target = Vec2(gx + (k < 0 ? -depth : depth), std::clamp(y, -f.goal_width / 2, f.goal_width / 2));
          }
        }
      } else if (std::find(chasers.begin(), chasers.end(), i) != chasers.end()) {
        target = ball_moving && i < st->icpt.size() && st->icpt[i].possible() ? st->icpt[i].point : ball_f;
      }
      emit(r, target, max_speed, angle_of(ball_f - r.pos));
    }
  }
}

}  // namespace

sim::Controller make_model_defender(std::shared_ptr<const DefenseModel> model, std::uint64_t seed,
                                    std::uint32_t goalie_id) {
  auto st = make_state(std::move(model), seed, goalie_id);
  return [st](const sim::World& w, const sim::RefereeModel& ref, sim::TeamColor team, sim::TeamCommands& out) {
    defend(st.get(), w, ref, team, [&](const sim::SimRobot& r, const Vec2& target, double max_speed, double facing) {
      out.set(r.id, sim::move_to(r, target, facing, max_speed));
    });
  };
}

void place_defenders(sim::World& w, const sim::RefereeModel& ref, sim::TeamColor team,
                     std::shared_ptr<const DefenseModel> model, std::uint64_t seed, std::uint32_t goalie_id) {
  auto st = make_state(std::move(model), seed, goalie_id);
  // Twice: markers' slots depend on the attackers only, but the assignment settles
  // once robots stand near their slots.
  for (int pass = 0; pass < 2; ++pass) {
    std::vector<std::pair<int, std::pair<Vec2, double>>> moves;
    defend(st.get(), w, ref, team, [&](const sim::SimRobot& r, const Vec2& target, double, double facing) {
      moves.push_back({w.find(r.team, r.id), {target, facing}});
    });
    for (const auto& m : moves) w.teleport_robot(m.first, m.second.first, m.second.second);
  }
}

}  // namespace sslkit::eval
