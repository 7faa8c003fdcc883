#include "model/ball_model.hpp"

#include <gtest/gtest.h>

#include "model/intercept.hpp"
#include "ssl_vision_geometry.pb.h"
#include "sslkit.pb.h"

namespace sslkit {

TEST(FlatBall, PureRollingStopDistanceIsV2Over2A) {
  for (double v : {0.5, 2.0, 6.5}) {
    FlatBall b = FlatBall::rolling({1, 2}, {v * 0.6, v * 0.8}, BallParams{});
    double a = 0.26;
    EXPECT_NEAR(b.stop_distance(), v * v / (2 * a), 1e-9);
    EXPECT_NEAR(b.stop_time(), v / a, 1e-9);
    Vec2 expect = Vec2(1, 2) + Vec2(0.6, 0.8) * (v * v / (2 * a));
    EXPECT_NEAR((b.stop_pos() - expect).norm(), 0, 1e-9);
    // At half the stop time the ball has covered 3/4 of the distance.
    EXPECT_NEAR(b.distance_at(b.stop_time() / 2), 0.75 * b.stop_distance(), 1e-9);
    EXPECT_NEAR((b.pos_at(1e6) - b.stop_pos()).norm(), 0, 1e-12);
    EXPECT_EQ(b.speed_at(b.stop_time() + 1), 0);
  }
}

TEST(FlatBall, TwoPhaseStopDistance) {
  BallParams p;  // -3.0, -0.26, 0.64
  double v0 = 6.5, vs = 0.64 * v0;
  double expect = (v0 * v0 - vs * vs) / (2 * 3.0) + vs * vs / (2 * 0.26);
  FlatBall b = FlatBall::kicked({0, 0}, {v0, 0}, p);
  EXPECT_NEAR(b.stop_distance(), expect, 1e-9);
  EXPECT_NEAR(b.stop_time(), (v0 - vs) / 3.0 + vs / 0.26, 1e-9);
  EXPECT_NEAR(b.switch_time(), (v0 - vs) / 3.0, 1e-12);
  EXPECT_NEAR(b.speed_at(b.switch_time()), vs, 1e-9);
}

TEST(FlatBall, TravelTimesMatchPlanningTable) {
  // PLANNING.md §3.2 (2025 defaults): 6.5 m/s covers 4 m in 0.74 s, at 4.27 m/s.
  FlatBall b = FlatBall::kicked({0, 0}, {0, 6.5}, BallParams{});
  EXPECT_NEAR(b.time_at_distance(2), 0.33, 0.006);
  EXPECT_NEAR(b.time_at_distance(4), 0.74, 0.006);
  EXPECT_NEAR(b.time_at_distance(8), 1.73, 0.006);
  EXPECT_NEAR(b.speed_at(b.time_at_distance(4)), 4.27, 0.006);
  FlatBall slow = FlatBall::kicked({0, 0}, {3, 0}, BallParams{});
  EXPECT_EQ(slow.time_at_distance(9), kInf);
  EXPECT_NEAR(slow.stop_distance(), 8.0, 0.05);
}

TEST(FlatBall, TimeAtDistanceInvertsDistanceAt) {
  FlatBall b = FlatBall::kicked({0.5, -1}, {-3, 2}, BallParams{});
  for (double t = 0; t < b.stop_time(); t += 0.137) {
    double d = b.distance_at(t);
    EXPECT_NEAR(b.time_at_distance(d), t, 1e-7) << t;
  }
  EXPECT_NEAR(b.time_at_distance(b.stop_distance()), b.stop_time(), 1e-6);
}

TEST(FlatBall, TimeToPointOnAndOffThePath) {
  FlatBall b = FlatBall::kicked({0, 0}, {4, 0}, BallParams{});
  EXPECT_NEAR(b.time_to_point({2, 0}), b.time_at_distance(2), 1e-12);
  EXPECT_EQ(b.time_to_point({2, 0.2}, 0.1), kInf);
  // Within tolerance: arrives when it first comes within 0.1 m.
  EXPECT_NEAR(b.time_to_point({2, 0.06}, 0.1), b.time_at_distance(2 - 0.08), 1e-9);
  EXPECT_EQ(b.time_to_point({-1, 0}, 0.1), kInf);
  EXPECT_EQ(b.time_to_point({0.05, 0}, 0.1), 0);
  EXPECT_NEAR(b.time_at_speed(1.0), b.switch_time() + (0.64 * 4 - 1.0) / 0.26, 1e-9);
}

TEST(FlatBall, BallAtRestStaysPut) {
  FlatBall b = FlatBall::kicked({1, 1}, {0, 0}, BallParams{});
  EXPECT_EQ(b.stop_time(), 0);
  EXPECT_EQ(b.pos_at(3), Vec2(1, 1));
  EXPECT_EQ(b.time_at_distance(0.1), kInf);
}

TEST(ChipBall, FirstTouchdownIsTwoVzVxyOverG) {
  BallParams p;
  for (double speed : {3.0, 4.0, 5.0, 6.5}) {
    Vec3 v = chip_velocity(speed, kPi / 4, 0.3);
    ChipBall c(Vec2(0, 0), v, p);
    double vxy = v.head<2>().norm();
    double expect = 2 * v.z() * vxy / p.gravity;
    ASSERT_GE(c.hops(), 1);
    EXPECT_NEAR(c.touchdown_pos(0).norm(), expect, 1e-9);
    EXPECT_NEAR(c.touchdown_time(0), 2 * v.z() / p.gravity, 1e-12);
    EXPECT_NEAR(c.height_at(v.z() / p.gravity), v.z() * v.z() / (2 * p.gravity), 1e-9);
  }
  // PLANNING.md §3.3: 6.5 m/s at 45 deg lands at 4.31 m after 0.94 s, second hop 1.62 m / 0.44 s.
  ChipBall c(Vec2(0, 0), chip_velocity(6.5, kPi / 4, 0), p);
  EXPECT_NEAR(c.touchdown_pos(0).x(), 4.31, 0.01);
  EXPECT_NEAR(c.touchdown_time(0), 0.94, 0.01);
  EXPECT_NEAR(c.touchdown_pos(1).x() - c.touchdown_pos(0).x(), 1.62, 0.01);
  EXPECT_NEAR(c.touchdown_time(1) - c.touchdown_time(0), 0.44, 0.01);
}

TEST(ChipBall, HopsShrinkByTheDampingsThenRoll) {
  BallParams p;
  ChipBall c(Vec2(0, 0), Vec3(3, 0, 3), p);
  ASSERT_GE(c.hops(), 3);
  // Second hop: vz * damping_z, vxy * first-hop damping; third: later-hop damping.
  double t0 = c.touchdown_time(0), t1 = c.touchdown_time(1) - t0;
  EXPECT_NEAR(t1, t0 * p.damping_z, 1e-9);
  double d1 = c.touchdown_pos(1).x() - c.touchdown_pos(0).x();
  EXPECT_NEAR(d1, 3 * p.damping_xy_first_hop * t1, 1e-9);
  double t2 = c.touchdown_time(2) - c.touchdown_time(1);
  double d2 = c.touchdown_pos(2).x() - c.touchdown_pos(1).x();
  EXPECT_NEAR(d2, 3 * p.damping_xy_first_hop * p.damping_xy_other_hops * t2, 1e-9);
  // The last hop is at least min_hop_height high; afterwards it rolls on the ground.
  double last = c.touchdown_time(c.hops() - 1) - (c.hops() > 1 ? c.touchdown_time(c.hops() - 2) : 0);
  EXPECT_GE(p.gravity * last * last / 8, p.min_hop_height * 0.999);
  EXPECT_NEAR(c.roll_start_time(), c.touchdown_time(c.hops() - 1), 1e-12);
  EXPECT_FALSE(c.airborne_at(c.roll_start_time() + 0.01));
  EXPECT_EQ(c.height_at(c.roll_start_time() + 0.5), 0);
  EXPECT_GT(c.stop_pos().x(), c.touchdown_pos(c.hops() - 1).x());
  EXPECT_NEAR(c.time_at_distance(c.distance_at(1.234)), 1.234, 1e-9);
}

TEST(ChipBall, TouchableWindowsAreBelowTheLimit) {
  BallParams p;
  ChipBall c(Vec2(0, 0), chip_velocity(5, kPi / 4, 0), p);
  auto w = c.touchable_windows();
  ASSERT_GE(w.n, 2);
  EXPECT_EQ(w.w[0].t0, 0);
  // The first window ends when the ball rises through 0.15 m.
  EXPECT_NEAR(c.height_at(w.w[0].t1), p.max_touch_height, 1e-9);
  EXPECT_EQ(w.w[w.n - 1].t1, kInf);
  for (int i = 0; i < w.n; ++i) {
    double t1 = std::min(w.w[i].t1, 20.0);
    for (double t = w.w[i].t0; t <= t1; t += (t1 - w.w[i].t0) / 20 + 1e-9)
      EXPECT_LE(c.height_at(t), p.max_touch_height + 1e-9);
    if (i + 1 < w.n) {
      EXPECT_GT(c.height_at(0.5 * (w.w[i].t1 + w.w[i + 1].t0)), p.max_touch_height);
    }
  }
}

TEST(ChipBall, AirborneStartAndFlatFallback) {
  BallParams p;
  ChipBall c = ChipBall::airborne(Vec3(0, 0, 0.5), Vec3(1, 0, 0), p);  // dropped from 0.5 m
  EXPECT_NEAR(c.touchdown_time(0), std::sqrt(2 * 0.5 / p.gravity), 1e-12);
  ChipBall flat(Vec2(0, 0), Vec3(2, 0, 0), p);
  EXPECT_EQ(flat.hops(), 0);
  EXPECT_NEAR(flat.stop_pos().x(), FlatBall::kicked({0, 0}, {2, 0}, p).stop_distance(), 1e-12);
  auto t = BallTrajectory::from_state(Vec3(0, 0, 0), Vec3(2, 0, 0), p);
  EXPECT_FALSE(t.is_chip());
  auto t2 = BallTrajectory::from_state(Vec3(0, 0, 0), Vec3(2, 0, 2), p);
  EXPECT_TRUE(t2.is_chip());
  EXPECT_GT(t2.state_at(0.1).pos.z(), 0);
}

TEST(BallParams, FromGeometryAndProto) {
  SSL_GeometryModels m;
  auto* s = m.mutable_straight_two_phase();
  s->set_acc_slide(-2.46);
  s->set_acc_roll(0.29);  // wrong sign: taken as a magnitude
  s->set_k_switch(0.7);
  BallParams p = BallParams::from_geometry(m);
  EXPECT_DOUBLE_EQ(p.acc_slide, -2.46);
  EXPECT_DOUBLE_EQ(p.acc_roll, -0.29);
  EXPECT_DOUBLE_EQ(p.k_switch, 0.7);
  EXPECT_DOUBLE_EQ(p.damping_z, BallParams{}.damping_z);  // chip model absent: default kept
  SSL_GeometryModels back;
  p.to_geometry(&back);
  EXPECT_DOUBLE_EQ(back.straight_two_phase().acc_roll(), -0.29);
  BallModel bm;
  p.to_proto(&bm);
  BallParams q = BallParams::from_proto(bm);
  EXPECT_NEAR(q.acc_slide, -2.46, 1e-6);
  EXPECT_NEAR(q.damping_xy_first_hop, 0.8, 1e-6);
}

TEST(Intercept, RobotOnThePathMeetsTheBall) {
  BallTrajectory ball(FlatBall::kicked({0, 0}, {2, 0}, BallParams{}));
  MotionLimits l = MotionLimits::own();
  Interception i = earliest_interception(ball, {1.0, 0.0}, {0, 0}, l);
  ASSERT_TRUE(i.possible());
  // It drives towards the ball: they meet between the kick point and the robot.
  EXPECT_GT(i.point.x(), 0.1);
  EXPECT_LT(i.point.x(), 1.0);
  EXPECT_LE(i.robot_time, i.t + 1e-6);
  // Just before, the robot could not yet have been there.
  Vec2 b = ball.pos_at(i.t - 0.01);
  EXPECT_GT(time_to_reach({1, 0}, {0, 0}, b + Vec2(0.09, 0), l), i.t - 0.01);
  // A 6.5 m/s pass 2 m beside a 2 m/s robot is never caught within 5 s.
  BallTrajectory fast(FlatBall::kicked({0, 0}, {6.5, 0}, BallParams{}));
  EXPECT_FALSE(earliest_interception(fast, {2.0, 2.0}, {0, 0}, l).possible());
  // A slow one is caught further down the path.
  BallTrajectory slow(FlatBall::kicked({0, 0}, {1.5, 0}, BallParams{}));
  Interception j = earliest_interception(slow, {2.0, 1.0}, {0, 0}, l);
  ASSERT_TRUE(j.possible());
  EXPECT_GT(j.point.x(), 0.5);
  EXPECT_LE(j.robot_time, j.t + 1e-6);
}

TEST(Intercept, HighChipIsOnlyCaughtWhenItComesDown) {
  BallTrajectory chip(ChipBall(Vec2(0, 0), chip_velocity(6.5, kPi / 4, 0), BallParams{}));
  Interception i = earliest_interception(chip, {3.5, 0.0}, {0, 0}, MotionLimits::own());
  ASSERT_TRUE(i.possible());
  EXPECT_LT(chip.state_at(i.t).pos.z(), 0.15 + 1e-9);
  EXPECT_GT(i.t, 0.8);  // not during the flight over the robot
  EXPECT_GT(i.point.x(), 3.9);
}

}  // namespace sslkit
