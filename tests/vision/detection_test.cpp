#include "vision/detection.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "ssl_vision_detection.pb.h"

using namespace sslkit;
using namespace sslkit::vision;

TEST(VisionDetection, ConvertsMillimetresOnceAndDropsNonFinite) {
  SSL_DetectionFrame f;
  f.set_frame_number(7);
  f.set_t_capture(100.5);
  f.set_t_sent(100.51);
  f.set_camera_id(3);
  auto* b = f.add_balls();
  b->set_confidence(0.9f);
  b->set_x(1500);
  b->set_y(-250);
  b->set_pixel_x(0);
  b->set_pixel_y(0);
  auto* bad = f.add_balls();
  bad->set_confidence(1);
  bad->set_x(std::numeric_limits<float>::quiet_NaN());
  bad->set_y(0);
  bad->set_pixel_x(0);
  bad->set_pixel_y(0);
  auto* r = f.add_robots_blue();
  r->set_confidence(std::numeric_limits<float>::quiet_NaN());
  r->set_robot_id(4);
  r->set_x(-1000);
  r->set_y(2000);
  r->set_orientation(4.0f);  // beyond pi: wrapped
  r->set_pixel_x(0);
  r->set_pixel_y(0);
  auto* huge = f.add_robots_yellow();
  huge->set_confidence(1);
  huge->set_robot_id(4000000);
  huge->set_x(0);
  huge->set_y(0);
  huge->set_pixel_x(0);
  huge->set_pixel_y(0);
  CameraFrame c;
  ConversionStats st;
  ASSERT_TRUE(frame_from_proto(f, 200.0, &c, &st));
  EXPECT_EQ(c.camera, 3u);
  EXPECT_DOUBLE_EQ(c.t, 100.5);
  ASSERT_EQ(c.balls.size(), 1u);
  EXPECT_NEAR(c.balls[0].pos.x(), 1.5, 1e-9);
  EXPECT_NEAR(c.balls[0].pos.y(), -0.25, 1e-9);
  ASSERT_EQ(c.robots.size(), 1u);
  EXPECT_EQ(c.robots[0].team, TeamColor::kBlue);
  EXPECT_NEAR(c.robots[0].pos.x(), -1.0, 1e-9);
  EXPECT_NEAR(*c.robots[0].orientation, 4.0 - 2 * kPi, 1e-6);
  EXPECT_DOUBLE_EQ(c.robots[0].confidence, 1.0);
  EXPECT_EQ(st.nonfinite_balls, 1u);
  EXPECT_EQ(st.bad_ids, 1u);
}

TEST(VisionDetection, RejectsFrameWithNonFiniteTime) {
  SSL_DetectionFrame f;
  f.set_frame_number(1);
  f.set_t_capture(std::numeric_limits<double>::infinity());
  f.set_t_sent(0);
  f.set_camera_id(0);
  CameraFrame c;
  c.camera = 99;
  EXPECT_FALSE(frame_from_proto(f, 0, &c));
  EXPECT_EQ(c.camera, 99u);  // untouched
}
