#include "vision/robot_fusion.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "core/rng.hpp"

#include "scene.hpp"

using namespace sslkit;
using namespace sslkit::vision;

namespace {
const FusedRobot* find(const std::vector<FusedRobot>& v, TeamColor team, std::uint32_t id) {
  for (const auto& r : v)
    if (r.team == team && r.id == id) return &r;
  return nullptr;
}
}  // namespace

TEST(VisionRobotFusion, HandOverBetweenCamerasWithoutJump) {
  RobotFusionParams p;
  RobotFusion fusion(p);
  test::Rig rig;
  rig.nx = 2, rig.ny = 1;
  rig.sigma_robot = 0.0015;
  // A robot crossing the seam x = 0 at 1.5 m/s.
  auto robots = [](double t, std::vector<test::TruthRobot>* out) {
    out->push_back({TeamColor::kBlue, 3, Vec2(-1.0 + 1.5 * t, 0.5), 0.2});
  };
  const auto frames = rig.run(0, 1.4, nullptr, robots);
  double prev_x = -1e9, max_step = 0, se = 0;
  int n = 0;
  for (const auto& f : frames) {
    fusion.process(f);
    const auto& out = fusion.fuse(f.t);
    const FusedRobot* r = find(out, TeamColor::kBlue, 3);
    if (!r || !r->published) continue;
    if (prev_x > -1e8) max_step = std::max(max_step, std::abs(r->state.pos.x() - prev_x));
    prev_x = r->state.pos.x();
    if (f.t > 0.3) {
      se += (r->state.pos - Vec2(-1.0 + 1.5 * f.t, 0.5)).squaredNorm();
      ++n;
    }
  }
  ASSERT_GT(n, 100);
  EXPECT_LT(std::sqrt(se / n), 0.0025);
  // Output steps are at most a frame's motion (1.5 m/s / 150 Hz) plus noise.
  EXPECT_LT(max_step, 0.02);
  EXPECT_GE(fusion.stats().handovers, 1u);
}

TEST(VisionRobotFusion, SuppressesGhostsAndDuplicateIds) {
  RobotFusionParams p;
  RobotFusion fusion(p);
  const double dt = 1 / 75.0;
  for (int k = 0; k < 20; ++k) {
    CameraFrame f;
    f.camera = 0;
    f.t = k * dt;
    f.robots.push_back({TeamColor::kYellow, 1, Vec2(0, 0), 0.0, 1});
    f.robots.push_back({TeamColor::kYellow, 2, Vec2(1, 0), 0.0, 1});
    if (k >= 10) {
      // A ghost: id 5 decoded on top of robot 1, and a second id 2 far away.
      f.robots.push_back({TeamColor::kYellow, 5, Vec2(0.03, 0), 0.0, 1});
      f.robots.push_back({TeamColor::kYellow, 2, Vec2(3, 3), 0.0, 1});
    }
    fusion.process(f);
    fusion.fuse(f.t);
  }
  const auto& out = fusion.fuse(20 * dt);
  EXPECT_EQ(find(out, TeamColor::kYellow, 5), nullptr);
  const FusedRobot* r2 = find(out, TeamColor::kYellow, 2);
  ASSERT_NE(r2, nullptr);
  EXPECT_NEAR(r2->state.pos.x(), 1, 0.01);
  EXPECT_EQ(fusion.stats().ghosts, 10u);
  EXPECT_EQ(fusion.stats().duplicates, 10u);
}

TEST(VisionRobotFusion, PublishHysteresis) {
  RobotFusionParams p;
  RobotFusion fusion(p);
  const double dt = 1 / 75.0;
  auto see = [&](double t) {
    CameraFrame f;
    f.camera = 0;
    f.t = t;
    f.robots.push_back({TeamColor::kBlue, 7, Vec2(2, 1), 1.0, 1});
    fusion.process(f);
  };
  auto published = [&](double t) {
    const FusedRobot* r = find(fusion.fuse(t), TeamColor::kBlue, 7);
    return r && r->published;
  };
  see(0);
  EXPECT_FALSE(published(0));  // one detection is not a robot yet
  see(dt);
  EXPECT_FALSE(published(dt));
  see(2 * dt);
  EXPECT_TRUE(published(2 * dt));
  // Short occlusion (0.3 s): still there, visibility falls.
  EXPECT_TRUE(published(2 * dt + 0.3));
  EXPECT_LT(find(fusion.fuse(2 * dt + 0.3), TeamColor::kBlue, 7)->visibility, 0.1);
  // Gone for longer than unpublish_after: dropped.
  EXPECT_FALSE(published(2 * dt + 0.6));
}

// The simulator's scenario logs have a 1 s gap without any camera frame between
// scenarios, and the robots are placed elsewhere in it. A jump of 3.9 m in 1 s is
// inside the 6 m/s gate, and a tracker updated across the gap took it as motion and
// flew off at ~8 m/s (seed 5: 565 mm errors, robot RMSE 2.34 mm instead of 1.5).
// Unseen for longer than unpublish_after, the robot starts again where it is seen,
// whether or not fuse() ran during the gap.
TEST(VisionRobotFusion, RobotPlacedElsewhereDuringAGapStartsAgainThere) {
  RobotFusionParams p;
  RobotFusion fusion(p);
  Rng rng(5);
  const double dt = 1 / 75.0;
  const Vec2 a(-0.41, -3.19), b(-3.0, -0.3);
  double worst = 0, max_speed = 0;
  int published_after = 0;
  for (int k = 0; k < 150; ++k) {
    const bool after = k >= 75;
    const double t = k * dt + (after ? 1.0 : 0.0);  // no frames (and no fuse) for 1 s
    CameraFrame f;
    f.camera = 1;
    f.t = t;
    const Vec2 truth = after ? b : a;
    f.robots.push_back({TeamColor::kBlue, 0, truth + Vec2(rng.normal(0, 0.0015), rng.normal(0, 0.0015)),
                        0.0, 1});
    fusion.process(f);
    const FusedRobot* r = find(fusion.fuse(t), TeamColor::kBlue, 0);
    if (!after || !r || !r->published) continue;
    ++published_after;
    worst = std::max(worst, (r->state.pos - truth).norm());
    max_speed = std::max(max_speed, r->state.vel.norm());
  }
  EXPECT_GT(published_after, 60);
  EXPECT_LT(worst, 0.01);
  EXPECT_LT(max_speed, 0.5);
}

// A robot in the overlap of two cameras bounces off another one (its velocity
// turns from 3 m/s along -x to 1.8 m/s along +y) just as it leaves camera 0's view.
// Camera 0's tracker, not updated any more, would carry the old velocity on; the
// merge must not average it in (it did until it was 0.15 m off: 175 mm errors).
TEST(VisionRobotFusion, CameraThatLostTheRobotDoesNotDragTheMergeAfterACollision) {
  RobotFusionParams p;
  RobotFusion fusion(p);
  Rng rng(1);
  const double period = 1 / 75.0, t_hit = 0.5;
  auto truth = [&](double t) {
    if (t < t_hit) return Vec2(-1.0 - 3.0 * t, 0.2);
    return Vec2(-2.5, 0.2 + 1.8 * (t - t_hit));
  };
  double worst = 0;
  int n = 0;
  for (int k = 0; k < 75; ++k) {
    for (std::uint32_t cam = 0; cam < 2; ++cam) {
      const double t = k * period + cam * 0.006;
      if (cam == 0 && t >= t_hit) continue;  // camera 0 no longer sees it
      CameraFrame f;
      f.camera = cam;
      f.t = t;
      f.robots.push_back(
          {TeamColor::kYellow, 5, truth(t) + Vec2(rng.normal(0, 0.0015), rng.normal(0, 0.0015)), 0.0, 1});
      fusion.process(f);
      const FusedRobot* r = find(fusion.fuse(t), TeamColor::kYellow, 5);
      // The remaining camera's own tracker needs a few frames to follow a 3.5 m/s
      // step; from the third frame on the merge must be as good as that tracker.
      if (!r || !r->published || t < t_hit + 0.035) continue;
      worst = std::max(worst, (r->state.pos - truth(t)).norm());
      ++n;
    }
  }
  EXPECT_GT(n, 30);
  EXPECT_LT(worst, 0.015);
}
