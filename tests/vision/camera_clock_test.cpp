#include "vision/camera_clock.hpp"

#include <gtest/gtest.h>

#include "core/rng.hpp"
#include "vision/detection.hpp"

using namespace sslkit;
using namespace sslkit::vision;

TEST(VisionCameraClock, EstimatesIntervalJitterAndMissedFrames) {
  CameraClock clk;
  Rng rng(3);
  const double interval = 1.0 / 74.6;
  std::uint32_t fn = 500;
  for (int i = 0; i < 300; ++i) {
    fn += (i % 50 == 49) ? 3 : 1;  // two frames lost every 50
    CameraFrame f;
    f.frame_number = fn;
    f.t_capture = 1000 + (fn - 500) * interval + rng.normal(0, 0.0005);
    f.t_capture_camera = f.t_capture - 1000 + 0.25;  // camera clock runs from its own origin
    f.t_receive = f.t_capture + 0.003 + std::abs(rng.normal(0, 0.001));
    clk.observe(f);
  }
  ASSERT_TRUE(clk.ready());
  EXPECT_NEAR(clk.frame_interval(), interval, 2e-5);
  EXPECT_NEAR(clk.frame_rate(), 74.6, 0.1);
  EXPECT_NEAR(clk.jitter(), 0.0005, 0.00015);
  EXPECT_EQ(clk.missed(), 2u * 6);
  EXPECT_NEAR(clk.camera_clock_offset(), 1000 - 0.25, 0.001);
  EXPECT_NEAR(clk.receive_offset(), 0.003, 0.0005);
}

TEST(VisionCameraClock, RegressionTimeRemovesJitterAndCameraClockIsUsed) {
  CameraClock clk;
  Rng rng(4);
  const double interval = 1.0 / 75;
  CameraFrame last;
  double err_raw = 0, err_reg = 0;
  int n = 0;
  for (int i = 0; i < 200; ++i) {
    CameraFrame f;
    f.frame_number = static_cast<std::uint32_t>(i);
    const double truth = 50 + i * interval;
    f.t_capture = truth + rng.normal(0, 0.001);
    f.t_capture_camera = truth - 40;  // exact camera clock
    clk.observe(f);
    if (i > 120) {
      err_raw += std::abs(clk.corrected_time(f, TimeSource::kCapture) - truth);
      err_reg += std::abs(clk.corrected_time(f, TimeSource::kRegression) - truth);
      EXPECT_NEAR(clk.corrected_time(f, TimeSource::kCameraClock), truth, 0.0005);
      ++n;
    }
    last = f;
  }
  EXPECT_LT(err_reg, 0.5 * err_raw);
}

TEST(VisionCameraClock, RestartsOnLargeGapOrBackwardsFrameNumber) {
  CameraClock clk;
  CameraFrame f;
  for (int i = 0; i < 20; ++i) {
    f.frame_number = static_cast<std::uint32_t>(i);
    f.t_capture = i / 75.0;
    clk.observe(f);
  }
  EXPECT_TRUE(clk.ready());
  f.frame_number = 5;  // vision restarted
  f.t_capture = 100;
  EXPECT_EQ(clk.observe(f), 0u);
  EXPECT_EQ(clk.resets(), 1u);
  EXPECT_FALSE(clk.ready());
  f.frame_number = 500;  // long outage
  f.t_capture = 110;
  clk.observe(f);
  EXPECT_EQ(clk.resets(), 2u);
  EXPECT_EQ(clk.missed(), 0u);
}
