// Skills: moveTo with obstacle avoidance on bang-bang profiles, receive, kick aiming.
#include "plan/skills.hpp"

#include <gtest/gtest.h>

using namespace sslkit;
using namespace sslkit::plan;

namespace {

Robot at(double x, double y, double theta = 0) {
  Robot r;
  r.pos = {x, y};
  r.theta = theta;
  return r;
}

// Integrates a skill for `seconds` at 60 Hz with perfect velocity tracking.
template <class F>
Robot drive(Robot r, double seconds, F skill, double* min_dist = nullptr, Vec2 obstacle = Vec2(1e9, 1e9)) {
  const double dt = 1.0 / 60;
  for (double t = 0; t < seconds; t += dt) {
    Motion m = skill(r);
    r.vel = m.vel;
    r.pos += m.vel * dt;
    r.theta = wrap_angle(r.theta + m.angular * dt);
    if (min_dist) *min_dist = std::min(*min_dist, (r.pos - obstacle).norm());
  }
  return r;
}

TEST(PlanSkills, AvoidObstaclesDetoursOnlyWhenBlocked) {
  std::vector<Obstacle> obs{{{1.0, 0.0}, 0.09}};
  Vec2 via = avoid_obstacles({0, 0}, {2, 0}, obs, 0.22);
  EXPECT_GE((via - obs[0].pos).norm(), 0.22);
  EXPECT_NE(via, Vec2(2, 0));
  EXPECT_EQ(avoid_obstacles({0, 0}, {2, 1.5}, obs, 0.22), Vec2(2, 1.5));
  EXPECT_EQ(avoid_obstacles({0, 0}, {2, 0}, {}, 0.22), Vec2(2, 0));
}

// A place kicker that starts behind a defensive wall (seed 21's kick 0 against wall-heavy: three
// defenders shoulder to shoulder between it and the ball). Detouring round the first one alone put
// the detour point inside its neighbour's clearance; the kicker swung in front of the wall for the
// rest of the free kick (a timeout).
TEST(PlanSkills, MoveToGetsRoundAWallOfRobots) {
  SkillParams p;
  std::vector<Obstacle> wall{{{2.37, -0.32}, 0.09}, {{2.41, -0.50}, 0.09}, {{2.40, -0.06}, 0.09}};
  const Vec2 target(1.55, -0.60);
  double min_d = 1e9;
  Robot end = drive(at(2.65, -0.31, kPi), 4.0, [&](const Robot& r) {
    for (const auto& o : wall) min_d = std::min(min_d, (r.pos - o.pos).norm());
    return move_to(r, target, kPi, wall, p);
  });
  EXPECT_LT((end.pos - target).norm(), 0.05);
  EXPECT_GT(min_d, 0.18);  // never drove through the wall
  Vec2 via = avoid_obstacles({2.65, -0.31}, target, wall, 0.22);
  for (const auto& o : wall) EXPECT_GE((via - o.pos).norm(), 0.22 - 0.09 + o.radius - 1e-9);
}

TEST(PlanSkills, MoveToReachesTheTargetAroundAnObstacleWithinLimits) {
  SkillParams p;
  p.max_speed = 1.5;  // STOP speed
  std::vector<Obstacle> obs{{{1.0, 0.02}, 0.09}};
  double min_d = 1e9;
  double max_v = 0;
  Robot end = drive(at(0, 0), 4.0, [&](const Robot& r) {
    Motion m = move_to(r, {2.0, 0.0}, kPi / 2, obs, p);
    max_v = std::max(max_v, m.vel.norm());
    return m;
  }, &min_d, obs[0].pos);
  EXPECT_LT((end.pos - Vec2(2.0, 0.0)).norm(), 0.03);
  EXPECT_NEAR(end.theta, kPi / 2, 0.05);
  EXPECT_GT(min_d, 0.18);  // never touched the obstacle
  EXPECT_LE(max_v, 1.5 + 1e-9);
}

TEST(PlanSkills, KickFiresOnlyWhenBehindAndAimed) {
  SkillParams p;
  Vec2 ball(0, 0), target(3, 0);
  // Behind the ball, facing the target: push and fire.
  SkillCommand c = kick_ball(at(-0.11, 0, 0), ball, target, 4.5, KickType::kFlat, {}, p);
  EXPECT_EQ(c.kick, KickType::kFlat);
  EXPECT_DOUBLE_EQ(c.kick_speed, 4.5);
  // Aimed 0.2 rad off: no kick.
  EXPECT_EQ(kick_ball(at(-0.11, 0, 0.2), ball, target, 4.5, KickType::kFlat, {}, p).kick, KickType::kNone);
  // In front of the ball: go around it, never through it, and fire once behind and aimed.
  Robot r = at(0.4, 0.0, kPi);
  EXPECT_EQ(kick_ball(r, ball, target, 4.5, KickType::kChip, {}, p).kick, KickType::kNone);
  double min_d = 1e9;
  bool fired = false;
  for (int i = 0; i < 240 && !fired; ++i) {
    SkillCommand k = kick_ball(r, ball, target, 4.5, KickType::kChip, {}, p);
    if (k.kick == KickType::kChip) {
      fired = true;
      EXPECT_LT(r.pos.x(), 0.0);  // from behind the ball
      EXPECT_NEAR(wrap_angle(r.theta), 0.0, p.aim_tolerance + 1e-9);
      break;
    }
    r.vel = k.motion.vel;
    r.pos += r.vel / 60.0;
    r.theta = wrap_angle(r.theta + k.motion.angular / 60.0);
    min_d = std::min(min_d, (r.pos - ball).norm());
  }
  EXPECT_TRUE(fired);
  EXPECT_GT(min_d, 0.09);  // the hull never overlapped the ball before the kick
}

TEST(PlanSkills, ReceiveMovesToTheInterceptionPoint) {
  SkillParams p;
  BallParams prm;
  BallTrajectory traj(FlatBall::kicked({0, 0}, {4.0, 0}, prm));
  Robot r = at(2.0, 0.6, -kPi / 2);
  SkillCommand c = receive(r, traj, {}, p);
  EXPECT_LT(c.motion.vel.y(), -0.01);  // towards the ball's line
  EXPECT_GT(c.dribbler, 0);
  Robot end = drive(r, 1.5, [&](const Robot& rr) { return receive(rr, traj, {}, p).motion; });
  EXPECT_LT(std::abs(end.pos.y()), 0.1);
}

TEST(PlanSkills, RobotFrameConversion) {
  Vec2 v = to_robot_frame({0, 1}, kPi / 2);
  EXPECT_NEAR(v.x(), 1, 1e-12);
  EXPECT_NEAR(v.y(), 0, 1e-12);
  v = to_robot_frame({1, 0}, kPi / 2);
  EXPECT_NEAR(v.y(), -1, 1e-12);  // moving +x while facing +y is moving to the right
}

}  // namespace

namespace {

TEST(PlanSkills, RedirectAimsForItsOwnVelocityAndArmsOnlyWhenAimed) {
  // The ball leaves with the robot's velocity added: a robot sliding sideways at 1 m/s must
  // point its kicker off the target line so that the sum heads at the target.
  SkillParams p;
  BallParams prm;
  BallTrajectory traj(FlatBall::kicked({0, 0}, {3.5, 0}, prm));
  const Vec2 target(4.5, 0);
  const double speed = 7.5;
  Robot r = at(2.0, 0.0, 0.0);
  r.vel = Vec2(0, 1.0);
  const double want = angle_of(Vec2(speed, 0) - r.vel);  // about -0.13 rad
  SkillCommand off = redirect(r, traj, target, speed, {}, p);
  EXPECT_LT(off.motion.angular, 0) << "turns towards the compensated heading";
  EXPECT_EQ(off.kick, KickType::kNone) << "facing the target itself is 0.13 rad off: not armed";
  r.theta = want;
  SkillCommand on = redirect(r, traj, target, speed, {}, p);
  ASSERT_EQ(on.kick, KickType::kFlat);
  EXPECT_LE(on.kick_speed, speed + 1e-9) << "never commanded above the planned ball speed";
  // What lib/sim launches: robot velocity + kicker heading x kicker speed.
  Vec2 ball = r.vel + unit(r.theta) * on.kick_speed;
  EXPECT_LT(std::abs(wrap_angle(angle_of(ball) - angle_of(target - r.pos))), 0.03);
}

}  // namespace
