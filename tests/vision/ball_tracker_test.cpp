#include "vision/ball_tracker.hpp"

#include <gtest/gtest.h>

#include "core/rng.hpp"

using namespace sslkit;
using namespace sslkit::vision;

namespace {
auto roll = [](std::uint64_t, const Vec2& v, double dt) { return rolling_acceleration(v, -0.3, dt); };
}

TEST(VisionBallTracker, KeepsSeparateHypothesesAndTracksARollingBall) {
  BallTrackerParams p;
  CameraBallTracker tr(p, 0);
  std::uint64_t uid = 1;
  Rng rng(5);
  std::vector<BallAssociation> a;
  const double dt = 1 / 75.0;
  double se = 0;
  int n = 0;
  for (int k = 0; k < 150; ++k) {
    const double t = k * dt;
    // Rolling ball decelerating at 0.3 m/s^2 from 1 m/s, plus a static blob.
    const double s = 1.0 * t - 0.15 * t * t;
    std::vector<BallDetection> d(2);
    d[0].pos = Vec2(s, 0) + Vec2(rng.normal(0, 0.0015), rng.normal(0, 0.0015));
    d[1].pos = Vec2(-2, 1);
    a.clear();
    tr.process(t, d, &uid, roll, &a);
    ASSERT_EQ(a.size(), 2u);
    if (k > 40) {
      for (const auto& h : tr.hypotheses())
        if (h.pos_at(t).x() > -1) se += (h.pos_at(t) - Vec2(s, 0)).squaredNorm(), ++n;
    }
  }
  EXPECT_EQ(tr.hypotheses().size(), 2u);
  EXPECT_EQ(tr.stats().new_tracks, 2u);
  EXPECT_LT(std::sqrt(se / n), 0.0012);
}

TEST(VisionBallTracker, RejectsClutter) {
  BallTrackerParams p;
  CameraBallTracker tr(p, 0);
  std::uint64_t uid = 1;
  std::vector<BallAssociation> a;
  std::vector<BallDetection> d(6);
  for (int i = 0; i < 5; ++i) d[i].pos = Vec2(1 + 0.05 * i, 1);  // a hand full of pink blobs
  d[5].pos = Vec2(-3, 0);
  tr.process(0, d, &uid, roll, &a);
  EXPECT_EQ(tr.stats().clutter, 5u);
  ASSERT_EQ(a.size(), 1u);
  EXPECT_NEAR(a[0].raw.x(), -3, 1e-12);
}

TEST(VisionBallTracker, ExpiresUnseenHypotheses) {
  BallTrackerParams p;
  CameraBallTracker tr(p, 0);
  std::uint64_t uid = 1;
  std::vector<BallAssociation> a;
  std::vector<BallDetection> d(1);
  tr.process(0, d, &uid, roll, &a);
  tr.expire(0.4);
  EXPECT_EQ(tr.hypotheses().size(), 1u);
  tr.expire(0.6);
  EXPECT_TRUE(tr.hypotheses().empty());
}
