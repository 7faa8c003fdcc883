#include "sim/world.hpp"

#include <gtest/gtest.h>

#include <cstring>

#include "core/rng.hpp"
#include "sslkit.pb.h"

namespace sslkit::sim {

namespace {
WorldConfig config_b() {
  WorldConfig c;
  c.rules = RuleSet::division_b();
  return c;
}
// Steps until a kick event (at most max_steps); false if none came.
bool step_until_kick(World& w, int max_steps) {
  for (int i = 0; i < max_steps; ++i) {
    w.step();
    for (auto& e : w.events())
      if (e.type == EventType::kKick) return true;
  }
  return false;
}
}  // namespace

TEST(SimWorld, RollingBallStopsAtTheClosedFormDistance) {
  World w(config_b());
  w.teleport_ball({-2, 0, 0}, {1.0, 0, 0}, /*rolling=*/true);
  w.step_for(10.0);
  double a = -w.config().ball.acc_roll;
  EXPECT_NEAR(w.ball().pos.x(), -2 + 1.0 * 1.0 / (2 * a), 1e-6);
  EXPECT_TRUE(w.ball().at_rest);
}

TEST(SimWorld, KickedBallFollowsTheTwoPhaseModel) {
  World w(config_b());
  w.teleport_ball({-3, 1, 0}, {3.0, 0, 0});
  FlatBall ref = FlatBall::kicked({-3, 1}, {3.0, 0}, w.config().ball);
  w.step_for(1.0);
  EXPECT_NEAR(w.ball().pos.x(), ref.pos_at(1.0).x(), 1e-9);
  EXPECT_NEAR(w.ball().vel.x(), ref.vel_at(1.0).x(), 1e-9);
}

TEST(SimWorld, RobotAcceleratesWithinLimitsAndReachesCommandedSpeed) {
  World w(config_b());
  int r = w.add_robot(TeamColor::kBlue, 3, {0, 0}, 0);
  w.set_command(r, SimCommand::local({2.0, 0}, 0));
  const RobotSpec& s = w.config().robot_blue;
  w.step_for(0.1);
  EXPECT_NEAR(w.robot(r).vel.x(), s.acc * 0.1, 1e-9);
  w.step_for(1.0);
  EXPECT_NEAR(w.robot(r).vel.x(), 2.0, 1e-12);
  // Distance: ramp 2/3 s (2/3 m... = v^2/2a) then cruise.
  double t_ramp = 2.0 / s.acc;
  EXPECT_NEAR(w.robot(r).pos.x(), 2.0 * 2.0 / (2 * s.acc) + 2.0 * (1.1 - t_ramp), 0.005);
  // Braking uses the brake limit.
  w.set_command(r, SimCommand::stop());
  w.step_for(0.1);
  EXPECT_NEAR(w.robot(r).vel.x(), 2.0 - s.brake * 0.1, 1e-9);
  // Local velocity follows the orientation; speed clamps at vel_max.
  int q = w.add_robot(TeamColor::kYellow, 0, {0, -2}, kPi / 2);
  w.set_command(q, SimCommand::local({10.0, 0}, 0));
  w.step_for(1.2);
  EXPECT_NEAR(w.robot(q).vel.y(), w.config().robot_yellow.vel_max, 1e-9);
  EXPECT_NEAR(w.robot(q).vel.x(), 0, 1e-9);
}

TEST(SimWorld, AngularRateIsBounded) {
  World w(config_b());
  int r = w.add_robot(TeamColor::kBlue, 0, {0, 0}, 0);
  w.set_command(r, SimCommand::global({0, 0}, 100.0));
  w.step_for(2.0);
  EXPECT_NEAR(w.robot(r).vel_angular, w.config().robot_blue.vel_angular_max, 1e-9);
}

TEST(SimWorld, FlatKickAtTheCapAndChipTouchdown) {
  World w(config_b());
  int r = w.add_robot(TeamColor::kBlue, 1, {0, 0}, 0);
  const RobotSpec& s = w.config().robot_blue;
  double br = w.field().ball_radius;
  w.teleport_ball({s.center_to_dribbler + br + 0.001, 0, 0});
  SimCommand c;
  c.kick_speed = 10.0;  // above the cap: clamped to the rules' 6.5 m/s
  w.set_command(r, c);
  ASSERT_TRUE(step_until_kick(w, 5));
  EXPECT_NEAR(w.ball().vel.norm(), 6.5, 0.01);

  World w2(config_b());
  r = w2.add_robot(TeamColor::kBlue, 1, {0, 0}, 0);
  w2.teleport_ball({s.center_to_dribbler + br + 0.001, 0, 0});
  c.kick_speed = 4.0;
  c.kick_angle = kPi / 4;
  w2.set_command(r, c);
  w2.step();
  ASSERT_GT(w2.ball().vel.z(), 0);
  double x0 = w2.ball().pos.x();
  Vec3 v = w2.ball().vel;
  // Fly until the first touchdown: 2 vz vxy / g.
  double expect = 2 * v.z() * v.head<2>().norm() / kGravity;
  // Step until the vertical velocity turns upwards again (the bounce).
  while (w2.ball().vel.z() <= 0 || w2.ball().pos.x() - x0 < 0.1) w2.step();
  for (int i = 0; i < 2000 && w2.ball().vel.z() > 0 && w2.ball().pos.x() - x0 < 0.5 * expect; ++i) w2.step();
  for (int i = 0; i < 2000 && w2.ball().vel.z() < 0; ++i) w2.step();
  EXPECT_NEAR(w2.trajectory().chip().touchdown_pos(0).x() - x0, expect, 1e-9);
  EXPECT_NEAR(w2.ball().pos.x() - x0, expect, 0.01);
}

// A ball kicked by a robot still touches the kicker's front as it leaves; being pushed
// out of the body must not restart it as rolling (it slides first, like any kick).
TEST(SimWorld, BallKickedByARobotSlidesBeforeItRolls) {
  // Headings whose hold point is not exact in floating point: the ball released there may sit a
  // rounding error inside the kicker's front.
  for (double heading : {0.0, 0.3, 0.7, 1.1, 2.9, -1.9}) {
  SCOPED_TRACE(heading);
  World w(config_b());
  const Vec2 dir(std::cos(heading), std::sin(heading));
  const Vec2 start = Vec2(-1.234, 0.567) - dir * 1.5;
  int r = w.add_robot(TeamColor::kBlue, 1, start, heading);
  const RobotSpec& s = w.config().robot_blue;
  Vec2 b = start + dir * (s.center_to_dribbler + w.field().ball_radius + 0.02);
  w.teleport_ball({b.x(), b.y(), 0});
  // Kicked off the dribbler, as every pass and shot in a match is.
  SimCommand c = SimCommand::local({0.3, 0}, 0);
  c.dribbler = 1;
  w.set_command(r, c);
  w.step_for(0.5);
  ASSERT_TRUE(w.robot(r).dribbling);
  c = SimCommand::stop();
  c.dribbler = 1;
  c.kick_speed = 4.0;
  w.set_command(r, c);
  ASSERT_TRUE(step_until_kick(w, 5));
  const double kick_speed = w.ball().vel.norm();  // the kicker's 4 m/s plus the robot's own
  w.set_command(r, SimCommand::stop());
  w.step_for(0.05);  // clear of the robot
  double v0 = w.ball().vel.norm();
  w.step_for(0.2);
  double dec = (v0 - w.ball().vel.norm()) / 0.2;
  EXPECT_NEAR(dec, -w.config().ball.acc_slide, 0.05);
  // Rolling starts at k_switch x the kick speed, then decelerates with acc_roll.
  w.step_for(0.4);  // past the switch (~0.5 s after the kick), still inside the field
  double v1 = w.ball().vel.norm();
  EXPECT_LT(v1, w.config().ball.k_switch * kick_speed);
  w.step_for(0.3);
  EXPECT_NEAR((v1 - w.ball().vel.norm()) / 0.3, -w.config().ball.acc_roll, 0.01);
  }
}

TEST(SimWorld, DribblerCapturesAndCarriesTheBall) {
  World w(config_b());
  int r = w.add_robot(TeamColor::kYellow, 2, {0, 0}, 0);
  w.teleport_ball({0.5, 0, 0});
  SimCommand c = SimCommand::local({0.8, 0}, 0);
  c.dribbler = 1;
  w.set_command(r, c);
  w.step_for(1.5);
  EXPECT_TRUE(w.robot(r).dribbling);
  EXPECT_EQ(w.ball().held_by, r);
  // Turning on the spot carries the ball around.
  w.set_command(r, [] { SimCommand t = SimCommand::local({0, 0}, 2.0); t.dribbler = 1; return t; }());
  w.step_for(0.8);
  Vec2 hold = w.robot(r).ball_hold_point(w.field().ball_radius);
  EXPECT_NEAR((w.ball().pos.head<2>() - hold).norm(), 0, 1e-9);
  EXPECT_GT(std::abs(w.robot(r).orientation), 0.5);
  // Dribbler off: released, keeps moving a little.
  w.set_command(r, SimCommand::stop());
  w.step();
  EXPECT_EQ(w.ball().held_by, -1);
}

TEST(SimWorld, BallBouncesOffTheHull) {
  World w(config_b());
  int r = w.add_robot(TeamColor::kBlue, 0, {1, 0}, kPi);  // front faces the ball? no: back of robot faces -x
  w.teleport_robot(r, {1, 0}, kPi / 2);                   // side of the hull faces the ball
  w.teleport_ball({0, 0, 0}, {3, 0, 0});
  bool touched = false;
  for (int i = 0; i < 1000 && !touched; ++i) {
    w.step();
    for (auto& e : w.events()) touched |= e.type == EventType::kTouch;
  }
  ASSERT_TRUE(touched);
  EXPECT_LT(w.ball().vel.x(), 0);  // reflected
  EXPECT_LT(std::abs(w.ball().vel.x()), 3 * w.config().restitution_hull + 1e-6);
  EXPECT_GE((w.ball().pos.head<2>() - w.robot(r).pos).norm(), 0.09 + w.field().ball_radius - 1e-9);
}

TEST(SimWorld, RobotsNeverPassThroughEachOther) {
  World w(config_b());
  Rng rng(5);
  std::vector<int> ids;
  for (int i = 0; i < 12; ++i) {
    TeamColor t = i % 2 ? TeamColor::kYellow : TeamColor::kBlue;
    ids.push_back(w.add_robot(t, static_cast<std::uint32_t>(i / 2),
                              {rng.uniform(-1.5, 1.5), rng.uniform(-1.5, 1.5)}, 0));
  }
  // Resolve the random start, then drive everyone through the centre repeatedly.
  w.step();
  double min_gap = 1;
  for (int round = 0; round < 30; ++round) {
    for (int i : ids) {
      Vec2 to = -w.robot(i).pos;
      w.set_command(i, SimCommand::global(to.normalized() * 3.0, 0));
    }
    for (int k = 0; k < 100; ++k) {
      w.step();
      for (std::size_t a = 0; a < ids.size(); ++a)
        for (std::size_t b = a + 1; b < ids.size(); ++b)
          min_gap = std::min(min_gap, (w.robot(ids[a]).pos - w.robot(ids[b]).pos).norm() - 0.18);
    }
  }
  EXPECT_GT(min_gap, -0.005);  // at most a few mm of transient overlap in a 12-robot pile
  // Head-on at full speed: they stop at contact, they do not swap sides.
  World h(config_b());
  int a = h.add_robot(TeamColor::kBlue, 0, {-1, 0}, 0);
  int b = h.add_robot(TeamColor::kYellow, 0, {1, 0}, 0);
  h.set_command(a, SimCommand::global({3, 0}, 0));
  h.set_command(b, SimCommand::global({-3, 0}, 0));
  h.step_for(3.0);
  EXPECT_LT(h.robot(a).pos.x(), h.robot(b).pos.x());
  EXPECT_NEAR(h.robot(b).pos.x() - h.robot(a).pos.x(), 0.18, 1e-3);
}

TEST(SimWorld, GoalAndBallOutEvents) {
  World w(config_b());
  const Field& f = w.field();
  w.teleport_ball({f.half_length() - 1, 0.1, 0}, {4, 0, 0});
  bool goal = false;
  for (int i = 0; i < 2000 && !goal; ++i) {
    w.step();
    for (auto& e : w.events())
      if (e.type == EventType::kGoal) {
        goal = true;
        EXPECT_EQ(e.side, 1);
      }
  }
  EXPECT_TRUE(goal);
  // The ball stays in the goal (back wall).
  w.step_for(2.0);
  EXPECT_LT(w.ball().pos.x(), f.half_length() + f.goal_depth);
  World o(config_b());
  o.teleport_ball({0, f.half_width() - 0.5, 0}, {0, 3, 0});
  bool out = false;
  for (int i = 0; i < 2000 && !out; ++i) {
    o.step();
    for (auto& e : o.events())
      if (e.type == EventType::kBallOut) {
        out = true;
        EXPECT_TRUE(e.touch_line);
      }
  }
  EXPECT_TRUE(out);
  // The wall stops it.
  o.step_for(3.0);
  EXPECT_LT(o.ball().pos.y(), f.half_width() + f.boundary_width);
}

TEST(SimWorld, ChipOverARobotIsNotTouched) {
  World w(config_b());
  int k = w.add_robot(TeamColor::kBlue, 0, {0, 0}, 0);
  w.add_robot(TeamColor::kYellow, 0, {1.2, 0}, kPi);
  w.teleport_ball({0.075 + 0.0215 + 0.001, 0, 0});
  SimCommand c;
  c.kick_speed = 5;
  c.kick_angle = kPi / 4;
  w.set_command(k, c);
  int touches = 0;
  for (int i = 0; i < 600; ++i) {
    w.step();
    for (auto& e : w.events()) touches += e.type == EventType::kTouch;
  }
  EXPECT_EQ(touches, 0);
  EXPECT_GT(w.ball().pos.x(), 2.0);
}

TEST(SimWorld, TruthHasAllObjects) {
  World w(config_b());
  w.add_robot(TeamColor::kBlue, 4, {1, 2}, 0.5);
  w.teleport_ball({0.1, 0.2, 0});
  WorldState s;
  w.to_truth(&s, 7);
  EXPECT_EQ(s.frame_number(), 7u);
  ASSERT_EQ(s.robots_size(), 1);
  EXPECT_EQ(s.robots(0).id().id(), 4u);
  EXPECT_EQ(s.robots(0).id().team(), BLUE);
  EXPECT_FLOAT_EQ(s.balls(0).pos().x(), 0.1f);
  EXPECT_NEAR(s.field().length(), 9.0, 1e-6);
}

}  // namespace sslkit::sim

namespace sslkit::sim {
namespace {

// Every double of every robot and of the ball, compared bit for bit.
void expect_same_bits(const World& a, const World& b, int step) {
  ASSERT_EQ(a.robots().size(), b.robots().size());
  auto same = [](double x, double y) { return std::memcmp(&x, &y, sizeof x) == 0; };
  for (std::size_t i = 0; i < a.robots().size(); ++i) {
    const SimRobot& p = a.robots()[i];
    const SimRobot& q = b.robots()[i];
    const double pv[] = {p.pos.x(), p.pos.y(), p.vel.x(), p.vel.y(), p.orientation, p.vel_angular, p.cos_o, p.sin_o};
    const double qv[] = {q.pos.x(), q.pos.y(), q.vel.x(), q.vel.y(), q.orientation, q.vel_angular, q.cos_o, q.sin_o};
    for (int k = 0; k < 8; ++k)
      ASSERT_TRUE(same(pv[k], qv[k])) << "robot " << i << " field " << k << " step " << step << ": " << pv[k]
                                      << " vs " << qv[k];
  }
  for (int k = 0; k < 3; ++k) {
    ASSERT_TRUE(same(a.ball().pos[k], b.ball().pos[k])) << "ball pos " << k << " step " << step;
    ASSERT_TRUE(same(a.ball().vel[k], b.ball().vel[k])) << "ball vel " << k << " step " << step;
  }
}

WorldConfig lane_config(bool vector, double dt) {
  WorldConfig c;
  c.rules = RuleSet::division_b();
  c.dt = dt;
  c.command_timeout = 25 * dt;  // commands come every 10 steps: some go stale
  c.robot_yellow.acc = 2.5;
  c.robot_yellow.brake = 4.0;
  c.robot_yellow.vel_max = 2.0;
  c.robot_yellow.vel_angular_max = 12.0;
  c.robot_yellow.radius = 0.085;
  c.vector_robots = vector;
  return c;
}

}  // namespace

TEST(SimWorld, VectorRobotStepIsBitIdenticalToScalar) {
  // dt 10 ms: turns above 0.05 rad per step take the exact sin/cos branch too.
  for (double dt : {0.001, 0.01}) {
    World v(lane_config(true, dt)), s(lane_config(false, dt));
    EXPECT_FALSE(s.vector_robots_active());
#if defined(__x86_64__) && (defined(__GNUC__) || defined(__clang__))
    if (__builtin_cpu_supports("avx2")) {
      EXPECT_TRUE(v.vector_robots_active());
    }
#endif
    if (!v.vector_robots_active()) GTEST_SKIP() << "no AVX2 on this CPU: both worlds use the scalar step";
    Rng place(5);
    for (World* w : {&v, &s}) {
      Rng r = place;
      for (int i = 0; i < 13; ++i) {
        // Some robots start next to a wall, facing it.
        Vec2 p = i < 3 ? Vec2(r.uniform(-1, 1), 3.0 + 0.2 * i) : Vec2(r.uniform(-4.5, 4.5), r.uniform(-3, 3));
        w->add_robot(i % 2 ? TeamColor::kYellow : TeamColor::kBlue, static_cast<std::uint32_t>(i / 2), p,
                     r.uniform(-3.1, 3.1));
      }
      w->teleport_ball({0.3, 0.2, 0}, {1.5, -0.5, 0});
    }
    // 13 robots (the last group of four is padded), random commands for both worlds in
    // lock step: local and global frames, above the speed and turn limits, braking,
    // stops (robots at rest), stale commands (timeout), robots driven into a wall,
    // different limits per team, robot and ball contacts.
    Rng cv(11);
    const int steps = dt < 0.002 ? 3000 : 1000;
    int n = static_cast<int>(v.robots().size());
    for (int st = 0; st < steps; ++st) {
      if (st % 10 == 0) {
        for (int i = 0; i < n; ++i) {
          if (cv.chance(0.15)) continue;
          double kind = cv.uniform();
          Vec2 vel(cv.uniform(-4.5, 4.5), cv.uniform(-4.5, 4.5));
          double wz = cv.uniform(-30, 30);
          SimCommand c = kind < 0.4 ? SimCommand::global(vel, wz) : kind < 0.8 ? SimCommand::local(vel, wz) : SimCommand::stop();
          if (cv.chance(0.1)) c.vel_angular = 0;
          if (i < 3 && st < 500) c = SimCommand::global({0, 3.0}, 0);  // into the wall
          v.set_command(i, c);
          s.set_command(i, c);
        }
      }
      v.step();
      s.step();
      expect_same_bits(v, s, st);
      if (HasFatalFailure()) return;
    }
  }
}

}  // namespace sslkit::sim
