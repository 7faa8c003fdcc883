// Regression guard for the accuracy bars of issue 5, on small scenario logs made
// in-process by the simulator's camera model (lib/sim: 8 cameras at 75 Hz, ray
// projection of flying balls, misses, ghosts, occlusion) and scored by the same
// code as `ssl-evaluate vision`. Thresholds are a little looser than the bars;
// bench-vision.md has the full-length numbers.
#include <gtest/gtest.h>

#include "fuse_and_score.hpp"

using namespace sslkit;
using namespace sslkit::vision;
using sslkit::vision::test::fuse_and_score;

namespace {

double rmse(const VisionScore& s, const char* regime) {
  auto it = s.ball.find(regime);
  return it == s.ball.end() ? -1 : it->second.rmse;
}

}  // namespace

TEST(VisionAccuracy, RobotsAndGroundBallAtSigma1p5mm) {
  const VisionScore s = fuse_and_score({"static", "moving"}, 0.0015, 11, 8);
  EXPECT_EQ(s.nan_values, 0u);
  EXPECT_EQ(s.id_swaps, 0u);
  EXPECT_GT(s.robot_pos.n, 10000u);
  EXPECT_LT(s.robot_pos.rmse, 0.00145);     // bar 2 mm; measured 1.37 here (s4-accuracy.md: 1.37-1.40 on seeds 1-10)
  EXPECT_LT(s.robot_pos.max, 0.02);         // 11.9 mm measured: no robot flies off after the gap between the scenarios
  EXPECT_LT(s.robot_orient.rmse, 0.0055);   // bar 6 mrad; measured 5.23 here (s4-accuracy.md: 5.7-5.9)
  EXPECT_GE(rmse(s, "static"), 0.0);
  EXPECT_LT(rmse(s, "static"), 0.004);      // bar 3 mm
  EXPECT_LT(rmse(s, "rolling"), 0.004);     // bar 3 mm
}

TEST(VisionAccuracy, RobotsAtSigma3mm) {
  const VisionScore s = fuse_and_score({"moving"}, 0.003, 12, 8);
  EXPECT_EQ(s.nan_values, 0u);
  EXPECT_EQ(s.id_swaps, 0u);
  // Bar 3 mm (met on the 5-scenario runs: 2.39-2.46 mm on seeds 1-10, s4-accuracy.md).
  // This 8 s moving-only run is harder (no static robots): 3.30 measured (3.42 before
  // the session-4 fusion and contact changes, 3.68 before the IMM).
  EXPECT_LT(s.robot_pos.rmse, 0.0034);
}

TEST(VisionAccuracy, KicksAndChips) {
  const VisionScore s = fuse_and_score({"flat-kicks", "chips"}, 0.0015, 13, 30);
  EXPECT_EQ(s.nan_values, 0u);
  ASSERT_GE(s.kicks_counted, 4u);
  EXPECT_GE(s.kick_recall, 0.85);           // bar 99 %; measured 8/8 here (bench-vision.md)
  EXPECT_LE(s.kick_delay_median, 3.0);      // bar 2 frames
  EXPECT_LE(s.flats_called_chip, 1u + s.flats_counted / 10);  // bar 1 %
  // Bar 95 % of chips (apex >= 0.3 m) called chip 8 frames after the kick; 3/3 here.
  EXPECT_GE(s.chips_correct + 1, s.chips_counted);
}

// Chip vs flat 8 camera frames after the kick (the likelihood-ratio test with the
// kicker's line, chip_estimator.hpp), on chips only, both noise levels of the bars.
// Bar 95 %: measured here 11/11 at 1.5 mm and at 3 mm (session 3: 10/11, 9/11); the
// guard allows one miss of the 11 (s4-chip.md).
TEST(VisionAccuracy, ChipsWithinEightFrames) {
  const VisionScore a = fuse_and_score({"chips"}, 0.0015, 15, 120);
  const VisionScore b = fuse_and_score({"chips"}, 0.003, 15, 120);
  ASSERT_GE(a.chips_counted, 5u);
  ASSERT_GE(b.chips_counted, 5u);
  EXPECT_GE(static_cast<double>(a.chips_correct) / static_cast<double>(a.chips_counted), 0.9);
  EXPECT_GE(static_cast<double>(b.chips_correct) / static_cast<double>(b.chips_counted), 0.9);
  EXPECT_EQ(a.flats_called_chip + b.flats_called_chip, 0u);
}


// Flat kicks that roll from the start (the simulator's kicked ball can lose its
// sliding phase when it grazes the kicker's body) were called chips: the flat fit
// compared was the two-phase model, on other samples than the chip fit. Seed 4
// had 2 of 11 flat kicks called chip before (0 after).
TEST(VisionAccuracy, FlatKicksAreNotCalledChips) {
  const VisionScore s = fuse_and_score({"flat-kicks", "camera-seams"}, 0.0015, 4, 40);
  ASSERT_GE(s.flats_counted, 8u);
  EXPECT_EQ(s.flats_called_chip, 0u);       // bar <= 1 %
  EXPECT_LT(rmse(s, "rolling"), 0.004);     // bar 3 mm (a false chip spoils it)
}
