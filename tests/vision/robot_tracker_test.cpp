#include "vision/robot_tracker.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "core/rng.hpp"

using namespace sslkit;
using namespace sslkit::vision;

TEST(VisionRobotTracker, FiltersNoiseOnConstantVelocity) {
  RobotTrackerParams p;
  Rng rng(11);
  const Vec2 v(1.2, -0.4);
  const double dt = 1 / 75.0;
  RobotTracker tr(p, 0, Vec2(0, 0), 0.0);
  double se = 0, se_raw = 0;
  int n = 0;
  for (int k = 1; k < 300; ++k) {
    const double t = k * dt;
    const Vec2 truth = v * t;
    const Vec2 z = truth + Vec2(rng.normal(0, 0.0015), rng.normal(0, 0.0015));
    ASSERT_EQ(tr.update(t, z, 0.3 * t + rng.normal(0, 0.01)), RobotUpdate::kAccepted);
    if (k > 50) {
      se += (tr.predict(t).pos - truth).squaredNorm();
      se_raw += (z - truth).squaredNorm();
      ++n;
    }
  }
  const double rmse = std::sqrt(se / n), raw = std::sqrt(se_raw / n);
  EXPECT_LT(rmse, 0.75 * raw);
  EXPECT_LT(rmse, 0.0016);
  const RobotEstimate e = tr.predict(300 * dt);
  EXPECT_NEAR(e.vel.x(), 1.2, 0.05);
  EXPECT_NEAR(e.omega, 0.3, 0.15);
}

TEST(VisionRobotTracker, RejectsNinetyDegreePatternMisread) {
  RobotTrackerParams p;
  RobotTracker tr(p, 0, Vec2(1, 1), 0.5);
  const double dt = 1 / 75.0;
  for (int k = 1; k < 20; ++k) tr.update(k * dt, Vec2(1, 1), 0.5);
  EXPECT_EQ(tr.update(20 * dt, Vec2(1, 1), 0.5 + kPi / 2), RobotUpdate::kRejectedOrientation);
  EXPECT_NEAR(tr.predict(20 * dt).orientation, 0.5, 0.01);
  EXPECT_EQ(tr.update(21 * dt, Vec2(1, 1), 0.5), RobotUpdate::kAccepted);
}

TEST(VisionRobotTracker, UnwrapsOrientationAcrossPi) {
  RobotTrackerParams p;
  const double w = 6.0;  // rad/s, several turns
  const double dt = 1 / 75.0;
  RobotTracker tr(p, 0, Vec2(0, 0), 0.0);
  for (int k = 1; k < 400; ++k) {
    const double t = k * dt;
    ASSERT_EQ(tr.update(t, Vec2(0, 0), wrap_angle(w * t)), RobotUpdate::kAccepted) << k;
  }
  const RobotEstimate e = tr.predict(399 * dt);
  EXPECT_NEAR(e.omega, w, 0.1);
  EXPECT_NEAR(wrap_angle(e.orientation - w * 399 * dt), 0, 0.02);
  EXPECT_GT(e.orientation, 2 * kPi);  // continuous, not wrapped
}

TEST(VisionRobotTracker, GatesJumpsAndResetsAfterPersistentOnes) {
  RobotTrackerParams p;
  const double dt = 1 / 75.0;
  RobotTracker tr(p, 0, Vec2(0, 0), 0.0);
  for (int k = 1; k < 10; ++k) tr.update(k * dt, Vec2(0, 0), 0.0);
  // A single far detection (another robot's misread id) is refused.
  EXPECT_EQ(tr.update(10 * dt, Vec2(0.5, 0), 0.0), RobotUpdate::kRejectedPosition);
  EXPECT_EQ(tr.update(11 * dt, Vec2(0, 0), 0.0), RobotUpdate::kAccepted);
  // The robot was placed elsewhere: after a few frames the tracker follows.
  RobotUpdate last = RobotUpdate::kAccepted;
  for (int k = 12; k < 20 && last != RobotUpdate::kReset; ++k) last = tr.update(k * dt, Vec2(2, 2), 0.0);
  EXPECT_EQ(last, RobotUpdate::kReset);
  EXPECT_NEAR(tr.predict(20 * dt).pos.x(), 2, 0.01);
}

// A robot-robot contact: the velocity turns from 3 m/s along -x to 1.8 m/s along +y
// within one frame. With the velocity opened on the > 6 sigma innovation the tracker
// is on the new motion within a few frames; without it (jump_chi2 = 0) the IMM's
// manoeuvre mode needs much longer. Plain noise never triggers it (the
// constant-velocity test above runs with it on).
TEST(VisionRobotTracker, FollowsAVelocityStepFromAContact) {
  auto worst_after = [](double jump_chi2) {
    RobotTrackerParams p;
    p.jump_chi2 = jump_chi2;
    Rng rng(3);
    const double dt = 1 / 75.0, t_hit = 1.0;
    auto truth = [&](double t) {
      return t < t_hit ? Vec2(-3.0 * t, 0.0) : Vec2(-3.0 * t_hit, 1.8 * (t - t_hit));
    };
    RobotTracker tr(p, 0, truth(0), 0.0);
    double worst = 0;
    for (int k = 1; k < 120; ++k) {
      const double t = k * dt;
      const Vec2 z = truth(t) + Vec2(rng.normal(0, 0.0015), rng.normal(0, 0.0015));
      tr.update(t, z, 0.0);
      if (t > t_hit + 3.5 * dt) worst = std::max(worst, (tr.predict(t).pos - truth(t)).norm());
    }
    return worst;
  };
  const double with = worst_after(RobotTrackerParams{}.jump_chi2), without = worst_after(0);
  EXPECT_LT(with, 0.004);   // 2.5 mm measured (11.1 mm without)
  EXPECT_LT(with, 0.5 * without);
}
