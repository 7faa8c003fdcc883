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

// chip_fit_samples gives exactly the samples the fit used: every sample before any
// fitted touchdown from a camera with a known position, so chip and flat are
// compared on the same data. A sample before the fitted kick time is the resting
// ball at the kick point (tau clamped to 0, as in the flat fit): it counts, so
// the sample count does not depend on the kick time.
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
  EXPECT_NEAR(f.t0, 40, 0.003);
  const std::vector<KickSample> used = chip_fit_samples(f, s, cams);
  EXPECT_EQ(static_cast<int>(used.size()), f.n);
  EXPECT_EQ(f.n, 13);
  for (const auto& u : used) {
    EXPECT_LE(u.t, f.t_end);
    EXPECT_NE(u.camera, 99u);
  }
}

// The fitted kick time is not biased late. When a sample before the kick time was
// dropped, each later kick time saved that sample's residual: the fit preferred
// kick times after the first detection (+10 ms on the simulator's logs), lost
// that detection and bent the parabola.
TEST(VisionChipEstimator, KickTimeNotBiasedByTheFirstDetection) {
  BallParams m;
  CameraPositions cams;
  const Vec3 cam(0, 0, 4.0);
  cams.set(0, cam);
  Rng rng(25);
  double late = 0;
  int n_used = 0;
  const int trials = 40;
  for (int trial = 0; trial < trials; ++trial) {
    const Vec2 p0(-1.0, 1.2);
    const Vec3 v = chip_velocity(rng.uniform(4.5, 5.5), rng.uniform(0.6, 0.8), rng.uniform(-0.3, 0.3));
    const ChipBall truth(p0, v, m);
    std::vector<KickSample> s;
    const double phase = rng.uniform(0.001, 0.004);  // first detection right after the kick
    for (int k = 0; k < 7; ++k) {
      const double tau = phase + k / 75.0;
      s.push_back({50 + tau, project_to_ground(truth.state_at(tau).pos, cam, 0.0215) +
                                 Vec2(rng.normal(0, 0.0015), rng.normal(0, 0.0015)), 0});
    }
    const ChipFit f = fit_chip(s, 50, cams, m);
    ASSERT_TRUE(f.ok);
    n_used += f.n;
    late += f.t0 - 50;
  }
  // Measured: -1.8 ms and 278 of 280 samples used (dropping them: +9.4 ms, 241).
  EXPECT_LT(std::abs(late / trials), 0.003);  // mean kick-time error [s]
  EXPECT_GE(n_used, 7 * trials - 7);
}

// --- chip vs flat (test_chip): likelihood ratio with the kicker's line ---------

namespace {

// One camera's detections of a kick from a kicker at `p0` facing `heading`, 8 camera
// frames long (what the scorer reads: 8 frames after the kick), sigma 1.5 mm.
std::vector<KickSample> one_camera_kick(const BallTrajectory& tr, const Vec3& cam, double sigma, Rng& rng,
                                        int frames = 7) {
  std::vector<KickSample> s;
  const double phase = rng.uniform(0.001, 1 / 75.0);
  for (int k = 0; k < frames; ++k) {
    const double tau = phase + k / 75.0;
    const Vec3 b = tr.state_at(tau).pos;
    s.push_back({30 + tau, project_to_ground(b, cam, 0.0215) + Vec2(rng.normal(0, sigma), rng.normal(0, sigma)), 0});
  }
  return s;
}

KickPrior line_of(const Vec2& p0, double heading, double speed) {
  KickPrior k;
  k.has_line = true;
  k.p0 = p0;
  k.dir = Vec2(std::cos(heading), std::sin(heading));
  k.speed = speed;
  return k;
}

}  // namespace

// A 0.35-0.45 m chip seen by one camera for 7 detections (~8 frames), 1.2 m to the
// side of the camera's nadir: its ground projection leaves the kicker's line, which
// the flat model cannot follow. Without the line the same data are not enough
// (the old F test needed 9-10 frames). Flat kicks on the same line are never chips,
// tested as the filter tests them: at every sample count on the way.
TEST(VisionChipTest, KickerLineDecidesOneCameraChipsWithinEightFrames) {
  BallParams m;
  CameraPositions cams;
  const Vec3 cam(0, 0, 4.0);
  cams.set(0, cam);
  const ChipTestParams tp;
  int chips_line = 0, chips_free = 0, flats_called = 0;
  Rng rng(31);
  for (int trial = 0; trial < 20; ++trial) {
    const double heading = rng.uniform(-0.3, 0.3);
    const Vec2 p0(-1.0, 1.2);
    const double speed = rng.uniform(4.5, 5.5), el = rng.uniform(0.6, 0.8);
    const Vec3 v(speed * std::cos(el) * std::cos(heading), speed * std::cos(el) * std::sin(heading),
                 speed * std::sin(el));
    const std::vector<KickSample> chip = one_camera_kick(BallTrajectory(ChipBall(p0, v, m)), cam, 0.0015, rng);
    const Vec2 vh = v.head<2>();
    const KickPrior line = line_of(p0, heading, vh.norm());
    const ChipTest with = test_chip(chip, 30, p0, vh, line, 0.0015, cams, m, {}, {}, tp);
    KickPrior none = line;
    none.has_line = false;
    const ChipTest without = test_chip(chip, 30, p0, vh, none, 0.0015, cams, m, {}, {}, tp);
    chips_line += with.chip;
    chips_free += without.chip;
    if (with.comparable && without.comparable) {
      EXPECT_GT(with.llr, without.llr);
    }

    const Vec2 vf = Vec2(std::cos(heading), std::sin(heading)) * rng.uniform(2.0, 6.5);
    const std::vector<KickSample> flat =
        one_camera_kick(BallTrajectory(FlatBall::kicked(p0, vf, m)), cam, 0.0015, rng, 30);
    for (int n = tp.min_samples; n <= 30; ++n) {  // every test the filter makes on the way
      const std::vector<KickSample> part(flat.begin(), flat.begin() + n);
      flats_called += test_chip(part, 30, p0, vf, line_of(p0, heading, vf.norm()), 0.0015, cams, m, {}, {}, tp).chip;
    }
  }
  EXPECT_GE(chips_line, 18);
  EXPECT_LT(chips_free, chips_line - 2);  // measured 15 vs 20
  EXPECT_EQ(flats_called, 0);
}

// The line holds only for a ball that rested in a robot's mouth; a ball that leaves
// far off the line (another robot hit it) drops the line instead of making a chip.
TEST(VisionChipTest, KickerLineOnlyFromTheMouthAndDroppedWhenFarOff) {
  const KickPrior tmpl;
  const KickerMouth mouth;
  const Vec2 robot(1, 1);
  const double heading = 0.5;
  const Vec2 h(std::cos(heading), std::sin(heading)), side(-h.y(), h.x());
  EXPECT_TRUE(kicker_line(tmpl, mouth, robot + 0.1 * h, robot, heading, Vec2::Zero(), 3 * h).has_line);
  EXPECT_FALSE(kicker_line(tmpl, mouth, robot + 0.1 * side, robot, heading, Vec2::Zero(), 3 * side).has_line);
  EXPECT_FALSE(kicker_line(tmpl, mouth, robot - 0.1 * h, robot, heading, Vec2::Zero(), -3 * h).has_line);
  const KickPrior k = kicker_line(tmpl, mouth, robot + 0.1 * h + 0.01 * side, robot, heading, Vec2(0.5, 0), 3 * h);
  ASSERT_TRUE(k.has_line);
  EXPECT_NEAR(k.deviation(Vec2(0.5, 0) + 3 * h), 0, 1e-9);
  EXPECT_NEAR(k.deviation(Vec2(0.5, 0) + 3 * side), kPi / 2, 1e-9);

  // A flat ball 1 rad off the line of a kicker (the ball was really hit by a
  // neighbour): with the line forced on, the flat model would pay for it and a
  // chip might absorb it; the test drops the line and sees a flat ball.
  BallParams m;
  CameraPositions cams;
  const Vec3 cam(0, 0, 4.0);
  cams.set(0, cam);
  Rng rng(32);
  int called = 0;
  for (int trial = 0; trial < 10; ++trial) {
    const Vec2 p0(-1.0, 1.2);
    const Vec2 vf = Vec2(std::cos(heading + 1.0), std::sin(heading + 1.0)) * 4.0;
    const std::vector<KickSample> flat =
        one_camera_kick(BallTrajectory(FlatBall::kicked(p0, vf, m)), cam, 0.0015, rng, 12);
    const ChipTest t = test_chip(flat, 30, p0, vf, line_of(p0, heading, 4.0), 0.0015, cams, m, {}, {}, {});
    called += t.chip;
    EXPECT_LT(t.llr, ChipTestParams{}.threshold);  // no evidence either way once the line is gone
  }
  EXPECT_EQ(called, 0);
}

// Hysteresis on the elevation limit too: a chip whose fitted elevation is a little
// over max_elevation (one camera: height and speed along its ray trade, and the
// fit wobbles across the limit from one detection to the next) is not called a
// chip, but once called it is not dropped for it (seed 223 at 3 mm: chip, chip,
// flat at the 8th frame, chip ...).
TEST(VisionChipTest, ChipIsNotDroppedForAnElevationJustOverTheLimit) {
  BallParams m;
  CameraPositions cams;
  const Vec3 cam(0, 0, 4.0);
  cams.set(0, cam);
  ChipTestParams tp;
  Rng rng(33);
  const Vec2 p0(-1.0, 1.2);
  const double el = tp.max_elevation + 0.5 * tp.keep_elevation_margin, speed = 4.5;
  const Vec3 v(speed * std::cos(el), 0, speed * std::sin(el));
  const std::vector<KickSample> chip = one_camera_kick(BallTrajectory(ChipBall(p0, v, m)), cam, 0.0005, rng, 12);
  const KickPrior line = line_of(p0, 0.0, v.head<2>().norm());
  const ChipTest first = test_chip(chip, 30, p0, v.head<2>(), line, 0.0015, cams, m, {}, {}, tp, false);
  const ChipTest kept = test_chip(chip, 30, p0, v.head<2>(), line, 0.0015, cams, m, {}, {}, tp, true);
  ASSERT_TRUE(first.comparable);
  EXPECT_GT(first.llr, tp.threshold);
  EXPECT_FALSE(first.chip);  // too steep to be called a chip
  EXPECT_TRUE(kept.chip);    // but a chip already is kept
  tp.keep_elevation_margin = 0;
  EXPECT_FALSE(test_chip(chip, 30, p0, v.head<2>(), line, 0.0015, cams, m, {}, {}, tp, true).chip);
}
