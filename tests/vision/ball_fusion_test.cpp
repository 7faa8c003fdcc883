// The primary ball must not jump to a detection that nothing else supports: a
// ghost (a pink blob, red light at a dribbler) in a frame that missed the ball.
#include "vision/ball_fusion.hpp"

#include <gtest/gtest.h>

#include <cmath>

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
  // unbounded: no bound on the primary's velocity change (as before the bound existed)
  explicit Fusion(bool unbounded = false) {
    if (unbounded) p.max_launch_speed = p.free_dv_margin = kInf;
    cams.set(0, Vec3(0, 0, 4));
    cams.set(1, Vec3(3, 0, 4));
    f = std::make_unique<BallFusion>(p, model, cams);
  }
  // One frame of `camera` at t with these detections; returns the primary ball
  // right after it (nullopt: none).
  std::optional<Vec2> frame(std::uint32_t camera, double t, const std::vector<Vec2>& balls) {
    for (auto& r : robots) {  // robots move with constant velocity, predicted to t
      r.state.pos += r.state.vel * (t - r.state.t);
      r.state.t = t;
    }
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

FusedRobot robot(std::uint32_t id, const Vec2& pos, double orientation, const Vec2& vel = Vec2::Zero()) {
  FusedRobot r;
  r.team = TeamColor::kBlue;
  r.id = id;
  r.state.pos = pos;
  r.state.vel = vel;
  r.state.orientation = orientation;
  r.state.has_orientation = true;
  r.state.pos_var = 1e-6;
  r.published = true;
  return r;
}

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

// A ball rolling at 1.4 m/s far from every robot; the camera misses it for a
// frame, then sees only a false blob 0.38 m off (inside the hypothesis' speed
// gate, 14 m/s). No robot can have touched the ball and no wall is near, so its
// velocity cannot have changed by more than a bounce: the blob is not this ball
// and must not be published for a frame (seed 224: 0.38-0.62 m for 3 samples).
TEST(VisionBallFusion, BlobNoRobotCanExplainDoesNotMoveARollingBall) {
  for (const bool unbounded : {false, true}) {
    Fusion fu(unbounded);
    Rng rng(5);
    const Vec2 p0(-1.5, 1.2), v0 = Vec2(1.16, 0.75) * 1.2;
    const FlatBall truth = FlatBall::rolling(p0, v0, fu.model);
    double worst = 0;
    for (int k = 0; k < 120; ++k) {
      const double t = k * kDt;
      const Vec2 b = truth.pos_at(t);
      std::vector<Vec2> d;
      if (k == 80) continue;  // missed
      if (k == 81) d.push_back(b + Vec2(0.16, 0.34));
      else d.push_back(b + Vec2(rng.normal(0, 0.0015), rng.normal(0, 0.0015)));
      const auto o = fu.frame(0, t, d);
      if (k < 20) continue;  // the track settles
      ASSERT_TRUE(o.has_value()) << "frame " << k;
      worst = std::max(worst, (*o - b).norm());
    }
    // Without the bound the blob is published (and taken back at the next detection).
    if (unbounded) EXPECT_GT(worst, 0.3);
    else EXPECT_LT(worst, 0.01);
  }
}

// A resting ball 0.24 m from a robot that stands still (it cannot touch the
// ball); in a frame that missed the ball the camera reports the red light at
// that robot's dribbler, 0.32 m from the ball 27 ms after the last sighting
// (12 m/s). The resting ball's own hypothesis must not take it (seed 212:
// static RMSE 7 mm, a false kick and the ball shown attached to the robot).
TEST(VisionBallFusion, BlobAtADribblerOutOfReachDoesNotMoveARestingBall) {
  for (const bool unbounded : {false, true}) {
    Fusion fu(unbounded);
    Rng rng(6);
    const Vec2 ball(-1.408, 1.071), rpos(-1.574, 0.893);
    const double heading = std::atan2(0.876 - 0.893, -1.658 + 1.574);  // dribbler 0.086 m ahead
    fu.robots.push_back(robot(1, rpos, heading));
    double worst = 0;
    for (int k = 0; k < 150; ++k) {
      const double t = k * kDt;
      std::vector<Vec2> d;
      if (k == 80) continue;  // missed
      if (k == 81) d.push_back(rpos + 0.086 * Vec2(std::cos(heading), std::sin(heading)));
      else d.push_back(ball + Vec2(rng.normal(0, 0.0015), rng.normal(0, 0.0015)));
      const auto o = fu.frame(0, t, d);
      if (k < 10) continue;
      ASSERT_TRUE(o.has_value()) << "frame " << k;
      worst = std::max(worst, (*o - ball).norm());
    }
    if (unbounded) {
      EXPECT_GT(worst, 0.3);
    } else {
      EXPECT_LT(worst, 0.01);
      EXPECT_FALSE(fu.f->has_kick());
    }
  }
}

// A robot drives into a resting ball at 2.1 m/s and pushes it off at 2.8 m/s
// while hiding it from the camera; in that gap the camera reports a false blob
// 0.36 m from the ball, 40 ms after the last sighting: 8.9 m/s, faster than any
// robot can launch a ball even as this camera sees a chip (seed 9 at 864.47 s:
// the resting ball's hypothesis took it, the ball flew off at 13 m/s for 0.17 s
// and the launch was never detected).
TEST(VisionBallFusion, BlobFasterThanAnyLaunchIsNotTheLaunch) {
  for (const bool unbounded : {false, true}) {
    Fusion fu(unbounded);
    Rng rng(9);
    const Vec2 rest(0.84, -1.73), vb(1.02, -2.57), vr(1.5, -1.55);
    const Vec2 n = vb.normalized();
    const double t_c = 75 * kDt + 0.004;  // contact
    fu.robots.push_back(robot(0, rest - 0.115 * n - vr * t_c, std::atan2(n.y(), n.x()), vr));
    const auto truth = [&](double t) { return t < t_c ? rest : Vec2(rest + vb * (t - t_c)); };
    double worst = 0;
    for (int k = 0; k < 110; ++k) {
      const double t = k * kDt;
      std::vector<Vec2> d;
      if (k == 77) d.push_back(rest + 0.357 * Vec2(0.78, -0.63));  // the blob
      else if (k < 75 || k > 79) d.push_back(truth(t) + Vec2(rng.normal(0, 0.0015), rng.normal(0, 0.0015)));
      const auto o = fu.frame(0, t, d);
      if (k < 10) continue;
      ASSERT_TRUE(o.has_value()) << "frame " << k;
      worst = std::max(worst, (*o - truth(t)).norm());
    }
    if (unbounded) {
      EXPECT_GT(worst, 0.3);
    } else {
      EXPECT_LT(worst, 0.2);
      EXPECT_EQ(fu.f->stats().kicks, 1u);
    }
  }
}

// Guards for the bound: what a ball really does is followed at once, without a
// new hypothesis (which would need 3 detections to become the ball).
// A free ball bouncing off a wall (reversed at 0.8 of 3 m/s).
TEST(VisionBallFusion, WallBounceIsFollowedAtOnce) {
  Fusion fu;
  Rng rng(10);
  const double t_b = 50 * kDt + 0.005;
  const auto truth = [&](double t) {
    return t < t_b ? Vec2(1.0 + 3.0 * t, 0.3) : Vec2(1.0 + 3.0 * t_b - 2.4 * (t - t_b), 0.3);
  };
  double worst = 0;
  for (int k = 0; k < 100; ++k) {
    const double t = k * kDt;
    const auto o = fu.frame(0, t, {truth(t) + Vec2(rng.normal(0, 0.0015), rng.normal(0, 0.0015))});
    if (k < 20) continue;
    ASSERT_TRUE(o.has_value()) << "frame " << k;
    worst = std::max(worst, (*o - truth(t)).norm());
  }
  EXPECT_LT(worst, 0.05);
  EXPECT_EQ(fu.f->tracker_stats().new_tracks, 1u);
}

// A chip at the rules' 6.5 m/s and the steepest apparent angle for this camera
// (tan = d / h), kicked straight away from it 2.8 m from its nadir: its ground
// projection leaves at 7.9 m/s. The resting ball's hypothesis takes it.
TEST(VisionBallFusion, FastestChipSeenFromTheSideIsFollowedAtOnce) {
  Fusion fu;
  Rng rng(11);
  const Vec2 rest(2.0, -1.93);
  const Vec2 u = rest.normalized();
  const double h = 4.0 - fu.p.chip.rest_height, elev = std::atan2(rest.norm(), h), g = 9.81;
  const double t_k = 40 * kDt + 0.0005;
  fu.robots.push_back(robot(3, rest - 0.1 * u, std::atan2(u.y(), u.x())));
  const auto ball = [&](double t) -> Vec3 {
    const double tau = std::max(0.0, t - t_k);
    const Vec2 p = rest + u * 6.5 * std::cos(elev) * tau;
    return {p.x(), p.y(), std::max(0.0, 6.5 * std::sin(elev) * tau - 0.5 * g * tau * tau)};
  };
  for (int k = 0; k < 46; ++k) {
    const double t = k * kDt;
    const Vec2 seen = project_to_ground(ball(t), fu.cams.pos(0), fu.p.chip.rest_height);
    fu.frame(0, t, {seen + Vec2(rng.normal(0, 0.0015), rng.normal(0, 0.0015))});
  }
  EXPECT_EQ(fu.f->tracker_stats().new_tracks, 1u);
  EXPECT_EQ(fu.f->stats().kicks, 1u);
}

// A long chip (0.9 m apex, 0.85 s in the air) seen by two cameras: once called a
// chip it stays one for the whole first flight. The flat fit's kick time drifts
// late on a chip (it is the wrong model); when that drift moved the chip fit's
// kick-time window, the parabola stopped fitting late in the flight, the chip
// was dropped and the rest of the flight was shown on the ground (seed 23 at
// 184.3 s, seed 224 at 50.9 s: 160 airborne samples up to 0.9 m off).
TEST(VisionBallFusion, LongChipStaysAChipForItsWholeFlight) {
  // 24 kicks (directions, kick phases) seen by two cameras; before the fix 2 were dropped.
  for (int c = 0; c < 24; ++c) {
    const double dir = -3.0 + 0.5 * (c % 12), phase = c < 12 ? 0.003 : 0.011;
    Fusion fu;
    Rng rng(12 + c);
    const Vec2 rest(1.5, 1.0), u(std::cos(dir), std::sin(dir));
    const Vec3 v0(3.5 * u.x(), 3.5 * u.y(), 4.2);
    const double t_k = 50 * kDt + phase, g = 9.81, t_land = t_k + 2 * v0.z() / g;
    fu.robots.push_back(robot(2, rest - 0.1 * u, dir));
    int called = 0, dropped = 0;
    for (int k = 0; k < 240; ++k) {
      const std::uint32_t cam = k % 2;  // two cameras, 4 ms apart
      const double t = (k / 2) * kDt + cam * 0.004, tau = std::max(0.0, t - t_k);
      if (t > t_land - 0.02) break;
      const Vec3 b(rest.x() + v0.x() * tau, rest.y() + v0.y() * tau, v0.z() * tau - 0.5 * g * tau * tau);
      const Vec2 seen = project_to_ground(b, fu.cams.pos(cam), fu.p.chip.rest_height);
      CameraFrame fr;
      fr.camera = cam;
      fr.t = fr.t_capture = t;
      if (!rng.chance(0.05)) fr.balls.push_back({seen + Vec2(rng.normal(0, 0.0015), rng.normal(0, 0.0015)), 1.0, 0});
      fu.f->process(fr, fu.robots);
      BallOutput out;
      fu.f->state(t, fu.robots, &out);
      const bool chip = out.kick && out.kick->chip;
      if (chip) ++called;
      else if (called) ++dropped;
    }
    EXPECT_GT(called, 40) << "direction " << dir << " phase " << phase;
    EXPECT_EQ(dropped, 0) << "direction " << dir << " phase " << phase;
  }
}
