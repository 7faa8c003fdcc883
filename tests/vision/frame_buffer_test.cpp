#include "vision/frame_buffer.hpp"

#include <gtest/gtest.h>

using namespace sslkit::vision;

namespace {
CameraFrame frame(std::uint32_t cam, double t) {
  CameraFrame f;
  f.camera = cam;
  f.t = f.t_capture = t;
  return f;
}
}  // namespace

TEST(VisionFrameBuffer, ResortsWithinWindow) {
  FrameBuffer b({.window = 0.005, .capacity = 16, .late = LatePolicy::kProcess});
  std::vector<double> order;
  CameraFrame out;
  for (double t : {1.000, 1.003, 1.001, 1.006, 1.004, 1.012, 1.020}) {
    b.push(frame(0, t));
    while (b.pop(&out)) order.push_back(out.t);
  }
  while (b.pop_any(&out)) order.push_back(out.t);
  ASSERT_EQ(order.size(), 7u);
  for (std::size_t i = 1; i < order.size(); ++i) EXPECT_LE(order[i - 1], order[i]);
  EXPECT_EQ(b.stats().reordered, 2u);
  EXPECT_EQ(b.stats().late, 0u);
}

TEST(VisionFrameBuffer, LateFramesAreCountedAndHandledByPolicy) {
  for (LatePolicy pol : {LatePolicy::kProcess, LatePolicy::kDrop}) {
    FrameBuffer b({.window = 0.002, .capacity = 16, .late = pol});
    CameraFrame out;
    int released = 0;
    for (double t : {1.0, 1.01, 1.02, 1.005 /* late */, 1.03}) {
      b.push(frame(1, t));
      while (b.pop(&out)) ++released;
    }
    while (b.pop_any(&out)) ++released;
    EXPECT_EQ(b.stats().late, 1u);
    EXPECT_EQ(b.stats().late_dropped, pol == LatePolicy::kDrop ? 1u : 0u);
    EXPECT_EQ(released, pol == LatePolicy::kDrop ? 4 : 5);
    EXPECT_EQ(b.stats().received, 5u);
  }
}

TEST(VisionFrameBuffer, StaysBoundedWhenTimesStandStill) {
  // A window that never closes (all frames at one time) must not grow the buffer.
  FrameBuffer b({.window = 1.0, .capacity = 8, .late = LatePolicy::kProcess});
  CameraFrame out;
  int released = 0;
  for (int i = 0; i < 100; ++i) {
    b.push(frame(2, 5.0));
    while (b.pop(&out)) ++released;
    EXPECT_LE(b.held(), 9u);
  }
  EXPECT_GT(b.stats().overflow, 80u);
  EXPECT_EQ(released + static_cast<int>(b.held()), 100);
}
