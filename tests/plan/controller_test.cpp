// The closed loop in process: phases, commands for every robot, rules, determinism.
#include "plan/controller.hpp"

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "fk_fixture.hpp"

using namespace sslkit;
using namespace sslkit::plan;

namespace {

struct Sim {
  WorldState world;
  Referee ref;
  double t = 1000.0;
  Vec2 ball_vel = Vec2::Zero();
  BallParams prm;

  explicit Sim(const Field& f, bool blue_positive = false) {
    FkState s = fk_test::corner_state(f);
    double m = blue_positive ? -1 : 1;  // blue attacks +x unless its half is the positive one
    auto add = [&](const Robot& r, Team team) {
      auto* x = world.add_robots();
      x->mutable_id()->set_id(r.id);
      x->mutable_id()->set_team(team);
      x->mutable_pos()->set_x(static_cast<float>(m * r.pos.x()));
      x->mutable_pos()->set_y(static_cast<float>(m * r.pos.y()));
      x->set_orientation(static_cast<float>(wrap_angle(r.theta + (blue_positive ? kPi : 0))));
      x->mutable_vel()->set_x(0);
      x->mutable_vel()->set_y(0);
    };
    for (int i = 0; i < s.n_ours; ++i) add(s.ours[static_cast<std::size_t>(i)], BLUE);
    for (int j = 0; j < s.n_theirs; ++j) add(s.theirs[static_cast<std::size_t>(j)], YELLOW);
    auto* b = world.add_balls();
    b->mutable_pos()->set_x(static_cast<float>(m * s.ball.x()));
    b->mutable_pos()->set_y(static_cast<float>(m * s.ball.y()));
    b->mutable_pos()->set_z(0);
    b->mutable_vel()->set_x(0);
    b->mutable_vel()->set_y(0);
    b->mutable_vel()->set_z(0);
    ref.set_packet_timestamp(0);
    ref.set_stage(Referee::NORMAL_FIRST_HALF);
    ref.set_command(Referee::STOP);
    ref.set_command_counter(1);
    ref.set_command_timestamp(static_cast<std::uint64_t>(t * 1e6));
    ref.set_blue_team_on_positive_half(blue_positive);
    fk_test::fill_team_infos(ref, "x");
  }
  void command(Referee::Command c, Referee::Command next = Referee::HALT) {
    ref.set_command(c);
    ref.set_command_counter(ref.command_counter() + 1);
    ref.set_command_timestamp(static_cast<std::uint64_t>(t * 1e6));
    if (next != Referee::HALT) ref.set_next_command(next);
    else ref.clear_next_command();
  }
  // Perfect velocity tracking; a kick command fires when the kicker touches the ball.
  void apply(const RobotCommands& cmds, double dt) {
    auto* b = world.mutable_balls(0);
    Vec2 ball(b->pos().x(), b->pos().y());
    for (const auto& c : cmds.commands()) {
      for (auto& r : *world.mutable_robots()) {
        if (r.id().team() != cmds.team() || r.id().id() != c.id()) continue;
        double th = r.orientation();
        const double fwd = c.vel_forward(), left = c.vel_left();
        Vec2 v(std::cos(th) * fwd - std::sin(th) * left, std::sin(th) * fwd + std::cos(th) * left);
        r.mutable_vel()->set_x(static_cast<float>(v.x()));
        r.mutable_vel()->set_y(static_cast<float>(v.y()));
        r.mutable_pos()->set_x(static_cast<float>(double{r.pos().x()} + v.x() * dt));
        r.mutable_pos()->set_y(static_cast<float>(double{r.pos().y()} + v.y() * dt));
        r.set_orientation(static_cast<float>(wrap_angle(th + double{c.vel_angular()} * dt)));
        Vec2 p(r.pos().x(), r.pos().y());
        if (c.kick() != KICK_NONE && (p - ball).norm() < 0.14 && ball_vel.norm() < 0.1)
          ball_vel = unit(r.orientation()) * c.kick_speed() * (c.kick() == KICK_CHIP ? 0.7 : 1.0);
      }
    }
    double sp = ball_vel.norm();
    if (sp > 0) {
      double nsp = std::max(0.0, sp - 0.5 * dt);
      ball += ball_vel * dt;
      ball_vel *= nsp / sp;
    }
    b->mutable_pos()->set_x(static_cast<float>(ball.x()));
    b->mutable_pos()->set_y(static_cast<float>(ball.y()));
    b->mutable_vel()->set_x(static_cast<float>(ball_vel.x()));
    b->mutable_vel()->set_y(static_cast<float>(ball_vel.y()));
    t += dt;
    world.set_t(t);
  }
};

ControllerOptions options(const RuleSet& rules) {
  ControllerOptions o;
  o.team = BLUE;
  o.rules = rules;
  o.planner.seed = 5;
  o.choice_nodes = 20000;
  o.refine_nodes = 1500;
  return o;
}

struct Trace {
  std::vector<std::string> log;  // serialized outputs, frame by frame
  std::vector<std::string> phases;
  int kicks = 0;
  double max_kick = 0;
  double max_stop_speed = 0;
  bool plan_in_prepare = false;
  std::string result;
};

Trace run(const RuleSet& rules, bool blue_positive) {
  RoutineBook book = RoutineBook::load(fk_test::routines_path(), rules);
  OpponentConfig opp;
  Controller ctl(book, opp, options(rules));
  Sim sim(rules.field, blue_positive);
  Trace r;
  sim.command(Referee::STOP, Referee::DIRECT_FREE_BLUE);
  const double dt = 1.0 / 60;
  for (int f = 0; f < 60 * 9; ++f) {
    if (f == 60) sim.command(Referee::DIRECT_FREE_BLUE);
    auto out = ctl.step(sim.world, &sim.ref, sim.t);
    r.phases.push_back(ctl.phase());
    std::string s;
    out.commands.SerializeToString(&s);
    for (const auto& p : out.plans) {
      std::string ps;
      p.SerializeToString(&ps);
      s += ps;
      if (p.phase() == "prepare" && !p.routine().empty()) r.plan_in_prepare = true;
    }
    r.log.push_back(s);
    EXPECT_EQ(out.commands.commands_size(), 6);
    for (const auto& c : out.commands.commands()) {
      double v = std::hypot(c.vel_forward(), c.vel_left());
      if (f < 60) r.max_stop_speed = std::max(r.max_stop_speed, v);
      if (c.kick() != KICK_NONE) ++r.kicks, r.max_kick = std::max<double>(r.max_kick, c.kick_speed());
    }
    if (getenv("CTL_DEBUG") && f % 10 == 0) {
      const auto& w = sim.world;
      std::fprintf(stderr, "f %d phase %s ball %.2f %.2f", f, ctl.phase(), double{w.balls(0).pos().x()}, double{w.balls(0).pos().y()});
      for (const auto& c : out.commands.commands()) if (c.kick() != KICK_NONE) std::fprintf(stderr, " KICK id %u %.2f", c.id(), double{c.kick_speed()});
      for (const auto& rb : w.robots()) if (rb.id().team() == BLUE && rb.id().id() == 1) std::fprintf(stderr, " k %.2f %.2f th %.2f", double{rb.pos().x()}, double{rb.pos().y()}, double{rb.orientation()});
      if (ctl.decision().valid) std::fprintf(stderr, " %s %s", ctl.decision().routine_name.c_str(), ctl.decision().branch_names.size() > 1 ? ctl.decision().branch_names[1].c_str() : "");
      std::fprintf(stderr, "\n");
    }
    sim.apply(out.commands, dt);
    if (std::string(ctl.phase()) == "done") {
      r.result = ctl.result();
      break;
    }
  }
  return r;
}

TEST(PlanController, PreparesExecutesAndResolvesAFreeKick) {
  RuleSet rules = RuleSet::division_b();
  Trace r = run(rules, false);
  EXPECT_EQ(r.phases.front(), "prepare");
  EXPECT_TRUE(r.plan_in_prepare);
  EXPECT_LE(r.max_stop_speed, rules.stop_max_speed + 1e-6);
  EXPECT_GT(r.kicks, 0) << "the place kicker kicked";
  EXPECT_LE(r.max_kick, rules.max_ball_speed + 1e-6);
  EXPECT_NE(std::find(r.phases.begin(), r.phases.end(), "play"), r.phases.end());
  EXPECT_FALSE(r.result.empty()) << "the play resolved";
}

// A formation table is read with the defence set-up as the restart is first seen: a defender
// that walks up to the ball during STOP (another set-up, which the table does not list) does not
// switch the routine at the command, after the teammates formed for it.
TEST(PlanController, TheSetUpSeenAtTheRestartKeepsItsRoutineAtTheCommand) {
  RuleSet rules = RuleSet::division_b();
  RoutineBook book = RoutineBook::load(fk_test::routines_path(), rules);
  OpponentConfig opp = OpponentConfig::from_json(nlohmann::json::parse(R"({"zone_routines": {"corner": ["corner-short"]},
      "formation_routines": {"corner": {"b1-m0-w2": ["side-direct-shot"]}}})"), "test");
  Controller ctl(book, opp, options(rules));
  Sim sim(rules.field);
  sim.command(Referee::STOP, Referee::DIRECT_FREE_BLUE);
  std::vector<std::string> routines;
  for (int f = 0; f < 90; ++f) {
    if (f == 30)  // their robot 5 walks to 0.6 m from the ball: "b2-m0-w2" now
      for (auto& r : *sim.world.mutable_robots())
        if (r.id().team() == YELLOW && r.id().id() == 5) {
          const Vec2 b(sim.world.balls(0).pos().x(), sim.world.balls(0).pos().y());
          r.mutable_pos()->set_x(static_cast<float>(b.x() - 0.6));
          r.mutable_pos()->set_y(static_cast<float>(b.y()));
        }
    if (f == 60) sim.command(Referee::DIRECT_FREE_BLUE);
    auto out = ctl.step(sim.world, &sim.ref, sim.t);
    for (const auto& p : out.plans) routines.push_back(p.routine());
    sim.apply(out.commands, 1.0 / 60);
  }
  ASSERT_GE(routines.size(), 1u);  // a record when the routine or first action changes
  for (const auto& r : routines) EXPECT_EQ(r, "side-direct-shot");
}

TEST(PlanController, SameInputSameSeedByteIdenticalOutput) {
  RuleSet rules = RuleSet::division_b();
  Trace a = run(rules, false), b = run(rules, false);
  ASSERT_EQ(a.log.size(), b.log.size());
  for (std::size_t i = 0; i < a.log.size(); ++i) ASSERT_EQ(a.log[i], b.log[i]) << "frame " << i;
}

TEST(PlanController, MirroredFieldGivesTheSamePlay) {
  // Blue on the positive half: the world is point-mirrored; the robot-frame commands are the same.
  RuleSet rules = RuleSet::division_b();
  Trace a = run(rules, false), b = run(rules, true);
  ASSERT_FALSE(a.log.empty());
  EXPECT_EQ(a.phases, b.phases);
  EXPECT_EQ(a.kicks, b.kicks);
}

TEST(PlanController, DefendsTheirFreeKickWithLegalPositions) {
  RuleSet rules = RuleSet::division_b();
  RoutineBook book = RoutineBook::load(fk_test::routines_path(), rules);
  OpponentConfig opp;
  Controller ctl(book, opp, options(rules));
  Sim sim(rules.field, false);
  // Their free kick from our half.
  sim.world.mutable_balls(0)->mutable_pos()->set_x(-2.0f);
  sim.world.mutable_balls(0)->mutable_pos()->set_y(1.0f);
  sim.command(Referee::STOP, Referee::DIRECT_FREE_YELLOW);
  for (int f = 0; f < 60 * 6; ++f) {
    auto out = ctl.step(sim.world, &sim.ref, sim.t);
    EXPECT_STREQ(ctl.phase(), "defend");
    for (const auto& c : out.commands.commands()) {
      EXPECT_LE(std::hypot(c.vel_forward(), c.vel_left()), rules.stop_max_speed + 1e-6);
      EXPECT_EQ(c.kick(), KICK_NONE);
    }
    sim.apply(out.commands, 1.0 / 60);
  }
  // Everybody settled outside the keep-out circle.
  Vec2 ball(-2.0, 1.0);
  for (const auto& r : sim.world.robots())
    if (r.id().team() == BLUE) {
      EXPECT_GT((Vec2(r.pos().x(), r.pos().y()) - ball).norm(), 0.5);
    }
}

TEST(PlanController, NoRefereeMeansStandStill) {
  RuleSet rules = RuleSet::division_b();
  RoutineBook book = RoutineBook::load(fk_test::routines_path(), rules);
  Controller ctl(book, OpponentConfig{}, options(rules));
  Sim sim(rules.field);
  auto out = ctl.step(sim.world, nullptr, sim.t);
  ASSERT_EQ(out.commands.commands_size(), 6);
  for (const auto& c : out.commands.commands()) EXPECT_EQ(c.vel_forward(), 0);
}

}  // namespace

namespace {

TEST(PlanController, NeverPlansADribbleItCannotExecute) {
  // The controller has no dribbling skill (ControllerOptions::plan_dribbles = false): no plan it
  // emits may contain a Dribble step (branch names are plain strings in the serialized plans).
  for (const RuleSet& rules : {RuleSet::division_b(), RuleSet::division_a()}) {
    Trace r = run(rules, false);
    ASSERT_FALSE(r.log.empty());
    for (const auto& s : r.log) EXPECT_EQ(s.find("Dribble("), std::string::npos);
  }
}

}  // namespace

namespace {

TEST(PlanController, AnOpponentNextToOurHeldBallDoesNotEndThePlay) {
  // A ball on our receiver's dribbler cannot be taken off it (lib/sim); the controller used to
  // declare "intercepted" as soon as an opponent came within 0.15 m of the ball and switched
  // every dribbler off, so the receiver dropped the ball it was turning with (s6-tackle note).
  RuleSet rules = RuleSet::division_b();
  RoutineBook book = RoutineBook::load(fk_test::routines_path(), rules);
  Controller ctl(book, OpponentConfig{}, options(rules));
  Sim sim(rules.field, false);
  sim.command(Referee::STOP, Referee::DIRECT_FREE_BLUE);
  const double dt = 1.0 / 60;
  for (int f = 0; f < 30; ++f) sim.apply(ctl.step(sim.world, &sim.ref, sim.t).commands, dt);
  sim.command(Referee::DIRECT_FREE_BLUE);
  sim.apply(ctl.step(sim.world, &sim.ref, sim.t).commands, dt);
  ASSERT_STREQ(ctl.phase(), "execute");
  // The teammate farthest from the ball (not the place kicker) now holds the ball on its
  // dribbler, an opponent stands against the ball from the other side.
  auto* ball = sim.world.mutable_balls(0);
  const Vec2 b0(ball->pos().x(), ball->pos().y());
  int hi = -1;
  double far = -1;
  for (int i = 0; i < sim.world.robots_size(); ++i) {
    const auto& r = sim.world.robots(i);
    if (r.id().team() != BLUE) continue;
    double d = (Vec2(r.pos().x(), r.pos().y()) - b0).norm();
    if (d > far) far = d, hi = i;
  }
  ASSERT_GE(hi, 0);
  auto* h = sim.world.mutable_robots(hi);
  const Vec2 hp(h->pos().x(), h->pos().y());
  const Vec2 front = unit(h->orientation());
  const Vec2 bp = hp + front * 0.1;
  ball->mutable_pos()->set_x(static_cast<float>(bp.x()));
  ball->mutable_pos()->set_y(static_cast<float>(bp.y()));
  int yi = -1;
  for (int i = 0; i < sim.world.robots_size(); ++i)
    if (sim.world.robots(i).id().team() == YELLOW) yi = i;
  ASSERT_GE(yi, 0);
  const Vec2 op = bp + front * 0.12;
  sim.world.mutable_robots(yi)->mutable_pos()->set_x(static_cast<float>(op.x()));
  sim.world.mutable_robots(yi)->mutable_pos()->set_y(static_cast<float>(op.y()));
  const std::uint32_t holder_id = h->id().id();
  int dribbling = 0;
  for (int f = 0; f < 10; ++f) {
    auto out = ctl.step(sim.world, &sim.ref, sim.t);
    EXPECT_STREQ(ctl.phase(), "play") << "frame " << f << ": " << ctl.result();
    for (const auto& c : out.commands.commands())
      if (c.id() == holder_id && c.dribbler() > 0) ++dribbling;
    // The ball stays on the dribbler (the holder does not move in this test world).
    sim.t += dt;
    sim.world.set_t(sim.t);
  }
  EXPECT_EQ(dribbling, 10) << "the holder keeps its dribbler on";
}

}  // namespace

namespace {

// A tracker that reports every robot at rest (the extreme of a lagging velocity estimate).
double max_speed_with_a_tracker_at_rest(bool commanded_velocity) {
  RuleSet rules = RuleSet::division_b();
  RoutineBook book = RoutineBook::load(fk_test::routines_path(), rules);
  ControllerOptions o = options(rules);
  o.commanded_velocity = commanded_velocity;
  Controller ctl(book, OpponentConfig{}, o);
  Sim sim(rules.field);
  sim.command(Referee::STOP, Referee::DIRECT_FREE_BLUE);
  double max_v = 0;
  for (int f = 0; f < 90; ++f) {
    if (f == 30) sim.command(Referee::DIRECT_FREE_BLUE);
    auto out = ctl.step(sim.world, &sim.ref, sim.t);
    for (const auto& c : out.commands.commands()) max_v = std::max(max_v, std::hypot(double{c.vel_forward()}, double{c.vel_left()}));
    sim.apply(out.commands, 1.0 / 60);
    for (auto& r : *sim.world.mutable_robots()) r.mutable_vel()->set_x(0), r.mutable_vel()->set_y(0);
  }
  return max_v;
}

TEST(PlanController, PlansMotionFromTheCommandedVelocityNotALaggingTracker) {
  // Bang-bang from the reported velocity 0 every frame commands one frame of acceleration
  // (plus the skill's look-ahead) and no more; from the velocity it commanded last the
  // controller accelerates its robots as planned.
  const double with = max_speed_with_a_tracker_at_rest(true);
  const double without = max_speed_with_a_tracker_at_rest(false);
  EXPECT_GT(with, 1.0) << without;
  EXPECT_GT(with, 1.5 * without);
}

}  // namespace
