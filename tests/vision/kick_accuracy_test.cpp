// Regression guard for issue 5's kick bars, per class of true kick (score.hpp:
// kicker kicks vs robot collisions), on a scenario log made in-process (lib/sim,
// 8 cameras at 75 Hz, 5 % / 2 % misses) and scored by `ssl-evaluate vision`'s code.
// Thresholds a little looser than the measured values; /work/notes/s3-kick.md,
// s4-collide.md and bench-vision.md have the full-length numbers.
#include <gtest/gtest.h>

#include "fuse_and_score.hpp"

using namespace sslkit;
using namespace sslkit::vision;
using sslkit::vision::test::fuse_and_score;

// Kicker kicks and robot collisions (robots wandering through a rolling ball, a
// kicker, camera seams), both noise levels of the bars.
TEST(VisionKickAccuracy, RecallPerClassAndFalseKicks) {
  for (double sigma : {0.0015, 0.003}) {
    const VisionScore s = fuse_and_score({"moving", "flat-kicks", "camera-seams"}, sigma, 21, 40);
    EXPECT_EQ(s.nan_values, 0u);
    ASSERT_GE(s.kicker_counted, 5u);
    // Bar 99 % for kicks >= 1 m/s of both classes; delay median <= 2 frames over both.
    // Measured (session 4, launch cue): 8/8 kicker kicks (delay median 1.31), 5/5 robot
    // collisions (1.79), all 1.44, 0 false kicks at both noise levels.
    EXPECT_GE(s.kicker_recall, 0.95) << "sigma " << sigma;
    EXPECT_LE(s.kicker_delay_median, 1.7) << "sigma " << sigma;
    ASSERT_GE(s.collision_counted, 3u);
    EXPECT_GE(s.collision_recall, 0.79) << "sigma " << sigma;
    EXPECT_LE(s.collision_delay_median, 2.1) << "sigma " << sigma;  // full runs: 2.2-3 before the launch cue
    EXPECT_LE(s.kick_delay_median, 1.7) << "sigma " << sigma;
    EXPECT_LE(s.false_kicks, 1u) << "sigma " << sigma;
  }
}
