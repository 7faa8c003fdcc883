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

// The ball was placed 4 m away, where only camera 1 sees it; camera 0 no longer sees anything.
// Camera 1 also sees one ghost 1 m from where the ball was, inside the grown search radius of
// the unseen primary: a detection on a camera where the primary has no hypothesis of its own
// must mature before it moves the primary that far (seed 78 at 735.67 s: a ghost 1.8 m away
// was the ball for 0.18 s while the real one, placed 5 m away, matured).
TEST(VisionBallFusion, GhostOnAnotherCameraDoesNotTakeOverALostBall) {
  Fusion fu;
  Rng rng(5);
  const Vec2 a(0.5, 0.5), b(4.0, -1.0), ghost(1.3, 1.1);
  double nearest_ghost = 1e9;
  std::optional<Vec2> last;
  for (int k = 0; k < 120; ++k) {
    const double t = k * kDt;
    auto noisy = [&](const Vec2& p) { return p + Vec2(rng.normal(0, 0.0015), rng.normal(0, 0.0015)); };
    auto b0 = fu.frame(0, t, k < 60 ? std::vector<Vec2>{noisy(a)} : std::vector<Vec2>{});
    std::vector<Vec2> d1;
    if (k >= 60) d1.push_back(noisy(b));
    if (k == 66) d1.push_back(ghost);
    last = fu.frame(1, t + 0.5 * kDt, d1);
    if (k < 60) continue;
    for (const auto& x : {b0, last})
      if (x) nearest_ghost = std::min(nearest_ghost, (*x - ghost).norm());
  }
  EXPECT_GT(nearest_ghost, 0.5);
  ASSERT_TRUE(last.has_value());
  EXPECT_LT((*last - b).norm(), 0.01);  // and the placed ball takes over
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

// A new scenario: the old ball (resting, the primary) is gone and the new one is
// placed right at a kicker and kicked 5 frames later. While it rests at the robot
// it cannot replace the unseen primary (switch_after, not at a robot), and when
// it does, after the kick, the detector has never seen it rest (seed 21 at
// 874.18 s, seed 24 at 863.48 s, seed 27 at 681.69 s: the kick missed). The new
// primary's earlier detections are replayed into the detector: the kick is found
// at its true time. With replay_samples 0 (as before) it is not.
TEST(VisionBallFusion, BallKickedBeforeItBecomesThePrimaryIsStillAKick) {
  for (const bool replay : {true, false}) {
    for (int c = 0; c < 8; ++c) {  // kick directions, kick phases, rest frames before the kick
      Fusion fu;
      if (!replay) fu.p.replay_samples = 0;
      Rng rng(20 + c);
      const double dir = -2.5 + 0.7 * c;
      const Vec2 old_ball(2.0, 1.5), rest(-1.0, -0.7), u(std::cos(dir), std::sin(dir));
      const int k_new = 60, rest_frames = 2 + c % 4;
      const double t_k = (k_new + rest_frames) * kDt - 0.002 - 0.001 * (c % 3);
      fu.robots.push_back(robot(4, rest - 0.1 * u, dir));
      const FlatBall kicked = FlatBall::kicked(rest, 3.2 * u, fu.model);
      for (int k = 0; k < 100; ++k) {
        const double t = k * kDt;
        const Vec2 b = k < k_new ? old_ball : t < t_k ? rest : kicked.pos_at(t - t_k);
        fu.frame(0, t, {b + Vec2(rng.normal(0, 0.0015), rng.normal(0, 0.0015))});
      }
      BallOutput out;
      fu.f->state(100 * kDt, fu.robots, &out);
      if (replay) {
        EXPECT_EQ(fu.f->stats().kicks, 1u) << "case " << c;
        ASSERT_TRUE(out.kick.has_value()) << "case " << c;
        EXPECT_NEAR(out.kick->t_start, t_k, 0.02) << "case " << c;
        EXPECT_LT((out.balls.front().pos.head<2>() - kicked.pos_at(100 * kDt - t_k)).norm(), 0.05) << "case " << c;
      } else {
        EXPECT_EQ(fu.f->stats().kicks, 0u) << "case " << c;
      }
    }
  }
}

// The switch rule drops an unseen primary for an established ball in plain view. When that ball
// is the primary's own hypothesis, seen again where it was hidden, its trail is not replayed
// (seed 26 at 895.93 s: across the gap the replayed kick time came out 77 ms early, a false
// kick). A ball that turns up elsewhere (another hypothesis) is replayed.
TEST(VisionBallFusion, PrimaryTakenAgainAfterAGapIsNotReplayed) {
  for (const bool moved : {false, true}) {
    Fusion fu;
    Rng rng(72);
    const Vec2 a(0.8, -0.4), b = moved ? Vec2(-1.2, 0.9) : a;
    std::uint64_t replayed_before = 0;  // the first primary's own start (its first detections)
    for (int k = 0; k < 120; ++k) {
      const double t = k * kDt;
      if (k == 40) replayed_before = fu.f->stats().replayed;
      std::vector<Vec2> d;
      if (k < 40) d.push_back(a + Vec2(rng.normal(0, 0.0015), rng.normal(0, 0.0015)));
      if (k >= 40 && k < 62 && moved) d.push_back(b + Vec2(rng.normal(0, 0.0015), rng.normal(0, 0.0015)));
      if (k >= 62) d.push_back(b + Vec2(rng.normal(0, 0.0015), rng.normal(0, 0.0015)));  // unseen 0.29 s before
      fu.frame(0, t, d);
    }
    const auto& st = fu.f->stats();
    EXPECT_EQ(st.primary_changes, 2u) << (moved ? "moved" : "same");  // the first one, then the switch
    if (moved)
      EXPECT_GT(st.replayed, replayed_before);
    else
      EXPECT_EQ(st.replayed, replayed_before);
    EXPECT_EQ(st.kicks, 0u);
  }
}

// A new primary whose hypothesis was first seen already moving: its first
// detection has no velocity before it, so a "kick" between the first two
// detections is no kick. Seed 24 at 851.34 s (3 mm): a new scenario placed the
// ball at a robot driving past, which pushed it at 0.25 m/s; with the replay the
// pair rule fired on the first three detections (0.6 m/s from the noise) and
// made a false kick. Here: balls first seen moving away from a robot at
// 0.5-2 m/s, 3 mm noise, their first 8 detections. A kick needs two detections
// of the ball before it (kick_min_history); without the rule the detector puts
// kicks between the first two.
TEST(VisionBallFusion, BallFirstSeenMovingIsNoKickAtItsFirstDetection) {
  int early_with = 0, early_without = 0, left_out = 0, slow_with = 0, slow_without = 0;
  for (int c = 0; c < 48; ++c) {
    for (const bool guard : {true, false}) {
      Fusion fu;
      if (!guard) fu.p.kick_min_history = fu.p.kick_short_history = 0;
      Rng rng(40 + c);
      const double dir = -3.0 + 0.125 * c;
      const Vec2 u(std::cos(dir), std::sin(dir)), start(0.5, -0.5);
      fu.robots.push_back(robot(5, start - 0.118 * u, dir));
      const Vec2 vb = (0.5 + 0.5 * (c % 4)) * u;
      bool early = false, slow = false;
      for (int k = 0; k < 8; ++k) {
        const double t = k * kDt;
        fu.frame(0, t, {start + vb * t + Vec2(rng.normal(0, 0.003), rng.normal(0, 0.003))});
        BallOutput out;
        fu.f->state(t, fu.robots, &out);
        early = early || (out.kick && out.kick->event.t_kick < kDt);  // before the 2nd detection
        // slower than kick_short_min_speed with fewer than kick_short_history detections before it
        slow = slow || (out.kick && out.kick->event.t_kick < 3 * kDt && out.kick->event.vel.norm() < 1.0);
      }
      (guard ? early_with : early_without) += early;
      (guard ? slow_with : slow_without) += slow;
      if (guard) left_out += static_cast<int>(fu.f->stats().kicks_without_history);
    }
  }
  EXPECT_EQ(early_with, 0);
  EXPECT_GT(left_out, 0);
  EXPECT_GT(early_without, 0);  // the scene does fool the detector without the rule
  EXPECT_EQ(slow_with, 0);
  EXPECT_GT(slow_without, 0);
}

// A ball rolling at 2.2 m/s far from every robot, seen by cameras 0 and 1; camera
// 1 loses it (the ball left its view at a seam) and, 0.27 s later, reports a blob
// 0.44 m from the ball. Its stale hypothesis of the ball takes the blob (within its
// gate after so long a gap); the primary does not (outside the search radius), but
// that hypothesis was still the primary's on camera 1, so the merged ball was
// pulled towards the blob for the next frames (seed 246: rolling errors up to
// 128 mm, RMSE 3.2 mm). Camera 1's hypothesis stops being the primary's then.
TEST(VisionBallFusion, BlobTakenByAStaleHypothesisDoesNotPullTheMergedBall) {
  Fusion fu;
  Rng rng(70);
  const Vec2 p0(1.2, -2.0), v0(-0.47, 2.2);
  const FlatBall truth = FlatBall::rolling(p0, v0, fu.model);
  double worst = 0;
  for (int k = 0; k < 200; ++k) {
    const std::uint32_t cam = k % 2;  // two cameras, 6 ms apart
    const double t = (k / 2) * kDt + cam * 0.006;
    const Vec2 b = truth.pos_at(t);
    std::vector<Vec2> d;
    const double t_lost = 40 * kDt, t_blob = t_lost + 0.27;
    if (cam == 1 && t > t_lost) {
      if (std::abs(t - t_blob) < 0.5 * kDt) d.push_back(b + Vec2(0.42, 0.14));  // the blob
    } else {
      d.push_back(b + Vec2(rng.normal(0, 0.0015), rng.normal(0, 0.0015)));
    }
    const auto o = fu.frame(cam, t, d);
    if (k < 30) continue;
    ASSERT_TRUE(o.has_value()) << "frame " << k;
    worst = std::max(worst, (*o - b).norm());
  }
  EXPECT_LT(worst, 0.01);
}

// The same rule for a resting ball: camera 1 loses it for 0.3 s every second, then reports a
// stray blob 0.30-0.45 m away (inside the gate its gap opened, outside the search radius). Without
// the rule (checked by building this test with it limited to balls faster than 0.5 m/s) the merged
// ball's RMSE is 10.5 mm; with it 0.8 mm.
TEST(VisionBallFusion, StrayBlobAfterAGapDoesNotPullARestingBall) {
  Fusion fu;
  Rng rng(71);
  const Vec2 b(1.2, -2.0);
  double se = 0;
  int n = 0;
  for (int k = 0; k < 1200; ++k) {
    const std::uint32_t cam = k % 2;
    const double t = (k / 2) * kDt + cam * 0.006;
    std::vector<Vec2> d;
    const int phase = (k / 2) % 75;
    if (cam == 1 && phase < 22) {
      // hidden from camera 1
    } else if (cam == 1 && phase == 22) {
      const double a = rng.uniform(0, 2 * M_PI), r = rng.uniform(0.3, 0.45);
      d.push_back(b + r * Vec2(std::cos(a), std::sin(a)));
    } else {
      d.push_back(b + Vec2(rng.normal(0, 0.0015), rng.normal(0, 0.0015)));
    }
    const auto o = fu.frame(cam, t, d);
    if (k < 60) continue;
    ASSERT_TRUE(o.has_value()) << "frame " << k;
    se += (*o - b).squaredNorm();
    ++n;
  }
  EXPECT_LT(std::sqrt(se / n), 0.0015);
}
