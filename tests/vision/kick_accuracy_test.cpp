// Regression guard for issue 5's kick bars, per class of true kick (score.hpp:
// kicker kicks vs robot collisions), on a scenario log made in-process (lib/sim,
// 8 cameras at 75 Hz, 5 % / 2 % misses) and scored by `ssl-evaluate vision`'s code.
// Thresholds a little looser than the measured values; /work/notes/s3-kick.md and
// bench-vision.md have the full-length numbers.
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
    // Bar 99 % for kicks >= 1 m/s: kicker kicks 186/186 on seeds 1-6 (s3-kick.md).
    EXPECT_GE(s.kicker_recall, 0.95) << "sigma " << sigma;
    EXPECT_LE(s.kicker_delay_median, 2.2) << "sigma " << sigma;  // bar 2 frames; 1.5-1.8 measured
    // Collisions are harder (75-100 % per run on seeds 1-6); the guard only catches a collapse.
    if (s.collision_counted >= 3) {
      EXPECT_GE(s.collision_recall, 0.6) << "sigma " << sigma;
    }
    // 0-4 per 5 min measured after the over-ground check (3-17 before).
    EXPECT_LE(s.false_kicks, 3u) << "sigma " << sigma;
  }
}
