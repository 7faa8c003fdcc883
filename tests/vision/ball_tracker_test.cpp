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

// A rolling ball, one frame that missed it and saw a false blob inside the gate:
// the blob bends the track for a frame, the next detection follows the old state,
// and the jump is taken back (without it the track is lost and restarted).
TEST(VisionBallTracker, FalseBlobInAMissedFrameIsTakenBack) {
  BallTrackerParams p;
  CameraBallTracker tr(p, 0);
  std::uint64_t uid = 1;
  Rng rng(7);
  std::vector<BallAssociation> a;
  const double dt = 1 / 75.0;
  const auto truth = [](double t) { return Vec2(1.0 * t - 0.15 * t * t, 0); };
  int retracted = 0;
  for (int k = 0; k < 90; ++k) {
    const double t = k * dt;
    std::vector<BallDetection> d(1);
    if (k == 60) continue;  // missed
    d[0].pos = k == 61 ? truth(t) + Vec2(0.1, 0.3) : truth(t) + Vec2(rng.normal(0, 0.0015), rng.normal(0, 0.0015));
    a.clear();
    tr.process(t, d, &uid, roll, &a);
    ASSERT_EQ(a.size(), 1u);
    retracted += a[0].t_retracted >= 0;
    if (k > 61) EXPECT_EQ(a[0].uid, 1u) << "frame " << k;
  }
  EXPECT_EQ(retracted, 1);
  EXPECT_EQ(tr.stats().retracted, 1u);
  EXPECT_EQ(tr.stats().new_tracks, 1u);
  ASSERT_EQ(tr.hypotheses().size(), 1u);
  EXPECT_LT((tr.hypotheses()[0].pos_at(89 * dt) - truth(89 * dt)).norm(), 0.003);
}

// A kick: the jump is real, the next detections follow the new state, nothing is taken back.
TEST(VisionBallTracker, KickIsNotTakenBack) {
  BallTrackerParams p;
  CameraBallTracker tr(p, 0);
  std::uint64_t uid = 1;
  Rng rng(8);
  std::vector<BallAssociation> a;
  const double dt = 1 / 75.0, t_kick = 0.5;
  for (int k = 0; k < 60; ++k) {
    const double t = k * dt;
    const Vec2 b = t < t_kick ? Vec2(0, 0) : Vec2(5.0 * (t - t_kick), 0);
    std::vector<BallDetection> d(1);
    d[0].pos = b + Vec2(rng.normal(0, 0.0015), rng.normal(0, 0.0015));
    a.clear();
    tr.process(t, d, &uid, roll, &a);
    ASSERT_EQ(a.size(), 1u);
    EXPECT_LT(a[0].t_retracted, 0) << "frame " << k;
    EXPECT_EQ(a[0].uid, 1u) << "frame " << k;
  }
  EXPECT_EQ(tr.stats().retracted, 0u);
}
