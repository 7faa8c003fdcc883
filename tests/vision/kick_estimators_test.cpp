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
