// The primary ball must not jump to a detection that nothing else supports: a
// ghost (a pink blob, red light at a dribbler) in a frame that missed the ball.
#include "vision/ball_fusion.hpp"

#include <gtest/gtest.h>

#include "core/rng.hpp"

using namespace sslkit;
using namespace sslkit::vision;

namespace {

struct Fusion {
  BallFusionParams p;
  BallParams model;
  CameraPositions cams;
  std::unique_ptr<BallFusion> f;
  std::vector<FusedRobot> robots;
  Fusion() {
    cams.set(0, Vec3(0, 0, 4));
    cams.set(1, Vec3(3, 0, 4));
    f = std::make_unique<BallFusion>(p, model, cams);
  }
  // One frame of `camera` at t with these detections; returns the primary ball
  // right after it (nullopt: none).
  std::optional<Vec2> frame(std::uint32_t camera, double t, const std::vector<Vec2>& balls) {
    CameraFrame fr;
    fr.camera = camera;
    fr.t = fr.t_capture = t;
    for (const auto& b : balls) fr.balls.push_back({b, 1.0, 0});
    f->process(fr, robots);
    BallOutput out;
    f->state(t, robots, &out);
    if (out.balls.empty()) return std::nullopt;
    return Vec2(out.balls.front().pos.head<2>());
  }
};

constexpr double kDt = 1 / 75.0;

}  // namespace

// A resting ball, then one frame in which the camera missed it and saw a ghost
// 0.22 m away (inside the primary's search radius, outside the hypothesis'
// gate): the ghost starts a hypothesis of its own and must not become the ball.
TEST(VisionBallFusion, GhostInAFrameThatMissedTheBallDoesNotMoveThePrimary) {
  Fusion fu;
  Rng rng(3);
  const Vec2 ball(1.0, 0.5), ghost(1.2, 0.59);
  double worst = 0;
  for (int k = 0; k < 120; ++k) {
    const double t = k * kDt;
    std::vector<Vec2> d;
    if (k == 80) d.push_back(ghost);
    else d.push_back(ball + Vec2(rng.normal(0, 0.0015), rng.normal(0, 0.0015)));
    const auto b = fu.frame(0, t, d);
    if (k < 10) continue;  // a new primary needs a mature hypothesis
    ASSERT_TRUE(b.has_value()) << "frame " << k;
    worst = std::max(worst, (*b - ball).norm());
  }
  EXPECT_LT(worst, 0.01);
}

// The ball moved for real (placed elsewhere in plain view): the new hypothesis is
// confirmed by its own detections and then takes over.
TEST(VisionBallFusion, BallSeenElsewhereForGoodReplacesThePrimary) {
  Fusion fu;
  Rng rng(4);
  const Vec2 a(1.0, 0.5), b(-1.0, -0.7);
  std::optional<Vec2> last;
  for (int k = 0; k < 150; ++k) {
    const double t = k * kDt;
    const Vec2 p = k < 60 ? a : b;
    last = fu.frame(0, t, {p + Vec2(rng.normal(0, 0.0015), rng.normal(0, 0.0015))});
  }
  ASSERT_TRUE(last.has_value());
  EXPECT_LT((*last - b).norm(), 0.01);
}
