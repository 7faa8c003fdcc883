#include <gtest/gtest.h>

#include "core/rng.hpp"
#include "scene.hpp"
#include "vision/chip_estimator.hpp"
#include "vision/flat_kick_estimator.hpp"

using namespace sslkit;
using namespace sslkit::vision;

TEST(VisionFlatKickEstimator, FitsTwoPhaseModel) {
  BallParams m;
  Rng rng(21);
  const Vec2 p0(1, -1), v0(4.0, 1.0);
  const FlatBall truth = FlatBall::kicked(p0, v0, m);
  std::vector<KickSample> s;
  for (int k = 1; k <= 40; ++k) {
    const double t = 10 + k / 75.0 + 0.004;
    s.push_back({t, truth.pos_at(t - 10) + Vec2(rng.normal(0, 0.002), rng.normal(0, 0.002)), 0});
  }
  // A rough first guess, as the detector gives it.
  FlatKickFit f = fit_flat_kick(s, 10, Vec2(1.02, -1.01), Vec2(3.5, 0.8), m);
  ASSERT_TRUE(f.ok);
  EXPECT_NEAR(f.v0.x(), 4.0, 0.04);
  EXPECT_NEAR(f.v0.y(), 1.0, 0.04);
  EXPECT_NEAR((f.p0 - p0).norm(), 0, 0.01);
  EXPECT_LT(f.rms, 0.004);
  EXPECT_NEAR((f.traj.stop_pos() - truth.stop_pos()).norm(), 0, 0.1);
}

TEST(VisionChipEstimator, FitsParabolaThroughCameraRays) {
  BallParams m;
  test::Rig rig;
  const CameraPositions cams = rig.positions();
  Rng rng(22);
  const Vec2 p0(-0.5, 0.3);
  const Vec3 v0 = chip_velocity(4.5, 0.7, 0.2);  // apex ~0.43 m
  const ChipBall truth(p0, v0, m);
  std::vector<KickSample> s;
  for (int k = 1; k <= 12; ++k) {
    const double tau = k / 75.0 + 0.005;
    const Vec3 b = truth.state_at(tau).pos;
    for (std::uint32_t c = 0; c < 8; ++c) {
      const Vec2 g = project_to_ground(b, cams.pos(c), 0.0215);
      if (!rig.sees(static_cast<int>(c), g)) continue;
      s.push_back({20 + tau, g + Vec2(rng.normal(0, 0.0015), rng.normal(0, 0.0015)), c});
    }
  }
  ChipFit f = fit_chip(s, 20.003, cams, m);
  ASSERT_TRUE(f.ok);
  EXPECT_NEAR(f.v0.z(), v0.z(), 0.25);
  EXPECT_NEAR(f.apex(), v0.z() * v0.z() / (2 * 9.81), 0.05);
  EXPECT_NEAR((f.v0.head<2>() - v0.head<2>()).norm(), 0, 0.2);
  EXPECT_LT(f.rms, 0.004);

  // A flat kick: the parabola explains it no better than the flat model does
  // (which is what keeps flat kicks from being called chips).
  std::vector<KickSample> flat;
  const FlatBall fb = FlatBall::kicked(p0, Vec2(4, 0.5), m);
  for (int k = 1; k <= 12; ++k)
    flat.push_back({20 + k / 75.0, fb.pos_at(k / 75.0) + Vec2(rng.normal(0, 0.0015), rng.normal(0, 0.0015)), 1});
  ChipFit g = fit_chip(flat, 20, cams, m);
  FlatKickFit h = fit_flat_kick(flat, 20, p0, Vec2(4, 0.5), m);
  ASSERT_TRUE(g.ok);
  ASSERT_TRUE(h.ok);
  EXPECT_GT(g.rms, 0.5 * h.rms);
  EXPECT_LT(h.rms, 0.003);
}

// A ball that rolls from the start (pushed off a robot, or a kick that grazed the
// robot's body on its way out): the two-phase model leaves a growing residual,
// which a chip model would absorb; the best-of-both fit finds the rolling ball.
TEST(VisionFlatKickEstimator, FitsBallRollingFromTheStart) {
  BallParams m;
  Rng rng(23);
  const Vec2 p0(0.5, 0.2), v0(-0.9, 2.9);
  const FlatBall truth = FlatBall::rolling(p0, v0, m);
  std::vector<KickSample> s;
  for (int k = 1; k <= 30; ++k) {
    const double t = 30 + k / 75.0;
    s.push_back({t, truth.pos_at(t - 30) + Vec2(rng.normal(0, 0.0015), rng.normal(0, 0.0015)), 0});
  }
  const FlatKickFit two_phase = fit_flat_kick(s, 30, p0, v0, m);
  const FlatKickFit best = fit_flat_kick_best(s, 30, p0, v0, m);
  ASSERT_TRUE(two_phase.ok);
  ASSERT_TRUE(best.ok);
  EXPECT_FALSE(two_phase.rolling);
  EXPECT_TRUE(best.rolling);
  EXPECT_GT(two_phase.rms, 0.004);  // the two-phase model cannot follow it
  EXPECT_LT(best.rms, 0.003);       // noise level (2-D rms of 1.5 mm per axis)
  EXPECT_NEAR((best.v0 - v0).norm(), 0, 0.03);
  // A ball that does slide is still fitted by the two-phase model.
  std::vector<KickSample> k2;
  const FlatBall kicked = FlatBall::kicked(p0, v0, m);
  for (int k = 1; k <= 30; ++k)
    k2.push_back({30 + k / 75.0, kicked.pos_at(k / 75.0) + Vec2(rng.normal(0, 0.0015), rng.normal(0, 0.0015)), 0});
  const FlatKickFit b2 = fit_flat_kick_best(k2, 30, p0, v0, m);
  ASSERT_TRUE(b2.ok);
  EXPECT_FALSE(b2.rolling);
  EXPECT_LT(b2.rms, 0.003);
}

// chip_fit_samples gives exactly the samples the fit used: after the fitted kick
// time (not the resting ball before it) and before any fitted touchdown, so chip
// and flat can be compared on the same data (before, the flat fit kept the
// pre-kick sample, the two never had the same count and the decision froze).
TEST(VisionChipEstimator, ReportsTheSamplesItUsed) {
  BallParams m;
  test::Rig rig;
  const CameraPositions cams = rig.positions();
  Rng rng(24);
  const Vec2 p0(0.4, -0.2);
  const Vec3 v0 = chip_velocity(4.5, 0.7, -0.3);
  const ChipBall truth(p0, v0, m);
  std::vector<KickSample> s;
  s.push_back({40 - 0.01, p0, 0});  // the resting ball just before the kick
  for (int k = 1; k <= 12; ++k) {
    const double tau = k / 75.0 + 0.004;
    const Vec3 b = truth.state_at(tau).pos;
    const Vec2 g = project_to_ground(b, cams.pos(0), 0.0215);
    s.push_back({40 + tau, g + Vec2(rng.normal(0, 0.0015), rng.normal(0, 0.0015)), 0});
  }
  s.push_back({40.1, p0, 99});  // a camera without a known position
  const ChipFit f = fit_chip(s, 40.003, cams, m);
  ASSERT_TRUE(f.ok);
  EXPECT_LT(f.rms, 0.004);
  const std::vector<KickSample> used = chip_fit_samples(f, s, cams);
  EXPECT_EQ(static_cast<int>(used.size()), f.n);
  EXPECT_EQ(f.n, 12);
  for (const auto& u : used) {
    EXPECT_GE(u.t, f.t0);
    EXPECT_LE(u.t, f.t_end);
    EXPECT_NE(u.camera, 99u);
  }
}
