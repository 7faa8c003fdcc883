#include "model/robot_model.hpp"

#include <gtest/gtest.h>

namespace sslkit {

TEST(BangBang1D, TriangleFromRest) {
  // Never reaches vmax: t = 2 sqrt(d / a) for equal acc and brake.
  BangBang1D b(0, 0, 1.0, 4.0, 4.0, 10.0);
  EXPECT_NEAR(b.duration(), 2 * std::sqrt(1.0 / 4.0), 1e-12);
  EXPECT_NEAR(b.pos_at(b.duration() / 2), 0.5, 1e-12);
  EXPECT_NEAR(b.pos_at(b.duration()), 1.0, 1e-12);
  EXPECT_NEAR(b.vel_at(b.duration() + 1), 0, 1e-12);
}

TEST(BangBang1D, TrapezoidFromRest) {
  // d = 4 m, a = 3, vmax = 2: accel 2/3 s (0.667 m), brake 2/3 s, cruise 2.667 m / 2 = 1.333 s.
  BangBang1D b(1, 0, 5, 3.0, 3.0, 2.0);
  EXPECT_NEAR(b.duration(), 2.0 / 3 + 2.0 / 3 + (4 - 4.0 / 3) / 2, 1e-12);
  EXPECT_NEAR(b.pos_at(100), 5, 1e-12);
  EXPECT_NEAR(b.vel_at(1.0), 2.0, 1e-12);
  // Asymmetric: brake 6 m/s^2.
  BangBang1D c(0, 0, -4, 3.0, 6.0, 2.0);
  EXPECT_NEAR(c.duration(), 2.0 / 3 + 1.0 / 3 + (4 - 2.0 / 3 - 1.0 / 3) / 2, 1e-12);
  EXPECT_NEAR(c.pos_at(c.duration()), -4, 1e-12);
}

TEST(BangBang1D, MovingAwayAndOvershooting) {
  // Moving away at 1 m/s: brake 1/3 s (-1/6 m), then 1 + 1/6 m triangle/trapezoid from rest.
  BangBang1D b(0, -1, 1, 3.0, 3.0, 2.0);
  double d = 1 + 1.0 / 6;
  double peak = std::sqrt(d * 3);
  ASSERT_LT(peak, 2.0);
  EXPECT_NEAR(b.duration(), 1.0 / 3 + 2 * peak / 3, 1e-12);
  EXPECT_NEAR(b.pos_at(b.duration()), 1, 1e-12);
  // Too fast to stop: 2 m/s with 0.1 m to go overshoots and comes back.
  BangBang1D c(0, 2, 0.1, 3.0, 3.0, 2.0);
  EXPECT_NEAR(c.pos_at(c.duration()), 0.1, 1e-12);
  double over = 4.0 / 6 - 0.1;
  EXPECT_NEAR(c.duration(), 2.0 / 3 + 2 * std::sqrt(over / 3), 1e-12);
  // Continuous position along the way.
  for (double t = 0; t < c.duration(); t += 0.01) {
    EXPECT_NEAR(c.pos_at(t + 1e-6) - c.pos_at(t), c.vel_at(t) * 1e-6, 1e-8);
  }
}

TEST(BangBang1D, DurationOnlyMatchesTheProfile) {
  double seed = 0.1234;
  for (int i = 0; i < 2000; ++i) {
    auto r = [&] {
      seed = std::fmod(seed * 9301.0 + 0.49297, 1.0);
      return seed;
    };
    double x0 = r() * 8 - 4, v0 = r() * 8 - 4, x1 = r() * 8 - 4;
    double a = 0.5 + r() * 5, b = 0.5 + r() * 8, vm = 0.3 + r() * 4;
    BangBang1D p(x0, v0, x1, a, b, vm);
    EXPECT_NEAR(bang_bang_time_1d(x0, v0, x1, a, b, vm), p.duration(), 1e-9);
    EXPECT_NEAR(p.pos_at(p.duration()), x1, 1e-7);
  }
}

TEST(BangBang1D, PassThroughTimes) {
  // PLANNING.md §3.4: 4 m/s^2, 3 m/s from rest: 0.5 m in 0.50 s, 2 m in 1.04 s.
  EXPECT_NEAR(pass_time_1d(0, 0, 0.5, 4, 4, 3), 0.50, 0.005);
  EXPECT_NEAR(pass_time_1d(0, 0, 2.0, 4, 4, 3), 1.04, 0.005);
  EXPECT_NEAR(pass_time_1d(0, 3, 3, 4, 4, 3), 1.0, 1e-12);
  // Moving away at 1 m/s: brake 0.25 s (0.125 m back), then 1.125 m from rest.
  EXPECT_NEAR(pass_time_1d(0, -1, 1, 4, 4, 3), 0.25 + std::sqrt(2 * 1.125 / 4), 1e-12);
}

TEST(BangBang2D, AxisAlignedEqualsOneD) {
  MotionLimits l{3, 3, 2, 0};
  BangBang2D b({0, 0}, {0, 0}, {4, 0}, l);
  EXPECT_NEAR(b.duration(), BangBang1D(0, 0, 4, l).duration(), 1e-6);
  EXPECT_NEAR((b.pos_at(b.duration()) - Vec2(4, 0)).norm(), 0, 1e-6);
}

TEST(BangBang2D, DiagonalEndsAtTargetAndRespectsLimits) {
  MotionLimits l{3, 5, 2, 0.1};
  Vec2 p0(1, -1), v0(0.5, 1.0), target(-2, 2);
  BangBang2D b(p0, v0, target, l);
  EXPECT_NEAR((b.pos_at(b.duration()) - target).norm(), 0, 1e-5);
  EXPECT_EQ(b.pos_at(0.05), p0 + v0 * 0.05);  // reaction delay: keeps its velocity
  for (double t = 0; t < b.duration(); t += 0.01) EXPECT_LE(b.vel_at(t).norm(), l.vel + 1e-6);
  // Slower than a straight line from rest at full limits would be, never faster.
  double straight = BangBang1D(0, 0, (target - p0).norm(), l).duration();
  EXPECT_GE(b.duration(), straight);
  EXPECT_NEAR(time_to_stop_at(p0, v0, target, l), b.duration(), 1e-12);
}

TEST(TimeToReach, FromRestMatchesOneD) {
  MotionLimits l{4, 4, 3, 0};
  EXPECT_NEAR(time_to_reach({0, 0}, {0, 0}, {0.3, 0.4}, l), pass_time_1d(0, 0, 0.5, 4, 4, 3), 1e-6);
  l.reaction_delay = 0.2;
  EXPECT_NEAR(time_to_reach({0, 0}, {0, 0}, {2, 0}, l), 0.2 + pass_time_1d(0, 0, 2, 4, 4, 3), 1e-6);
  // Already moving towards the target helps; moving sideways costs.
  l.reaction_delay = 0;
  double rest = time_to_reach({0, 0}, {0, 0}, {2, 0}, l);
  EXPECT_LT(time_to_reach({0, 0}, {2, 0}, {2, 0}, l), rest);
  EXPECT_GT(time_to_reach({0, 0}, {0, 2}, {2, 0}, l), rest);
  EXPECT_LE(time_to_reach({0, 0}, {0, 0}, {2, 0}, l), time_to_stop_at({0, 0}, {0, 0}, {2, 0}, l));
}

}  // namespace sslkit
